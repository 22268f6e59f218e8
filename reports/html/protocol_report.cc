#include "reports/html/protocol_report.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "reports/html/bin_learning_section.h"
#include "reports/html/cells_section.h"
#include "reports/html/decision_figures.h"
#include "reports/html/json_fields.h"
#include "reports/html/metric_tables.h"
#include "reports/html/page.h"
#include "reports/html/table.h"
#include "reports/html/tau_histograms.h"
#include "reports/html/trust_section.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {
namespace {

// "12.3 %" for a fraction, "n/a" (class na) for what is not a number.
std::string PercentCell(const Json& v) {
  if (!v.is_number()) return "<td class=\"na\">n/a</td>";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * v.get<double>());
  return "<td class=\"num\">" + Escape(b) + "</td>";
}

// A cell's labels as one text: their values joined with " ".
std::string LabelText(const Json& cell) {
  std::string label;
  const Json& l = At(cell, "labels");
  if (l.is_object()) {
    for (auto it = l.begin(); it != l.end(); ++it) label += (label.empty() ? "" : " ") + Text(it.value());
  }
  return label;
}

// The S-FPR curve of each method: among the decisions acted on (tau below the threshold), the
// grasp success (NPV) against the FPR of the same ROC point; from roc and the class counts.
std::string SfprPlot(const std::vector<std::string>& methods, const Json& trust) {
  std::vector<svg::Series> sfpr;
  for (const std::string& m : methods) {
    const Json& tm = At(trust, m);
    const auto P = Number(At(tm, "failures")), N = Number(At(tm, "successes"));
    if (!P || !N) continue;
    svg::Series series{m, {}, false};
    for (const auto& [fpr, tpr] : RocPoints(At(tm, "roc"))) {
      const double tn = *N * (1.0 - fpr), fn = *P * (1.0 - tpr);
      if (tn + fn > 0.5) series.points.emplace_back(fpr, tn / (tn + fn));
    }
    if (!series.points.empty()) sfpr.push_back(series);
  }
  svg::PlotOptions o;
  o.title = "S-FPR: grasp success among acted decisions vs FPR";
  o.x_label = "false-positive rate (good decisions asked about)";
  o.y_label = "grasp success among acted";
  o.x_min = 0, o.x_max = 1, o.y_max = 1;
  o.width = 520;
  o.height = 340;
  return PlotWithId(svg::LinePlot(sfpr, o), "plot-sfpr");
}

