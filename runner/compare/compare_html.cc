// compare.html of `irlbench compare`: one self-contained page (inline CSS and SVG, no script,
// no external resource): the totals, bar plots of the deltas, and every metric that differs
// in a table sorted worst first, then the unchanged ones folded.
#include <algorithm>
#include <cmath>
#include <string>

#include "reports/svg_plot.h"
#include "runner/compare/compare.h"
#include "runner/input/json_reader.h"

namespace irl::runner::compare {
namespace {

namespace svg = reports::svg;

constexpr std::size_t kMaxBars = 40;  // bars per plot; the table lists everything

std::string Text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "n/a";
  if (v.is_number_float()) return FormatNumber(v.get<double>());
  return v.dump();
}

std::string IntervalText(const std::optional<Interval>& i) {
  return i ? "[" + svg::Num(i->lo, 3) + ", " + svg::Num(i->hi, 3) + "]" : "";
}

std::string RowClass(const MetricComparison& m) {
  if (m.regression) return "regression";
  switch (m.verdict) {
    case Verdict::kWorse:
      return "worse";
    case Verdict::kBetter:
      return "better";
    case Verdict::kWithinNoise:
      return "noise";
    case Verdict::kSame:
      return "same";
    default:
      return "presence";
  }
}

std::string Row(const EntryComparison& e, const MetricComparison& m) {
  std::string s = "<tr class=\"" + RowClass(m) + "\"><td>" + svg::Escape(e.name) + "</td><td>" + svg::Escape(m.metric) +
                  "</td><td>" + reports::DirectionName(m.direction) + "</td><td class=\"num\">" +
                  svg::Escape(Text(m.base)) + "</td><td class=\"num\">" + svg::Escape(Text(m.new_value)) +
                  "</td><td class=\"num\">" + (m.delta ? svg::Escape(svg::Num(*m.delta, 4)) : "") + "</td><td>" +
                  svg::Escape(IntervalText(m.base_interval)) + (m.base_interval ? " &rarr; " : "") +
                  svg::Escape(IntervalText(m.new_interval)) + "</td><td>" + VerdictName(m.verdict) +
                  (m.regression ? " <b>(regression)</b>" : "") + "</td><td>" + svg::Escape(m.rule) + "</td></tr>\n";
  return s;
}

// A bar plot of the deltas of the differing metrics whose kind is in `kinds`.
std::string DeltaPlot(const Comparison& c, const std::vector<reports::MetricKind>& kinds, const std::string& title) {
  std::vector<std::string> categories;
  reports::svg::BarSeries series;
  series.name = "new - base";
  series.colour = "#0072B2";
  for (const auto& [e, m] : WorstFirst(c)) {
    if (!m->delta || *m->delta == 0.0) continue;
    if (std::find(kinds.begin(), kinds.end(), m->kind) == kinds.end()) continue;
    if (categories.size() >= kMaxBars) break;
    // The verdict leads the label (labels may be cut): x regression, ! worse, ~ within noise, + better.
    const char* mark = m->regression                       ? "x "
                       : m->verdict == Verdict::kWorse       ? "! "
                       : m->verdict == Verdict::kWithinNoise ? "~ "
                                                             : "+ ";
    categories.push_back(mark + (c.entries.size() > 1 ? e->name + ": " : "") + m->metric);
    series.values.push_back(*m->delta);
  }
  if (categories.empty()) return "";
  reports::svg::PlotOptions o;
  o.title = title;
  o.y_label = "delta (new - base)";
  o.x_label = "x regression, ! worse (tolerated), ~ within noise, + better";
  o.width = std::max<int>(480, std::min<int>(1100, 60 + 40 * static_cast<int>(categories.size())));
  o.height = 360;
  return "<figure>" + svg::BarChart(categories, {series}, o) + "</figure>\n";
}

}  // namespace

