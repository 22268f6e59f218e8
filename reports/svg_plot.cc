#include "reports/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace irl::reports::svg {
namespace {

constexpr double kCharWidthPx = 6.2;  // average glyph width at 11 px, for layout only
constexpr int kMaxCategoryChars = 22;
constexpr std::size_t kMaxLegendChars = 40;

// Pixel coordinates with one decimal: enough for a screen, short, deterministic.
std::string Px(double v) {
  if (std::fabs(v) < 0.05) v = 0.0;
  char b[32];
  std::snprintf(b, sizeof(b), "%.1f", v);
  return b;
}

bool Finite(double v) { return std::isfinite(v); }

std::string Shorten(const std::string& s, std::size_t n) {
  if (s.size() <= n) return s;
  // Cut at a UTF-8 character boundary.
  std::size_t cut = n - 1;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut) + "\xE2\x80\xA6";  // …
}

// The plot area in pixels and the data range it shows.
struct Frame {
  double left = 0, top = 0, right = 0, bottom = 0;  // px
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;            // data
  double X(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
  double Y(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

// Makes [lo, hi] non-empty. A bound the caller fixed (an option) stays; the other moves.
void Range(double* lo, double* hi, bool lo_fixed = false, bool hi_fixed = false) {
  if (*hi > *lo) return;
  const double pad = std::fabs(*lo) > 0 ? std::fabs(*lo) * 0.5 : 1.0;
  if (lo_fixed && !hi_fixed) {
    *hi = *lo + pad;
  } else if (hi_fixed && !lo_fixed) {
    *lo = *hi - pad;
  } else {
    *lo -= pad;
    *hi += pad;
  }
}

std::string Open(const PlotOptions& o, const std::string& kind) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" data-kind=\"" + kind +
                  "\" width=\"" + std::to_string(o.width) + "\" height=\"" + std::to_string(o.height) +
                  "\" viewBox=\"0 0 " + std::to_string(o.width) + " " + std::to_string(o.height) +
                  "\" role=\"img\" font-family=\"sans-serif\" font-size=\"11\">";
  s += "<title>" + Escape(o.title.empty() ? kind : o.title) + "</title>";
  s += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(o.width) + "\" height=\"" +
       std::to_string(o.height) + "\" fill=\"#ffffff\"/>";
  if (!o.title.empty()) {
    s += "<text class=\"plot-title\" x=\"" + Px(o.width / 2.0) +
         "\" y=\"16\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" + Escape(o.title) +
         "</text>";
  }
  return s;
}

std::string NoData(const PlotOptions& o, const std::string& kind) {
  return Open(o, kind) + "<text class=\"no-data\" x=\"" + Px(o.width / 2.0) + "\" y=\"" +
         Px(o.height / 2.0) + "\" text-anchor=\"middle\" fill=\"#666666\">no data</text></svg>";
}

Frame MakeFrame(const PlotOptions& o, double bottom_margin) {
  Frame f;
  f.left = 58;
  f.right = o.width - 14;
  f.top = o.title.empty() ? 12 : 28;
  f.bottom = o.height - bottom_margin;
  return f;
}

// Axis box, grid, ticks and labels. x_ticks empty = no x ticks (categorical axes).
std::string Axes(const Frame& f, const PlotOptions& o, const std::vector<double>& x_ticks,
                 const std::vector<double>& y_ticks) {
  std::string s = "<g class=\"axes\">";
  for (double t : y_ticks) {
    const double y = f.Y(t);
    s += "<line x1=\"" + Px(f.left) + "\" y1=\"" + Px(y) + "\" x2=\"" + Px(f.right) + "\" y2=\"" + Px(y) +
         "\" stroke=\"#e4e4e4\"/>";
    s += "<text x=\"" + Px(f.left - 5) + "\" y=\"" + Px(y + 4) + "\" text-anchor=\"end\">" + Escape(Num(t)) +
         "</text>";
  }
  for (double t : x_ticks) {
    const double x = f.X(t);
    s += "<line x1=\"" + Px(x) + "\" y1=\"" + Px(f.top) + "\" x2=\"" + Px(x) + "\" y2=\"" + Px(f.bottom) +
         "\" stroke=\"#e4e4e4\"/>";
    s += "<line x1=\"" + Px(x) + "\" y1=\"" + Px(f.bottom) + "\" x2=\"" + Px(x) + "\" y2=\"" +
         Px(f.bottom + 4) + "\" stroke=\"#333333\"/>";
    s += "<text x=\"" + Px(x) + "\" y=\"" + Px(f.bottom + 15) + "\" text-anchor=\"middle\">" +
         Escape(Num(t)) + "</text>";
  }
  s += "<rect x=\"" + Px(f.left) + "\" y=\"" + Px(f.top) + "\" width=\"" + Px(f.right - f.left) +
       "\" height=\"" + Px(f.bottom - f.top) + "\" fill=\"none\" stroke=\"#333333\"/>";
  if (!o.x_label.empty()) {
    s += "<text class=\"x-label\" x=\"" + Px((f.left + f.right) / 2) + "\" y=\"" + Px(o.height - 6) +
         "\" text-anchor=\"middle\">" + Escape(o.x_label) + "</text>";
  }
  if (!o.y_label.empty()) {
    const double cy = (f.top + f.bottom) / 2;
    s += "<text class=\"y-label\" x=\"14\" y=\"" + Px(cy) + "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " +
         Px(cy) + ")\">" + Escape(o.y_label) + "</text>";
  }
  return s + "</g>";
}

struct LegendItem {
  std::string name;
  std::string colour;
  bool dashed = false;
};

enum class Corner { kTopRight, kBottomRight, kTopLeft };

// A legend box in a corner of the plot area.
std::string Legend(const Frame& f, const std::vector<LegendItem>& items, Corner corner) {
  if (items.empty()) return "";
  std::size_t longest = 0;
  for (const auto& i : items) longest = std::max(longest, std::min<std::size_t>(i.name.size(), kMaxLegendChars));
  const double w = 30 + longest * kCharWidthPx, h = 6 + 15.0 * items.size();
  const double x = corner == Corner::kTopLeft ? f.left + 6 : f.right - w - 6;
  const double y = corner == Corner::kBottomRight ? f.bottom - h - 6 : f.top + 6;
  std::string s = "<g class=\"legend\"><rect x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" width=\"" + Px(w) +
                  "\" height=\"" + Px(h) + "\" fill=\"#ffffff\" fill-opacity=\"0.85\" stroke=\"#cccccc\"/>";
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double ly = y + 13 + 15.0 * i;
    s += "<line x1=\"" + Px(x + 6) + "\" y1=\"" + Px(ly - 4) + "\" x2=\"" + Px(x + 22) + "\" y2=\"" + Px(ly - 4) +
         "\" stroke=\"" + items[i].colour + "\" stroke-width=\"3\"" +
         (items[i].dashed ? " stroke-dasharray=\"4 3\"" : "") + "/>";
    s += "<text x=\"" + Px(x + 26) + "\" y=\"" + Px(ly) + "\">" + Escape(Shorten(items[i].name, kMaxLegendChars)) + "</text>";
  }
  return s + "</g>";
}

std::string Diagonal(const Frame& f, double a, double b) {
  return "<line class=\"diagonal\" x1=\"" + Px(f.X(a)) + "\" y1=\"" + Px(f.Y(a)) + "\" x2=\"" + Px(f.X(b)) +
         "\" y2=\"" + Px(f.Y(b)) + "\" stroke=\"#999999\" stroke-dasharray=\"4 3\"/>";
}

std::string LineOrRoc(const std::vector<Series>& series, const PlotOptions& o, const std::string& kind,
                      bool diagonal) {
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (const auto& s : series) {
    for (const auto& [x, y] : s.points) {
      if (!Finite(x) || !Finite(y)) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  if (x0 > x1) return NoData(o, kind);
  x0 = o.x_min.value_or(x0), x1 = o.x_max.value_or(x1);
  y0 = o.y_min.value_or(y0), y1 = o.y_max.value_or(y1);
  Range(&x0, &x1, o.x_min.has_value(), o.x_max.has_value());
  Range(&y0, &y1, o.y_min.has_value(), o.y_max.has_value());
  const std::vector<double> xt = NiceTicks(x0, x1), yt = NiceTicks(y0, y1);
  // Widen data-driven ranges to the outer ticks so the axes end on a labelled value.
  if (!o.x_min && !xt.empty()) x0 = std::min(x0, xt.front());
  if (!o.x_max && !xt.empty()) x1 = std::max(x1, xt.back());
  if (!o.y_min && !yt.empty()) y0 = std::min(y0, yt.front());
  if (!o.y_max && !yt.empty()) y1 = std::max(y1, yt.back());
  Frame f = MakeFrame(o, 40);
  f.x0 = x0, f.x1 = x1, f.y0 = y0, f.y1 = y1;
  std::string s = Open(o, kind) + Axes(f, o, xt, yt);
  if (diagonal) s += Diagonal(f, std::max(x0, y0), std::min(x1, y1));
  std::vector<LegendItem> legend;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string colour = PaletteColour(static_cast<int>(i));
    std::string pts;
    for (const auto& [x, y] : series[i].points) {
      if (!Finite(x) || !Finite(y)) continue;
      if (!pts.empty()) pts += ' ';
      pts += Px(f.X(x)) + "," + Px(f.Y(y));
    }
    s += "<g class=\"series\" data-name=\"" + Escape(series[i].name) + "\"><polyline points=\"" + pts +
         "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"/>";
    if (series[i].markers) {
      for (const auto& [x, y] : series[i].points) {
        if (!Finite(x) || !Finite(y)) continue;
        s += "<circle cx=\"" + Px(f.X(x)) + "\" cy=\"" + Px(f.Y(y)) + "\" r=\"2.5\" fill=\"" + colour + "\"/>";
      }
    }
    s += "</g>";
    if (!series[i].name.empty()) legend.push_back({series[i].name, colour});
  }
  if (diagonal) legend.push_back({"chance", "#999999", true});
  s += Legend(f, legend, diagonal ? Corner::kBottomRight : Corner::kTopRight);
  return s + "</svg>";
}

}  // namespace

std::string Escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        // Control characters other than tab/newline are not valid XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += "\xEF\xBF\xBD";  // U+FFFD
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string Num(double v, int significant) {
  if (!Finite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (v == 0.0) return "0";
  char b[48];
  std::snprintf(b, sizeof(b), "%.*g", significant, v);
  std::string s = b;
  if (s == "-0") s = "0";
  return s;
}

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!Finite(lo) || !Finite(hi) || target < 1) return ticks;
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) return {lo};
  const double raw = (hi - lo) / target;
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  const double mag = std::pow(10.0, e);
  const double r = raw / mag;
  const int m = r < 1.5 ? 1 : r < 3 ? 2 : r < 7 ? 5 : 10;
  const double step = m * mag;
  // Tick k is k * m * 10^e, computed as an integer over an exact power of ten so that it is
  // the double nearest the decimal value (0.6, not 0.6000000000000001).
  const double p10 = std::pow(10.0, std::abs(e));
  auto tick = [&](long long k) { return e >= 0 ? static_cast<double>(k * m) * p10 : static_cast<double>(k * m) / p10; };
  long long k = static_cast<long long>(std::floor(lo / step + 1e-9));
  for (int i = 0; i < 100; ++i, ++k) {
    const double t = tick(k);
    ticks.push_back(t == 0.0 ? 0.0 : t);
    if (t >= hi - step * 1e-9) break;
  }
  return ticks;
}