// The trust protocol (result.json trust_protocol, metrics.trust, timing.json trust): the
// table-A.2-style table beside the thesis's figures, the subsets, the S-FPR curve of every
// method, every decision, then the per-method metrics, ROC, tau histograms and reliability.
std::string TrustProtocolSection(const Json& result, const Json& timing) {
  const Json& tp = At(result, "trust_protocol");
  if (!tp.is_object()) return "";
  const Json& trust = At(At(result, "metrics"), "trust");
  const Json& ms = At(At(timing, "trust"), "extra_inference_ms_per_decision");
  const auto beta = Number(At(tp, "beta"));
  const std::string gs = "GS-" + (beta ? svg::Num(100.0 * *beta, 3) : std::string("\xCE\xB2")) + "%-FPR";
  std::string s = SectionOpen("s-trust-protocol", "Trust methods: table A.2 beside the thesis");
  s += "<p class=\"muted\">Positive = wrong = ask; a method asks iff \xCF\x84 \xE2\x89\xA5 " + Escape(Text(At(tp, "tau_thresh"))) +
       ". " + Escape(Str(At(tp, "label_rule"))) + ". " + gs +
       ": grasp success among the decisions acted on at the lowest-FPR point with the highest TPR and FPR \xE2\x89\xA4 " +
       Escape(beta ? svg::Num(*beta, 3) : std::string("?")) + ". Thesis rows (italic): " + Escape(Str(At(tp, "citation"))) +
       ". Extra ms: wall time of the method per decision beyond the acting network (timing.json).</p>\n";
  Table table("trust-table", {"method", "AUROC", Escape(gs), "FPR-100%-TPR", "FPR-95%-TPR", "ECE",
                              "NPV at \xCF\x84_thresh", "ACC at \xCF\x84_thresh", "asked", "extra ms"});
  if (At(tp, "table").is_array()) {
    for (const Json& r : At(tp, "table")) {
      const std::string m = Str(At(r, "method"), "?");
      const auto extra_ms = Number(At(ms, m));
      table.Add(Row("head")
                    .Td(m)
                    .Cell(PercentCell(At(r, "auroc")))
                    .Cell(PercentCell(At(r, "gs_at_beta_fpr")))
                    .Cell(PercentCell(At(r, "fpr_at_100_tpr")))
                    .Cell(PercentCell(At(r, "fpr_at_95_tpr")))
                    .Cell(PercentCell(At(r, "ece")))
                    .Cell(PercentCell(At(r, "npv_at_tau_thresh")))
                    .Cell(PercentCell(At(r, "acc_at_tau_thresh")))
                    .TdValue(At(r, "asked_at_tau_thresh"))
                    .TdValue(extra_ms ? Json(std::round(*extra_ms * 100.0) / 100.0) : Json(nullptr)));
      if (!At(r, "thesis").is_array()) continue;
      for (const Json& f : At(r, "thesis")) {
        table.Add(Row("thesis")
                      .TdHtml("<em>thesis: " + Escape(Str(At(f, "label"))) + "</em>")
                      .Cell(PercentCell(At(f, "auroc")))
                      .Cell(PercentCell(At(f, "gs_at_15_fpr")))
                      .Cell(PercentCell(At(f, "fpr_at_100_tpr")))
                      .Cell(PercentCell(At(f, "fpr_at_95_tpr")))
                      .TdSpan(5));
      }
    }
  }
  s += "<div class=\"wide\">" + table.Html() + "</div>\n";

  // Subsets: decisions, failures and each method's AUROC there.
  std::vector<std::string> methods;
  if (At(tp, "methods").is_array()) {
    for (const Json& m : At(tp, "methods")) methods.push_back(Str(m, "?"));
  }
  std::vector<std::string> headers = {"subset", "kind", "decisions", "wrong"};
  for (const std::string& m : methods) headers.push_back("AUROC " + Escape(m));
  Table subsets("trust-subsets", headers);
  if (At(tp, "subsets").is_array()) {
    for (const Json& sub : At(tp, "subsets")) {
      const std::string name = Str(At(sub, "name"), "?");
      Row r;
      r.Td(name).TdValue(At(sub, "kind")).TdValue(At(sub, "decisions")).TdValue(At(sub, "wrong"));
      for (const std::string& m : methods) r.Cell(PercentCell(At(At(At(trust, m), "auroc_by_subset"), name)));
      subsets.Add(r);
    }
  }
  s += "<h3>Evaluation subsets</h3>\n" + subsets.Html() + "\n";
  s += "<div class=\"plots\">" + SfprPlot(methods, trust) + "</div>\n";
  const std::string histograms = SharedTauHistograms(tp);
  if (!histograms.empty()) {
    s += "<h3>\xCF\x84 of good and wrong decisions (each class as a fraction of its decisions; every method on the same "
         "axes)</h3>\n" + histograms;
  }

  // Every decision, folded.
  const Json& decisions = At(tp, "decisions");
  if (decisions.is_array()) {
    headers = {"cell", "subset", "model", "occluder", "pose (x, y, yaw)", "wrong"};
    for (const std::string& m : methods) headers.push_back("\xCF\x84 " + Escape(m));
    headers.push_back("failure");
    Table every("trust-decisions", headers);
    for (const Json& d : decisions) {
      const Json& pose = At(d, "pose");
      Row r(IsTrue(At(d, "wrong")) ? "fail" : "");
      r.TdValue(At(d, "cell")).TdValue(At(d, "subset")).TdValue(At(d, "model")).TdValue(At(d, "occluder"));
      r.Td(Text(At(pose, "x")) + ", " + Text(At(pose, "y")) + ", " + Text(At(pose, "yaw_deg")));
      r.TdValue(At(d, "wrong"), false);
      for (const std::string& m : methods) r.TdValue(At(At(d, "tau"), m));
      every.Add(r.TdValue(At(d, "failure_kind")));
    }
    s += "<details><summary>All " + std::to_string(decisions.size()) +
         " decisions (\xCF\x84 per method, ground-truth label)</summary>\n<div class=\"wide\">" + every.Html() +
         "</div></details>\n";
  }
  return s + "</section>\n" + TrustSection(trust);
}

