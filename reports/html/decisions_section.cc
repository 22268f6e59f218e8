#include "reports/html/decisions_section.h"

#include "reports/html/page.h"
#include "reports/html/table.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {
namespace {

// table#decisions inside a <details>, or "" when the result lists no decision.
std::string EveryDecision(const Json& decisions) {
  if (!decisions.is_array()) return "";
  Table table("decisions", {"#", "time (s)", "case", "object", "\xCF\x84", "\xCF\x84<sub>thresh</sub>", "asked",
                            "wrong", "parts touched (copy)", "executed right"});
  for (const Json& d : decisions) {
    std::string parts;
    for (const Json& p : At(At(d, "counterfactual"), "parts_touched")) parts += (parts.empty() ? "" : ", ") + Str(p);
    table.Add(Row(IsTrue(At(d, "wrong")) ? "fail" : "")
                  .TdValue(At(d, "index"))
                  .TdValue(At(d, "time_s"))
                  .TdValue(At(d, "case"))
                  .TdValue(At(d, "object_id"))
                  .TdValue(At(d, "tau"))
                  .TdValue(At(d, "threshold"))
                  .TdValue(At(d, "asked"))
                  .TdValue(At(d, "wrong"), false)
                  .Td(parts)
                  .TdValue(At(d, "executed_right")));
  }
  return "<details><summary>All " + std::to_string(decisions.size()) + " decisions</summary>\n<div class=\"wide\">" +
         table.Html() + "</div></details>\n";
}

}  // namespace

std::string DecisionsSection(const Json& result) {
  const Json& td = At(result, "trust_decisions");
  const Json& blocks = At(td, "blocks");
  if (!blocks.is_array() || blocks.empty()) return "";
  std::string s = SectionOpen("s-decisions", "Acting or asking: decisions per block") + "<p>Method <code>" +
                  Escape(Str(At(td, "method"))) + "</code>, " + Text(At(td, "block")) +
                  " decisions per block; labels from executing each decided grasp on a copy of the state" +
                  (IsTrue(At(td, "counterfactual")) ? "" : " (off: no labels)") +
                  ". Positive = failure = ask: FN are missed alarms (acted and wrong), FP false alarms.</p>\n";
  Table table("decision-blocks", {"block", "decisions", "questions", "asked", "TP", "FP", "TN", "FN", "NPV", "ACC",
                                  "\xCF\x84<sub>thresh</sub>"});
  svg::Series questions{"questions", {}, true}, fn{"missed alarms (FN)", {}, true}, fp{"false alarms (FP)", {}, true};
  for (const Json& b : blocks) {
    const bool missed = Number(At(b, "fn")).value_or(0) > 0;
    const std::string threshold_min = Text(At(b, "threshold_min")), threshold_max = Text(At(b, "threshold_max"));
    table.Add(Row(missed ? "fail" : "")
                  .TdValue(At(b, "block"))
                  .TdHtml(Text(At(b, "first_decision")) + "&ndash;" + Text(At(b, "last_decision")))
                  .TdValue(At(b, "questions"))
                  .TdValue(At(b, "asked"))
                  .TdValue(At(b, "tp"))
                  .TdValue(At(b, "fp"))
                  .TdValue(At(b, "tn"))
                  .TdValue(At(b, "fn"), false)
                  .TdValue(At(b, "npv"))
                  .TdValue(At(b, "acc"))
                  .TdHtml(threshold_min + (threshold_min == threshold_max ? "" : "&ndash;" + threshold_max)));
    const double k = Number(At(b, "block")).value_or(0);
    questions.points.emplace_back(k, Number(At(b, "questions")).value_or(0));
    fn.points.emplace_back(k, Number(At(b, "fn")).value_or(0));
    fp.points.emplace_back(k, Number(At(b, "fp")).value_or(0));
  }
  const Json& all = At(td, "as_decided");
  table.Add(Row()
                .Td("all")
                .TdValue(At(all, "decisions"))
                .Td("")
                .TdValue(At(all, "asked"))
                .TdValue(At(all, "tp"))
                .TdValue(At(all, "fp"))
                .TdValue(At(all, "tn"))
                .TdValue(At(all, "fn"), false)
                .TdValue(At(all, "npv"))
                .TdValue(At(all, "acc"))
                .Td(""));
  s += table.Html() + "\n";
  svg::PlotOptions o;
  o.title = "Questions and alarms per block";
  o.x_label = "block of decisions";
  o.y_label = "count";
  o.width = 520;
  o.height = 300;
  s += "<div class=\"plots\">" + PlotWithId(svg::LinePlot({questions, fp, fn}, o), "plot-blocks") + "</div>\n";
  return s + EveryDecision(At(result, "decisions")) + "</section>\n";
}

}  // namespace irl::reports::html