std::string PaletteColour(int i) {
  static const char* kPalette[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                   "#CC79A7", "#56B4E9", "#F0E442", "#000000"};
  const int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((i % n) + n) % n];
}

std::string LinePlot(const std::vector<Series>& series, const PlotOptions& options) {
  return LineOrRoc(series, options, "line", false);
}

std::string RocPlot(const std::vector<Series>& curves, PlotOptions options) {
  if (options.x_label.empty()) options.x_label = "false-positive rate";
  if (options.y_label.empty()) options.y_label = "true-positive rate";
  options.x_min = 0, options.x_max = 1, options.y_min = 0, options.y_max = 1;
  return LineOrRoc(curves, options, "roc", true);
}

std::string Histogram(const std::vector<double>& edges, const std::vector<HistogramSeries>& series,
                      const PlotOptions& o) {
  const std::string kind = "histogram";
  if (edges.size() < 2 || series.empty()) return NoData(o, kind);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    if (!Finite(edges[i]) || !(edges[i + 1] > edges[i])) return NoData(o, kind);
  }
  double top = 0;
  for (const auto& s : series) {
    if (s.counts.size() + 1 != edges.size()) return NoData(o, kind);
    for (double c : s.counts) {
      if (Finite(c)) top = std::max(top, c);
    }
  }
  double x0 = o.x_min.value_or(edges.front()), x1 = o.x_max.value_or(edges.back());
  double y0 = o.y_min.value_or(0.0), y1 = o.y_max.value_or(top > 0 ? top : 1.0);
  Range(&x0, &x1, o.x_min.has_value(), o.x_max.has_value());
  Range(&y0, &y1, true, o.y_max.has_value());
  const std::vector<double> yt = NiceTicks(y0, y1);
  if (!o.y_max && !yt.empty()) y1 = std::max(y1, yt.back());
  Frame f = MakeFrame(o, 40);
  f.x0 = x0, f.x1 = x1, f.y0 = y0, f.y1 = y1;
  std::string s = Open(o, kind) + Axes(f, o, NiceTicks(x0, x1), yt);
  std::vector<LegendItem> legend;
  const double n = static_cast<double>(series.size());
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::string colour = PaletteColour(static_cast<int>(k));
    s += "<g class=\"series\" data-name=\"" + Escape(series[k].name) + "\">";
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const double c = series[k].counts[i];
      if (!Finite(c) || c <= 0) continue;
      const double bx0 = f.X(edges[i]), bx1 = f.X(edges[i + 1]);
      const double w = (bx1 - bx0) / n;
      const double x = bx0 + w * k, y = f.Y(std::min(c, y1));
      s += "<rect x=\"" + Px(x + 0.5) + "\" y=\"" + Px(y) + "\" width=\"" + Px(std::max(w - 1.0, 0.5)) +
           "\" height=\"" + Px(f.bottom - y) + "\" fill=\"" + colour + "\" fill-opacity=\"0.85\"><title>" +
           Escape(series[k].name + " [" + Num(edges[i]) + ", " + Num(edges[i + 1]) + "): " + Num(c)) +
           "</title></rect>";
    }
    s += "</g>";
    if (!series[k].name.empty()) legend.push_back({series[k].name, colour});
  }
  s += Legend(f, legend, Corner::kTopRight);
  return s + "</svg>";
}