// section#s-tables: one table per thesis table, ours beside the thesis's number.
std::string ThesisTablesSection(const Json& tables) {
  std::string s = SectionOpen("s-tables", "Ours beside the thesis");
  int index = 0;
  if (tables.is_array()) {
    for (const Json& t : tables) {
      const std::string id = "thesis-table-" + Slug(Str(At(t, "table"), std::to_string(index)));
      s += "<h3>Table " + Escape(Str(At(t, "table"), "?")) + "</h3>\n";
      const std::string citation = Str(At(t, "citation"));
      if (!citation.empty()) s += "<p class=\"muted\">Thesis numbers: " + Escape(citation) + "</p>\n";
      std::set<std::string> label_keys;
      for (const Json& r : At(t, "rows")) {
        const Json& l = At(r, "labels");
        if (l.is_object()) {
          for (auto it = l.begin(); it != l.end(); ++it) label_keys.insert(it.key());
        }
      }
      std::vector<std::string> headers;
      for (const auto& k : label_keys) headers.push_back(Escape(k));
      for (const char* h : {"ours (grasp in authorised area)", "thesis", "ours \xE2\x89\xA5 thesis", "prohibited contact",
                            "ours, thesis's rule (caught by the authorised area)"}) {
        headers.push_back(h);
      }
      Table table(id, headers, "thesis-table");
      if (At(t, "rows").is_array()) {
        for (const Json& r : At(t, "rows")) {
          const Json& meets = At(r, "meets_thesis");
          Row row(meets.is_boolean() && !meets.get<bool>() ? "fail" : "");
          for (const auto& k : label_keys) row.TdValue(At(At(r, "labels"), k));
          row.TdValue(At(r, "ours")).TdValue(At(r, "thesis")).TdValue(meets, true).TdValue(At(r, "prohibited_contact_rate"));
          row.TdValue(At(r, "ours_thesis_rule"));
          table.Add(row);
        }
      }
      s += table.Html() + "\n";
      ++index;
    }
  }
  if (index == 0) s += "<p class=\"muted\">The result has no tables.</p>\n";
  return s + "</section>\n";
}

// section#s-attempts: every grasp attempt of every cell not in the authorised area or with a
// prohibited contact.
std::string FailedAttemptsSection(const Json& cells) {
  Table table("attempts", {"cell", "attempt", "pose / layout", "outcome", "parts touched", "grasp (B)"});
  table.WhenEmpty("None.");
  if (cells.is_array()) {
    for (const Json& cell : cells) {
      const Json& attempts = At(cell, "attempts");
      if (!attempts.is_array()) continue;
      const std::string label = LabelText(cell);
      for (std::size_t k = 0; k < attempts.size(); ++k) {
        const Json& a = attempts[k];
        if (IsTrue(At(a, "in_authorised_area")) && !IsTrue(At(a, "prohibited_contact"))) continue;
        const Json& pose = At(a, "pose");
        const std::string where = pose.is_object() ? "x " + Text(At(pose, "x")) + ", y " + Text(At(pose, "y")) +
                                                         ", yaw " + Text(At(pose, "yaw_deg"))
                                                   : "layout " + Text(At(a, "layout")) + ", " + Text(At(a, "target"));
        const Json& g = At(a, "grasp");
        const std::string grasp = g.is_object() ? Text(At(g, "x")) + ", " + Text(At(g, "y")) + ", " +
                                                      Text(At(g, "z")) + ", " + Text(At(g, "theta"))
                                                : "n/a";
        table.Add(Row()
                      .Td(label)
                      .TdNum(static_cast<long long>(k + 1))
                      .Td(where)
                      .TdValue(At(a, "outcome"))
                      .TdValue(At(a, "parts_touched"))
                      .TdCode(grasp));
      }
    }
  }
  return SectionOpen("s-attempts", "Failed attempts") + "<div class=\"wide\">" + table.Html() + "</div></section>\n";
}

