#include "reports/html/episode_report.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "reports/html/cells_section.h"
#include "reports/html/decisions_section.h"
#include "reports/html/json_fields.h"
#include "reports/html/metric_tables.h"
#include "reports/html/mistakes_section.h"
#include "reports/html/page.h"
#include "reports/html/table.h"
#include "reports/html/trust_section.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {
namespace {

// Questions by type vs the oracle minimum, a table and a bar chart.
std::string QuestionsSection(const Json& metrics) {
  const Json& by_type = At(metrics, "questions_by_type");
  const Json& min_by_type = At(metrics, "questions_oracle_min_by_type");
  std::set<std::string> types;
  for (const Json* m : {&by_type, &min_by_type}) {
    if (m->is_object()) {
      for (auto it = m->begin(); it != m->end(); ++it) types.insert(it.key());
    }
  }
  Table table("questions", {"type", "asked", "oracle minimum", "asked \xE2\x88\x92 minimum"});
  std::vector<std::string> cats;
  svg::BarSeries asked{"asked", {}, "#0072B2"}, oracle{"oracle minimum", {}, "#999999"};
  auto row = [&](const std::string& type, const Json& a, const Json& m, bool total) {
    const auto av = Number(a), mv = Number(m);
    const Json diff = av && mv ? Json(*av - *mv) : Json(nullptr);
    table.Add(Row(total ? "head" : "").Td(type).TdValue(a).TdValue(m).TdValue(diff));
    cats.push_back(type);
    asked.values.push_back(av);
    oracle.values.push_back(mv);
  };
  for (const std::string& t : types) row(t, At(by_type, t), At(min_by_type, t), false);
  row("all types", At(metrics, "questions_asked"), At(metrics, "questions_oracle_min"), true);
  std::string s = SectionOpen("s-questions", "Questions by type vs the oracle minimum") + table.Html() + "\n";
  if (types.empty()) {
    s += "<p class=\"muted\">This result has no per-type breakdown (<code>metrics.questions_by_type</code>); "
         "totals only.</p>\n";
  }
  svg::PlotOptions o;
  o.title = "Questions asked vs oracle minimum";
  o.y_label = "questions";
  o.width = 460;
  o.height = 260;
  o.y_min = 0;
  return s + "<div class=\"plots\">" + PlotWithId(svg::BarChart(cats, {asked, oracle}, o), "plot-questions") +
         "</div></section>\n";
}

// The replay page's anchor of a control tick ("replay.html#f-000492").
std::string FrameHref(const std::string& replay_href, std::int64_t tick) {
  char b[32];
  std::snprintf(b, sizeof(b), "#f-%06lld", static_cast<long long>(tick));
  return replay_href + b;
}

// grasps: result.json "grasps"; control_period_s turns their times into ticks for the links.
std::string GraspsSection(const Json& grasps, const std::string& replay_href, std::optional<double> control_period_s) {
  Table table("grasps", {"#", "time (s)", "object", "model", "target part", "held", "parts touched", "authorised",
                         "prohibited", "authorised contact only", "prohibited contact", "in authorised area",
                         "agent sensed success", "sensed width (mm)", "object rise (mm)", "replay"});
  table.WhenEmpty("No grasp attempt in this episode.");
  std::vector<std::string> objects;
  std::map<std::string, std::array<double, 4>> counts;  // attempts, held, in area, prohibited
  if (grasps.is_array()) {
    for (const Json& g : grasps) {
      auto mm = [&](const char* key) {  // metres to millimetres, 0.1 mm
        const auto v = Number(At(g, key));
        return v ? Json(std::round(*v * 1e4) / 10.0) : Json(nullptr);
      };
      Row r(IsTrue(At(g, "in_authorised_area")) ? "" : "fail");
      r.TdNum(static_cast<long long>(table.rows() + 1))
          .TdValue(At(g, "time_s"))
          .TdValue(At(g, "object"))
          .TdValue(At(g, "model"))
          .TdValue(At(g, "target_part"))
          .TdValue(At(g, "held"), true)
          .TdValue(At(g, "parts_touched"))
          .TdValue(At(g, "authorised"))
          .TdValue(At(g, "prohibited"))
          .TdValue(At(g, "authorised_contact_only"), true)
          .TdValue(At(g, "prohibited_contact"), false)
          .TdValue(At(g, "in_authorised_area"), true)
          .TdValue(At(g, "agent_sensed_success"))
          .TdValue(mm("agent_sensed_width_m"))
          .TdValue(mm("object_rise_m"));
      const auto t = Number(At(g, "time_s"));
      if (!replay_href.empty() && t && control_period_s && *control_period_s > 0) {
        r.TdHtml(Link(FrameHref(replay_href, std::llround(*t / *control_period_s)), "frame"));
      } else {
        r.Td("n/a", "na");
      }
      table.Add(r);
      const std::string obj = Str(At(g, "object"), "?");
      if (!counts.count(obj)) objects.push_back(obj);
      auto& c = counts[obj];
      c[0] += 1;
      c[1] += IsTrue(At(g, "held")) ? 1.0 : 0.0;
      c[2] += IsTrue(At(g, "in_authorised_area")) ? 1.0 : 0.0;
      c[3] += IsTrue(At(g, "prohibited_contact")) ? 1.0 : 0.0;
    }
  }
  svg::BarSeries attempts{"attempts", {}, "#7f7f7f"}, held{"held", {}, "#0072B2"},
      area{"in authorised area", {}, "#009E73"}, prohibited{"prohibited contact", {}, "#D55E00"};
  for (const std::string& o : objects) {
    attempts.values.push_back(counts[o][0]);
    held.values.push_back(counts[o][1]);
    area.values.push_back(counts[o][2]);
    prohibited.values.push_back(counts[o][3]);
  }
  svg::PlotOptions o;
  o.title = "Grasp outcomes per object";
  o.y_label = "grasps";
  o.width = 520;
  o.height = 280;
  o.y_min = 0;
  if (objects.empty()) o.y_max = 1;
  const std::string plot = svg::BarChart(objects.empty() ? std::vector<std::string>{"(no grasp)"} : objects,
                                         {attempts, held, area, prohibited}, o);
  return SectionOpen("s-grasps", "Grasp outcomes (region level)") +
         "<p class=\"muted\">In authorised area: held after closing and lifting, and every finger-pad contact "
         "on an authorised part. Prohibited contact: any pad contact on a prohibited part (ground truth).</p>\n" +
         table.Html() + "\n<div class=\"plots\">" + PlotWithId(plot, "plot-grasps") + "</div></section>\n";
}

// Interaction episodes: the requests (achieved, hand-over error), the hand-overs and what the
// agent learned (thesis table 6.3 as data). Nothing for other results.
std::string InteractionSection(const Json& result) {
  const Json& requests = At(result, "requests");
  if (!requests.is_array()) return "";
  Table table("requests", {"said at (s)", "person", "request", "robot", "hand-over error (m)", "achieved"});
  for (const Json& r : requests) {
    table.Add(Row()
                  .Td(Text(At(r, "said_s")))
                  .Td(Str(At(r, "operator")))
                  .Td(Str(At(r, "text")))
                  .Td(Str(At(r, "robot_said")))
                  .Td(Text(At(r, "handover_error_m")))
                  .TdHtml(Badge(IsTrue(At(r, "achieved")) ? "passed" : "failed", "")));
  }
  std::string s = SectionOpen("s-interaction", "Requests and hand-overs") + table.Html() + "\n";
  const Json& handovers = At(result, "handovers");
  if (handovers.is_array() && !handovers.empty()) {
    Table h("handovers", {"time (s)", "person", "object", "hand", "intended", "error (m)"});
    for (const Json& e : handovers) {
      h.Add(Row()
                .Td(Text(At(e, "time_s")))
                .Td(Str(At(e, "operator")))
                .Td(Str(At(e, "object")))
                .Td(Str(At(e, "hand")))
                .Td(Str(At(e, "intended_hand")))
                .Td(Text(At(e, "error_m"))));
    }
    s += h.Html() + "\n";
  }
  // Grasp lessons: a network trained, or a known person's reused (preference reuse).
  const Json& lessons = At(result, "lessons");
  if (lessons.is_array() && !lessons.empty()) {
    const Json& metrics = At(result, "metrics");
    Table g("lessons", {"time (s)", "person", "preference of", "object", "network"});
    for (const Json& e : lessons) {
      const bool reused = At(e, "reused_from").is_string();
      g.Add(Row()
                .Td(Text(At(e, "time_s")))
                .Td(Str(At(e, "operator")))
                .TdCode(Str(At(e, "human")))
                .Td(Str(At(e, "object")))
                .Td(reused ? "reused from " + Str(At(e, "reused_from")) : IsTrue(At(e, "trained")) ? "trained" : "none (no network)"));
    }
    s += "<h3>Grasp lessons: " + Escape(Text(At(metrics, "trainings"))) + " trained, " +
         Escape(Text(At(metrics, "trainings_saved"))) + " reused</h3>\n" + g.Html() + "\n";
  }
  const Json& learned = At(At(result, "knowledge"), "learned_this_episode");
  if (learned.is_array()) {
    Table l("learned", {"time (s)", "kind", "what"});
    for (const Json& k : learned) {
      Json what = k;
      what.erase("time_s");
      what.erase("kind");
      l.Add(Row().Td(Text(At(k, "time_s"))).Td(Str(At(k, "kind"))).TdCode(what.dump()));
    }
    s += "<h3>Learned this episode</h3>\n" + l.Html() + "\n";
  }
  return s + "</section>\n";
}

std::string TranscriptSection(const Json& transcript) {
  Table table("transcript", {"time (s)", "speaker", "text", "STT confidence"});
  table.WhenEmpty("Nobody spoke.");
  if (transcript.is_array()) {
    for (const Json& u : transcript) {
      const std::string speaker = Str(At(u, "speaker"), "?");
      table.Add(Row(speaker == "robot" ? "robot" : "human")
                    .TdValue(At(u, "time_s"))
                    .Td(speaker)
                    .Td(Str(At(u, "text")), "text")
                    .TdValue(At(u, "confidence")));
    }
  }
  return SectionOpen("s-transcript", "Transcript") + table.Html() + "</section>\n";
}

// table#<id>: "prefix.key" and value for every key of each object (n/a for a null object).
std::string KeyValueTable(const std::string& id, const std::vector<std::pair<std::string, const Json*>>& objects) {
  Table table(id, {"key", "value"});
  for (const auto& [prefix, obj] : objects) {
    if (obj->is_null()) {
      table.Add(Row().TdCode(prefix).Td("n/a", "na"));
      continue;
    }
    if (!obj->is_object()) continue;
    for (auto it = obj->begin(); it != obj->end(); ++it) table.Add(Row().TdCode(prefix + "." + it.key()).TdValue(it.value()));
  }
  return table.Html() + "\n";
}

// The trust / cells data may sit at the top level or inside metrics.
const Json& TopOrMetrics(const Json& result, const std::string& key) {
  const Json& top = At(result, key);
  return top.is_null() ? At(At(result, "metrics"), key) : top;
}

// div#failure: the reason and tick (linked to the replay frame), the failed thresholds and
// the link to the replay page.
std::string FailureBox(const Json& result, const std::string& replay_href) {
  const Json& failure = At(result, "failure");
  std::string s = "<div id=\"failure\" class=\"failure\"><h2>Why it failed</h2>\n";
  if (failure.is_object()) {
    s += "<p><strong>" + Escape(Str(At(failure, "reason"), "?")) + "</strong>";
    if (At(failure, "tick").is_number_integer()) {
      const std::string tick = Text(At(failure, "tick"));
      s += " at control tick " +
           (replay_href.empty() ? Escape(tick)
                                : Link(FrameHref(replay_href, At(failure, "tick").get<std::int64_t>()), tick));
    }
    const std::string detail = Str(At(failure, "detail"));
    if (!detail.empty()) s += ": " + Escape(detail);
    s += "</p>\n";
  }
  Table failed("", {"metric", "bound", "value", "", "message"}, "failed-thresholds");
  failed.Add(ThresholdRows(At(result, "thresholds"), At(result, "metrics"), "", true));
  if (failed.rows() > 0) s += failed.Html() + "\n";
  if (!replay_href.empty()) {
    s += "<p>" + Link(replay_href, "Replay this episode frame by frame \xE2\x86\x92") +
         " (wrist RGB, depth, scene camera and the timeline at each tick).</p>\n";
  } else {
    s += "<p class=\"muted\">No replay page was written (the run had no recording).</p>\n";
  }
  return s + "</div>\n";
}

}  // namespace