std::string ReliabilityDiagram(const std::vector<ReliabilityBin>& bins, PlotOptions o) {
  const std::string kind = "reliability";
  if (o.x_label.empty()) o.x_label = "confidence";
  if (o.y_label.empty()) o.y_label = "accuracy";
  std::vector<ReliabilityBin> valid;
  for (const auto& b : bins) {
    if (Finite(b.confidence) && Finite(b.accuracy)) valid.push_back(b);
  }
  if (valid.empty()) return NoData(o, kind);
  Frame f = MakeFrame(o, 40);
  f.x0 = 0, f.x1 = 1, f.y0 = 0, f.y1 = 1;
  std::string s = Open(o, kind) + Axes(f, o, NiceTicks(0, 1), NiceTicks(0, 1)) + Diagonal(f, 0, 1);
  // Bar width: the spacing of the bins when they are regular, else 1/10.
  double width = 0.1;
  if (valid.size() > 1) {
    double gap = 1.0;
    for (std::size_t i = 1; i < valid.size(); ++i) {
      const double d = std::fabs(valid[i].confidence - valid[i - 1].confidence);
      if (d > 1e-9) gap = std::min(gap, d);
    }
    width = std::min(gap, 0.25);
  }
  const std::string colour = PaletteColour(0);
  s += "<g class=\"series\" data-name=\"accuracy\">";
  for (const auto& b : valid) {
    const double c = std::clamp(b.confidence, 0.0, 1.0), a = std::clamp(b.accuracy, 0.0, 1.0);
    const double x = f.X(c - width / 2), w = f.X(c + width / 2) - x, y = f.Y(a);
    s += "<rect x=\"" + Px(x + 0.5) + "\" y=\"" + Px(y) + "\" width=\"" + Px(std::max(w - 1.0, 0.5)) +
         "\" height=\"" + Px(f.bottom - y) + "\" fill=\"" + colour + "\" fill-opacity=\"0.8\"><title>" +
         Escape("confidence " + Num(c) + ": accuracy " + Num(a) + ", n = " + Num(b.count)) + "</title></rect>";
    // The gap to the diagonal (the calibration error of the bin).
    s += "<line x1=\"" + Px(f.X(c)) + "\" y1=\"" + Px(y) + "\" x2=\"" + Px(f.X(c)) + "\" y2=\"" + Px(f.Y(c)) +
         "\" stroke=\"#D55E00\" stroke-width=\"2\"/>";
  }
  s += "</g>";
  s += Legend(f, {{"accuracy per bin", colour}, {"gap to calibration", "#D55E00"}, {"perfect calibration", "#999999", true}},
              Corner::kTopLeft);
  return s + "</svg>";
}