std::string CompareHtml(const Comparison& c) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>irlbench compare: " + svg::Escape(c.name) +
      "</title>\n<style>\n"
      "body{font-family:sans-serif;margin:1.5em;color:#222}table{border-collapse:collapse;font-size:13px}\n"
      "td,th{border:1px solid #ccc;padding:3px 6px;text-align:left}td.num{text-align:right;font-family:monospace}\n"
      "tr.regression{background:#f8c9c4}tr.worse{background:#fbe6d0}tr.better{background:#d6f0d8}\n"
      "tr.noise{background:#eef0f6}tr.presence{background:#f4f4f4}.verdict{font-size:1.3em;font-weight:bold}\n"
      ".passed{color:#1a7f37}.regressed{color:#b3261e}figure{margin:1em 0}code{background:#f2f2f2}\n"
      "</style></head><body>\n";
  h += "<h1>irlbench compare: " + svg::Escape(c.kind) + " <code>" + svg::Escape(c.name) + "</code></h1>\n";
  const bool bad = c.regressed();
  h += "<p class=\"verdict " + std::string(bad ? "regressed" : "passed") + "\">" +
       (bad ? std::to_string(c.regressions) + " regression(s) beyond tolerance" : std::string("no regression beyond tolerance")) +
       (c.identity ? std::string(c.identity->identical ? "; byte-identical" : "; NOT identical") : std::string()) + "</p>\n";
  h += "<p>BASE <code>" + svg::Escape(c.base_dir) + "</code> (" + svg::Escape(c.base_outcome) + "), NEW <code>" +
       svg::Escape(c.new_dir) + "</code> (" + svg::Escape(c.new_outcome) + "); tolerances: " +
       (c.tolerance_file.empty() ? std::string("defaults (exact; rates within noise)")
                                 : "<code>" + svg::Escape(c.tolerance_file) + "</code>") +
       "</p>\n";
  h += "<p>" + std::to_string(c.entries.size()) + " entries: " + std::to_string(c.changed.size()) + " changed, " +
       std::to_string(c.added.size()) + " added, " + std::to_string(c.removed.size()) + " removed. " +
       std::to_string(c.metrics_compared) + " metrics: " + std::to_string(c.better) + " better, " +
       std::to_string(c.worse) + " worse, " + std::to_string(c.within_noise) + " within noise, " +
       std::to_string(c.same) + " same.</p>\n";
  if (c.identity) h += "<p>Identity: " + svg::Escape(c.identity->message) + "</p>\n";
  for (const std::string& a : c.added) h += "<p>Added entry: <code>" + svg::Escape(a) + "</code></p>\n";
  for (const std::string& r : c.removed) h += "<p>Removed entry: <code>" + svg::Escape(r) + "</code></p>\n";

  h += "<h2>Deltas</h2>\n";
  const std::string rates = DeltaPlot(c, {reports::MetricKind::kRate, reports::MetricKind::kScore, reports::MetricKind::kBool},
                                      "rates, scores and booleans (new - base)");
  const std::string counts =
      DeltaPlot(c, {reports::MetricKind::kCount, reports::MetricKind::kValue}, "counts and values (new - base)");
  h += rates + counts;
  if (rates.empty() && counts.empty()) h += "<p>No numeric metric differs.</p>\n";

  const std::string head =
      "<table><thead><tr><th>entry</th><th>metric</th><th>direction</th><th>base</th><th>new</th><th>delta</th>"
      "<th>95 % intervals</th><th>verdict</th><th>rule</th></tr></thead><tbody>\n";
  std::string differing, same;
  int n_same = 0;
  for (const auto& [e, m] : WorstFirst(c)) {
    if (m->verdict == Verdict::kSame) {
      same += Row(*e, *m);
      ++n_same;
    } else {
      differing += Row(*e, *m);
    }
  }
  h += "<h2>Metrics that differ (worst first)</h2>\n";
  h += differing.empty() ? "<p>None.</p>\n" : head + differing + "</tbody></table>\n";
  h += "<details><summary>" + std::to_string(n_same) + " unchanged metric(s)</summary>\n" +
       (same.empty() ? std::string() : head + same + "</tbody></table>\n") + "</details>\n";
  h += "<p>Verdict rules, tolerance file and exit codes: docs/compare.md.</p>\n</body></html>\n";
  return h;
}

}  // namespace irl::runner::compare
