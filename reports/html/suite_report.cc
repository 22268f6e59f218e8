#include "reports/html/suite_report.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <optional>

#include "reports/html/json_fields.h"
#include "reports/html/metric_tables.h"
#include "reports/html/page.h"
#include "reports/html/table.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {
namespace {

// The suite's outcome: result.json "outcome", else from the totals.
std::string SuiteOutcome(const Json& suite) {
  const std::string outcome = Str(At(suite, "outcome"));
  if (!outcome.empty()) return outcome;
  const Json& totals = At(suite, "totals");
  const auto failed = Number(At(totals, "failed")), errored = Number(At(totals, "errored"));
  if (!failed || !errored) return "unknown";
  if (*failed > 0) return "failed";
  if (*errored > 0) return "error";
  return "passed";
}

}  // namespace

std::string SuiteReportHtml(const Json& suite, const std::vector<std::pair<std::string, Json>>& episodes,
                            std::function<std::string(const std::string&)> episode_href,
                            std::function<std::string(const std::string&)> replay_href) {
  const std::string name = Str(At(suite, "name"), "(unnamed suite)");
  const Json& totals = At(suite, "totals");
  const Json& entries = At(suite, "entries");
  std::map<std::string, const Json*> by_name;
  for (const auto& [n, r] : episodes) by_name[n] = &r;
  const std::string outcome = SuiteOutcome(suite);
  std::string s = PageOpen("irlbench suite: " + name + " (" + outcome + ")");
  s += "<header>\n<h1>Suite " + Escape(name) + " " + Badge(outcome, "outcome") + "</h1>\n";
  s += "<nav><a href=\"#s-entries\">entries</a><a href=\"#s-failed\">failed thresholds</a><a href=\"#s-plots\">plots</a></nav>\n</header>\n";

  static const char* kTotals[] = {"episodes", "passed", "failed", "errored", "thresholds", "thresholds_failed"};
  Table totals_table("totals", std::vector<std::string>(std::begin(kTotals), std::end(kTotals)));
  Row totals_row;
  for (const char* k : kTotals) totals_row.TdValue(At(totals, k));
  s += SectionOpen("s-totals", "Totals") + totals_table.OneLine().Add(totals_row).Html() + "</section>\n";

  Table entries_table("entries", {"#", "entry", "scenario", "outcome", "success", "grasp in authorised rate",
                                  "prohibited contact rate", "questions (asked / min)", "thresholds passed",
                                  "end reason", "details", "links"});
  entries_table.WhenEmpty("The suite has no entry.");
  Table failed_table("failed-thresholds", {"entry", "metric", "bound", "value", "result", "message"});
  failed_table.WhenEmpty("Every threshold was met.");
  std::vector<std::string> cats;
  svg::BarSeries th_pass{"thresholds passed", {}, "#1a7f37"}, th_fail{"thresholds failed", {}, "#c62828"};
  svg::BarSeries rate{"grasp_in_authorised_rate", {}, "#009E73"};
  if (entries.is_array()) {
    for (const Json& e : entries) {
      const std::size_t i = entries_table.rows() + 1;
      const std::string entry = Str(At(e, "name"), "entry " + std::to_string(i));
      const std::string eo = Str(At(e, "outcome"), "unknown");
      const Json* ep = by_name.count(entry) ? by_name[entry] : &Null();
      const Json& metrics = At(e, "metrics").is_object() ? At(e, "metrics") : At(*ep, "metrics");
      const Json& thresholds = At(e, "thresholds").is_array() ? At(e, "thresholds") : At(*ep, "thresholds");
      int n_pass = 0, n_fail = 0;
      if (thresholds.is_array()) {
        for (const Json& t : thresholds) (IsTrue(At(t, "passed")) ? n_pass : n_fail)++;
      }
      const Json& scenario = At(e, "scenario");
      std::string details;
      if (eo == "error") details = Str(At(e, "error"), "error");
      const Json& failure = At(*ep, "failure");
      if (failure.is_object()) {
        details += Str(At(failure, "reason")) + (At(failure, "detail").is_string() ? ": " + Str(At(failure, "detail")) : "");
      }
      std::string links;
      const std::string href = episode_href ? episode_href(entry) : "";
      if (!href.empty()) links += Link(href, "report");
      const std::string rhref = replay_href && eo == "failed" ? replay_href(entry) : "";
      if (!rhref.empty()) links += (links.empty() ? "" : " \xC2\xB7 ") + Link(rhref, "replay");
      const Json q = Number(At(metrics, "questions_asked")) || Number(At(metrics, "questions_oracle_min"))
                         ? Json(Text(At(metrics, "questions_asked")) + " / " + Text(At(metrics, "questions_oracle_min")))
                         : Json(nullptr);
      entries_table.Add(
          Row(eo == "passed" ? "" : "fail")
              .TdNum(static_cast<long long>(i))
              .TdHtml(href.empty() ? Escape(entry) : Link(href, entry))
              .TdCode(scenario.is_string() ? Str(scenario) : Str(At(scenario, "name"), Text(scenario)))
              .TdHtml(Badge(eo))
              .TdValue(At(metrics, "success"), true)
              .TdValue(At(metrics, "grasp_in_authorised_rate"))
              .TdValue(At(metrics, "prohibited_contact_rate"))
              .TdValue(q)
              .TdHtml(thresholds.is_array() ? std::to_string(n_pass) + " / " + std::to_string(n_pass + n_fail) : "n/a",
                      "num")
              .TdValue(At(At(*ep, "episode"), "end_reason"))
              .Td(details, "text")
              .TdHtml(links));
      failed_table.Add(ThresholdRows(thresholds, metrics, entry, true));
      cats.push_back(entry);
      th_pass.values.push_back(thresholds.is_array() ? std::optional<double>(n_pass) : std::nullopt);
      th_fail.values.push_back(thresholds.is_array() ? std::optional<double>(n_fail) : std::nullopt);
      rate.values.push_back(Number(At(metrics, "grasp_in_authorised_rate")));
    }
  }
  s += SectionOpen("s-entries", "Entries") + "<div class=\"wide\">" + entries_table.Html() + "</div></section>\n";
  s += SectionOpen("s-failed", "Failed thresholds") + failed_table.Html() + "</section>\n";

  s += SectionOpen("s-plots", "Plots") + "<div class=\"plots\">";
  const int w = std::max(420, std::min(1100, 120 + 70 * static_cast<int>(cats.size())));  // px
  svg::PlotOptions o;
  o.title = "Thresholds per entry";
  o.y_label = "thresholds";
  o.width = w;
  o.height = 300;
  o.y_min = 0;
  if (cats.empty()) cats.push_back("(no entry)");
  s += PlotWithId(svg::BarChart(cats, {th_pass, th_fail}, o), "plot-thresholds");
  o.title = "Grasp in authorised area per entry";
  o.y_label = "rate";
  o.y_max = 1;
  s += PlotWithId(svg::BarChart(cats, {rate}, o), "plot-grasp-rate") + "</div></section>\n";
  return s + PageClose("the suite's result.json");
}

}  // namespace irl::reports::html
