// Small, dependency-free SVG plots for report.html: line plots (and ROC curves), histograms,
// reliability diagrams and bar charts, with axes, ticks, labels and a legend.
//
// Output is deterministic text (fixed number formatting, no locale, no randomness, no time),
// so the same data give the same bytes. Every text is XML-escaped. Each plot is one
// <svg class="plot" data-kind="..."> element with a <title>, sized in CSS pixels, that can be
// inlined in HTML. Non-finite values are skipped; an empty plot says "no data".
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace irl::reports::svg {

// Escapes & < > " ' for XML/HTML text and attribute values.
std::string Escape(const std::string& text);

// Deterministic short number text: "%.*g" in the C locale, "-0" printed as "0".
std::string Num(double v, int significant = 4);

// "Nice" tick values (1, 2, 5 x 10^k steps) covering [lo, hi], about `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target = 5);

// The i-th colour of the fixed palette (colour-blind friendly, Okabe-Ito).
std::string PaletteColour(int i);

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 480;   // px
  int height = 300;  // px
  // Axis ranges; unset = from the data (with nice ticks).
  std::optional<double> x_min, x_max, y_min, y_max;
};

struct Series {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in the given order
  bool markers = true;
};

// Lines through each series' points, with markers and a legend.
std::string LinePlot(const std::vector<Series>& series, const PlotOptions& options);

// ROC curves: x = false-positive rate, y = true-positive rate, both in [0, 1], with the
// chance diagonal. A series' name should carry its AUROC when known ("TrustNet (0.91)").
std::string RocPlot(const std::vector<Series>& curves, PlotOptions options);

struct HistogramSeries {
  std::string name;
  std::vector<double> counts;  // counts[i] is in [edges[i], edges[i+1])
};

// Overlaid (side-by-side within each bin) histograms sharing the bin edges.
// edges.size() must be counts.size() + 1 for every series, else "no data" is drawn.
std::string Histogram(const std::vector<double>& edges, const std::vector<HistogramSeries>& series,
                      const PlotOptions& options);

struct ReliabilityBin {
  double confidence = 0.0;  // mean predicted probability in the bin, [0, 1]
  double accuracy = 0.0;    // observed frequency in the bin, [0, 1]
  double count = 0.0;       // samples in the bin (drawn as the bar's label)
};

// Reliability diagram: accuracy vs confidence bars with the perfect-calibration diagonal.
std::string ReliabilityDiagram(const std::vector<ReliabilityBin>& bins, PlotOptions options);

struct BarSeries {
  std::string name;
  std::vector<std::optional<double>> values;  // one per category; nullopt = "n/a"
  std::string colour;                         // empty = palette
};

// Grouped vertical bars: for each category, one bar per series. A missing value is drawn
// as "n/a" instead of a bar (a metric that does not apply is never shown as 0).
std::string BarChart(const std::vector<std::string>& categories, const std::vector<BarSeries>& series,
                     const PlotOptions& options);

}  // namespace irl::reports::svg
