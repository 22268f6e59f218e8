#include "reports/html/trust_section.h"

#include <cmath>
#include <set>

#include "reports/html/page.h"
#include "reports/html/table.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {
namespace {

// A method's object holding only scalars (a column per key, "object.key").
bool ScalarsOnly(const Json& o) {
  if (!o.is_object() || o.empty()) return false;
  for (auto it = o.begin(); it != o.end(); ++it) {
    if (it.value().is_structured()) return false;
  }
  return true;
}

// method[key], or for "object.key" method[object][key].
const Json& ValueOf(const Json& method, const std::string& key) {
  const Json& direct = At(method, key);
  const auto dot = key.find('.');
  if (!direct.is_null() || dot == std::string::npos) return direct;
  return At(At(method, key.substr(0, dot)), key.substr(dot + 1));
}

// svg#plot-tau-<method>, or "" when the method has no histogram.
std::string TauHistogram(const std::string& method, const Json& hist) {
  const std::vector<double> edges = Numbers(At(hist, "edges"));
  if (edges.size() < 2) return "";
  std::vector<svg::HistogramSeries> hs;
  if (At(hist, "counts").is_array()) hs.push_back({"decisions", Numbers(hist["counts"])});
  for (auto it = hist.begin(); it != hist.end(); ++it) {
    if (it.key().rfind("counts_", 0) == 0 && it.value().is_array()) hs.push_back({it.key().substr(7), Numbers(it.value())});
  }
  svg::PlotOptions o;
  o.title = "\xCF\x84 histogram: " + method;
  o.x_label = "\xCF\x84 (predicted failure)";
  o.y_label = "decisions";
  o.width = 420;
  o.height = 260;
  return PlotWithId(svg::Histogram(edges, hs, o), "plot-tau-" + Slug(method));
}

// svg#plot-reliability-<method>, or "" when the method has no reliability bins.
std::string Reliability(const std::string& method, const Json& rel) {
  std::vector<svg::ReliabilityBin> bins;
  if (rel.is_array()) {
    for (const Json& b : rel) {
      const auto c = Number(At(b, "confidence")), a = Number(At(b, "accuracy"));
      if (c && a) bins.push_back({*c, *a, Number(At(b, "count")).value_or(NAN)});
    }
  } else if (rel.is_object()) {
    const auto c = Numbers(At(rel, "confidence")), a = Numbers(At(rel, "accuracy")), n = Numbers(At(rel, "count"));
    for (std::size_t i = 0; i < c.size() && i < a.size(); ++i) bins.push_back({c[i], a[i], i < n.size() ? n[i] : NAN});
  }
  if (bins.empty()) return "";
  svg::PlotOptions o;
  o.title = "Reliability: " + method;
  o.width = 360;
  o.height = 300;
  return PlotWithId(svg::ReliabilityDiagram(bins, o), "plot-reliability-" + Slug(method));
}

}  // namespace

std::vector<std::pair<double, double>> RocPoints(const Json& roc) {
  std::vector<std::pair<double, double>> pts;
  if (roc.is_array()) {
    for (const Json& p : roc) {
      if (p.is_array() && p.size() >= 2 && p[0].is_number() && p[1].is_number()) {
        pts.emplace_back(p[0].get<double>(), p[1].get<double>());
      } else if (At(p, "fpr").is_number() && At(p, "tpr").is_number()) {
        pts.emplace_back(At(p, "fpr").get<double>(), At(p, "tpr").get<double>());
      }
    }
  } else if (At(roc, "fpr").is_array() && At(roc, "tpr").is_array()) {
    const Json &f = roc["fpr"], &t = roc["tpr"];
    for (std::size_t i = 0; i < f.size() && i < t.size(); ++i) {
      if (f[i].is_number() && t[i].is_number()) pts.emplace_back(f[i].get<double>(), t[i].get<double>());
    }
  }
  return pts;
}

std::string TrustSection(const Json& trust) {
  if (!trust.is_object() || trust.empty()) return "";
  std::set<std::string> keys;
  for (auto m = trust.begin(); m != trust.end(); ++m) {
    if (!m.value().is_object()) continue;
    for (auto it = m.value().begin(); it != m.value().end(); ++it) {
      if (!it.value().is_structured()) {
        keys.insert(it.key());
      } else if (ScalarsOnly(it.value())) {
        for (auto sub = it.value().begin(); sub != it.value().end(); ++sub) keys.insert(it.key() + "." + sub.key());
      }
    }
  }
  std::vector<std::string> headers = {"method"};
  for (const auto& k : keys) headers.push_back("<code>" + Escape(k) + "</code>");
  Table table("trust", headers);
  std::vector<svg::Series> curves;
  std::string plots;
  for (auto m = trust.begin(); m != trust.end(); ++m) {
    const Json& method = m.value();
    Row r;
    r.Td(m.key());
    for (const auto& k : keys) r.TdValue(ValueOf(method, k));
    table.Add(r);
    const auto pts = RocPoints(At(method, "roc"));
    if (!pts.empty()) {
      const auto auroc = Number(At(method, "auroc"));
      curves.push_back({m.key() + (auroc ? " (AUROC " + svg::Num(*auroc, 3) + ")" : ""), pts, false});
    }
    plots += TauHistogram(m.key(), At(method, "tau_histogram"));
    plots += Reliability(m.key(), At(method, "reliability"));
  }
  std::string s = SectionOpen("s-trust", "Trust: failure prediction per method") + "<div class=\"wide\">" +
                  table.Html() + "</div>\n<div class=\"plots\">";
  if (!curves.empty()) {
    svg::PlotOptions o;
    o.title = "ROC: ask when \xCF\x84 \xE2\x89\xA5 threshold (positive = wrong)";
    o.width = 420;
    o.height = 360;
    s += PlotWithId(svg::RocPlot(curves, o), "plot-roc");
  }
  return s + plots + "</div></section>\n";
}

}  // namespace irl::reports::html