std::string BarChart(const std::vector<std::string>& categories, const std::vector<BarSeries>& series,
                     const PlotOptions& o) {
  const std::string kind = "bar";
  if (categories.empty() || series.empty()) return NoData(o, kind);
  double lo = 0, hi = 0;
  bool any = false;
  for (const auto& s : series) {
    for (const auto& v : s.values) {
      if (v && Finite(*v)) lo = std::min(lo, *v), hi = std::max(hi, *v), any = true;
    }
  }
  if (!any) hi = 1;
  double y0 = o.y_min.value_or(lo), y1 = o.y_max.value_or(hi);
  Range(&y0, &y1, o.y_min.has_value(), o.y_max.has_value());
  const std::vector<double> yt = NiceTicks(y0, y1);
  if (!o.y_max && !yt.empty()) y1 = std::max(y1, yt.back());
  if (!o.y_min && !yt.empty()) y0 = std::min(y0, yt.front());
  // Category labels: rotated when many or long.
  std::size_t longest = 0;
  for (const auto& c : categories) longest = std::max(longest, std::min<std::size_t>(c.size(), kMaxCategoryChars));
  const bool rotate = categories.size() > 6 || longest * kCharWidthPx > (o.width - 72.0) / categories.size();
  const double legend_h = series.size() > 1 || !series[0].name.empty() ? 18 : 0;
  const double bottom_margin = (rotate ? 16 + longest * kCharWidthPx * 0.6 : 30) + (o.x_label.empty() ? 4 : 16) + legend_h;
  Frame f = MakeFrame(o, bottom_margin);
  f.x0 = 0, f.x1 = static_cast<double>(categories.size()), f.y0 = y0, f.y1 = y1;
  std::string s = Open(o, kind) + Axes(f, o, {}, yt);
  const double group_w = (f.right - f.left) / categories.size();
  const double bar_w = std::min(group_w * 0.8 / series.size(), 48.0);
  const double group_pad = (group_w - bar_w * series.size()) / 2;
  const double zero = f.Y(std::clamp(0.0, y0, y1));
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::string colour = series[k].colour.empty() ? PaletteColour(static_cast<int>(k)) : series[k].colour;
    s += "<g class=\"series\" data-name=\"" + Escape(series[k].name) + "\">";
    for (std::size_t i = 0; i < categories.size(); ++i) {
      const double x = f.left + group_w * i + group_pad + bar_w * k;
      const std::optional<double> v = i < series[k].values.size() ? series[k].values[i] : std::nullopt;
      if (!v || !Finite(*v)) {
        s += "<text class=\"na\" x=\"" + Px(x + bar_w / 2) + "\" y=\"" + Px(zero - 4) +
             "\" text-anchor=\"middle\" font-size=\"9\" fill=\"#666666\">n/a</text>";
        continue;
      }
      const double y = f.Y(std::clamp(*v, y0, y1));
      const double top = std::min(y, zero), h = std::max(std::fabs(zero - y), 0.0);
      s += "<rect x=\"" + Px(x) + "\" y=\"" + Px(top) + "\" width=\"" + Px(std::max(bar_w - 1.0, 0.5)) +
           "\" height=\"" + Px(h) + "\" fill=\"" + colour + "\"><title>" +
           Escape(categories[i] + (series[k].name.empty() ? "" : " / " + series[k].name) + ": " + Num(*v)) +
           "</title></rect>";
      if (bar_w >= 14) {  // the value above (or, when negative, below) its bar
        const double ly = *v >= 0 ? top - 3 : top + h + 11;
        s += "<text class=\"value\" x=\"" + Px(x + bar_w / 2) + "\" y=\"" + Px(ly) +
             "\" text-anchor=\"middle\" font-size=\"9\" fill=\"#333333\">" + Escape(Num(*v, 3)) + "</text>";
      }
      if (h < 1.0) {  // a zero value stays visible as a tick on the axis
        s += "<line x1=\"" + Px(x) + "\" y1=\"" + Px(zero) + "\" x2=\"" + Px(x + bar_w - 1) + "\" y2=\"" +
             Px(zero) + "\" stroke=\"" + colour + "\" stroke-width=\"2\"/>";
      }
    }
    s += "</g>";
  }
  // Category labels under the groups.
  for (std::size_t i = 0; i < categories.size(); ++i) {
    const double cx = f.left + group_w * (i + 0.5), y = f.bottom + 14;
    const std::string label = Escape(Shorten(categories[i], kMaxCategoryChars));
    if (rotate) {
      s += "<text class=\"category\" x=\"" + Px(cx) + "\" y=\"" + Px(y) + "\" text-anchor=\"end\" transform=\"rotate(-35 " +
           Px(cx) + " " + Px(y) + ")\">" + label + "</text>";
    } else {
      s += "<text class=\"category\" x=\"" + Px(cx) + "\" y=\"" + Px(y) + "\" text-anchor=\"middle\">" + label + "</text>";
    }
  }
  // Legend in one row at the bottom.
  if (legend_h > 0) {
    double x = f.left;
    const double y = o.height - (o.x_label.empty() ? 8 : 22);
    s += "<g class=\"legend\">";
    for (std::size_t k = 0; k < series.size(); ++k) {
      const std::string colour = series[k].colour.empty() ? PaletteColour(static_cast<int>(k)) : series[k].colour;
      s += "<rect x=\"" + Px(x) + "\" y=\"" + Px(y - 9) + "\" width=\"10\" height=\"10\" fill=\"" + colour + "\"/>";
      s += "<text x=\"" + Px(x + 14) + "\" y=\"" + Px(y) + "\">" + Escape(Shorten(series[k].name, 28)) + "</text>";
      x += 24 + std::min<std::size_t>(series[k].name.size(), 28) * kCharWidthPx;
    }
    s += "</g>";
  }
  return s + "</svg>";
}

}  // namespace irl::reports::svg