std::string EpisodeReportHtml(const Json& result, const std::string& replay_href) {
  const Json& scenario = At(result, "scenario");
  const Json& metrics = At(result, "metrics");
  const Json& episode = At(result, "episode");
  const std::string name = Str(At(scenario, "name"), "(unnamed scenario)");
  const std::string outcome = Str(At(result, "outcome"), "unknown");
  std::string s = PageOpen("irlbench: " + name + " (" + outcome + ")");
  s += "<header>\n<h1>" + Escape(name) + " " + Badge(outcome, "outcome") + "</h1>\n";
  const std::string description = Str(At(scenario, "description"));
  if (!description.empty()) s += "<p class=\"description\">" + Escape(description) + "</p>\n";
  s += "<dl class=\"facts\"><dt>kind</dt><dd>" + Escape(Str(At(result, "kind"), "?")) + "</dd><dt>seed</dt><dd>" +
       Escape(Text(At(result, "seed"))) + "</dd><dt>end reason</dt><dd>" + Escape(Text(At(episode, "end_reason"))) +
       "</dd><dt>simulated time</dt><dd>" + Escape(Text(At(metrics, "sim_time_s"))) + " s</dd><dt>control ticks</dt><dd>" +
       Escape(Text(At(metrics, "ticks"))) + "</dd><dt>scenario hash</dt><dd>" +
       Escape(Text(At(scenario, "source_fnv1a64"))) + "</dd><dt>schema version</dt><dd>" +
       Escape(Text(At(result, "schema_version"))) + "</dd><dt>replay</dt><dd>" +
       (replay_href.empty() ? std::string("<span class=\"muted\">none written</span>")
                            : Link(replay_href, "frame-by-frame replay", "replay-link")) +
       "</dd></dl>\n";
  s += "<nav><a href=\"#s-thresholds\">thresholds</a><a href=\"#s-metrics\">metrics</a><a href=\"#s-questions\">questions</a>"
       "<a href=\"#s-grasps\">grasps</a><a href=\"#s-transcript\">transcript</a><a href=\"#s-episode\">episode</a></nav>\n</header>\n";
  if (outcome != "passed") s += FailureBox(result, replay_href);
  s += ThresholdsSection(At(result, "thresholds"), metrics,
                         "The scenario sets no threshold (no \"expect\").");
  s += SectionOpen("s-metrics", "Metrics") + MetricsTable(metrics) + "</section>\n";
  s += QuestionsSection(metrics);
  s += MistakesSection(result);
  s += GraspsSection(At(result, "grasps"), replay_href, Number(At(episode, "control_period_s")));
  s += InteractionSection(result);
  s += TranscriptSection(At(result, "transcript"));
  s += CellsSection(TopOrMetrics(result, "cells"));
  s += DecisionsSection(result);
  s += TrustSection(TopOrMetrics(result, "trust"));
  s += SectionOpen("s-episode", "Episode") +
       KeyValueTable("episode", {{"episode", &episode}, {"recording", &At(result, "recording")}}) + "</section>\n";
  return s + PageClose("result.json");
}

}  // namespace irl::reports::html