// section#s-timing: training and wall seconds per cell (timing.json "cells").
std::string TimingSection(const Json& timing) {
  Table table("timing", {"cell", "training s", "cell wall s"});
  const Json& cells = At(timing, "cells");
  if (cells.is_array()) {
    for (const Json& c : cells) table.Add(Row().Td(LabelText(c)).TdValue(At(c, "training_s")).TdValue(At(c, "wall_s")));
  }
  return SectionOpen("s-timing", "Timing (wall, from timing.json)") + table.Html() + "</section>\n";
}

}  // namespace

std::string ProtocolReportHtml(const Json& result, const Json& timing, const Json& pictures) {
  const Json& protocol = At(result, "protocol");
  const Json& metrics = At(result, "metrics");
  const std::string name = Str(At(protocol, "name"), "(unnamed protocol)");
  const std::string outcome = Str(At(result, "outcome"), "unknown");
  const std::string pictures_html = DecisionPicturesSection(At(metrics, "cells"), pictures);
  std::string s = PageOpen("irlbench protocol: " + name + " (" + outcome + ")");
  s += "<header>\n<h1>" + Escape(name) + " " + Badge(outcome, "outcome") + "</h1>\n";
  const std::string description = Str(At(protocol, "description"));
  if (!description.empty()) s += "<p class=\"description\">" + Escape(description) + "</p>\n";
  const Json& training = At(result, "training");
  s += "<dl class=\"facts\"><dt>kind</dt><dd>" + Escape(Str(At(result, "kind"), "?")) + "</dd><dt>seed</dt><dd>" +
       Escape(Text(At(result, "seed"))) + "</dd><dt>grasp attempts</dt><dd>" + Escape(Text(At(metrics, "grasp_attempts"))) +
       "</dd><dt>evaluation poses per cell</dt><dd>" + Escape(Text(At(result, "evaluation_poses"))) +
       "</dd><dt>training tuples per demonstration</dt><dd>" + Escape(Text(At(training, "tuples_per_demonstration"))) + " x " +
       Escape(Text(At(training, "epochs"))) + " epochs</dd><dt>pretrained encoder</dt><dd>" +
       Escape(Text(At(training, "use_pretrained"))) + "</dd><dt>protocol hash</dt><dd>" +
       Escape(Text(At(protocol, "source_fnv1a64"))) + "</dd><dt>wall time</dt><dd>" + Escape(Text(At(timing, "wall_s"))) +
       " s</dd></dl>\n";
  s += "<nav><a href=\"#s-tables\">thesis tables</a><a href=\"#s-thresholds\">thresholds</a><a href=\"#s-notes\">notes</a>"
       "<a href=\"#s-cells\">cells</a><a href=\"#s-attempts\">failed attempts</a><a href=\"#s-timing\">timing</a>" +
       std::string(pictures_html.empty() ? "" : "<a href=\"#s-pictures\">pictures</a>") +
       std::string(At(result, "trust_protocol").is_object() ? "<a href=\"#s-trust-protocol\">trust methods</a>" : "") +
       "</nav>\n</header>\n";
  s += ThesisTablesSection(At(result, "tables"));
  s += ThresholdsSection(At(result, "thresholds"), metrics, "The protocol sets no threshold (no \"expect\").");
  s += SectionOpen("s-notes", "Notes");
  const Json& notes = At(result, "notes");
  if (notes.is_array() && !notes.empty()) {
    s += "<ul id=\"notes\">\n";
    for (const Json& n : notes) s += "<li>" + Escape(Text(n)) + "</li>\n";
    s += "</ul>\n";
  } else {
    s += "<p class=\"muted\">No notes: every cell met its figure and every gesture was seen.</p>\n";
  }
  s += "</section>\n";
  s += SectionOpen("s-metrics", "Metrics") + MetricsTable(metrics) + "</section>\n";
  s += TrustProtocolSection(result, timing);
  s += BinLearningSection(metrics);
  s += CellsSection(At(metrics, "cells"));
  s += FailedAttemptsSection(At(metrics, "cells"));
  s += pictures_html;
  s += TimingSection(timing);
  return s + PageClose("result.json and timing.json");
}

}  // namespace irl::reports::html
