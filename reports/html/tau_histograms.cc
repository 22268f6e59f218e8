#include "reports/html/tau_histograms.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "reports/html/page.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {

ClassHistogram TauClassHistogram(const std::vector<double>& tau, const std::vector<bool>& wrong, int bins) {
  if (bins < 1) throw std::invalid_argument("TauClassHistogram: bins must be >= 1");
  if (tau.size() != wrong.size()) throw std::invalid_argument("TauClassHistogram: tau and wrong differ in size");
  ClassHistogram h;
  for (int i = 0; i <= bins; ++i) h.edges.push_back(static_cast<double>(i) / bins);
  h.good.assign(bins, 0);
  h.wrong.assign(bins, 0);
  for (std::size_t k = 0; k < tau.size(); ++k) {
    if (!std::isfinite(tau[k])) continue;
    const int i = std::clamp(static_cast<int>(std::floor(tau[k] * bins)), 0, bins - 1);
    ++(wrong[k] ? h.wrong : h.good)[i];
    ++(wrong[k] ? h.n_wrong : h.n_good);
  }
  for (int i = 0; i < bins; ++i) {
    h.fraction_good.push_back(h.n_good ? static_cast<double>(h.good[i]) / h.n_good : 0.0);
    h.fraction_wrong.push_back(h.n_wrong ? static_cast<double>(h.wrong[i]) / h.n_wrong : 0.0);
  }
  return h;
}

std::string SharedTauHistograms(const Json& tp, int bins) {
  const Json& methods = At(tp, "methods");
  const Json& decisions = At(tp, "decisions");
  if (!methods.is_array() || !decisions.is_array()) return "";
  std::vector<std::pair<std::string, ClassHistogram>> hs;
  double top = 0.0;
  for (const Json& mj : methods) {
    const std::string m = Str(mj);
    if (m.empty()) continue;
    std::vector<double> tau;
    std::vector<bool> wrong;
    for (const Json& d : decisions) {
      const auto t = Number(At(At(d, "tau"), m));
      if (!t || !At(d, "wrong").is_boolean()) continue;
      tau.push_back(*t);
      wrong.push_back(IsTrue(At(d, "wrong")));
    }
    if (tau.empty()) continue;
    ClassHistogram h = TauClassHistogram(tau, wrong, bins);
    for (int i = 0; i < bins; ++i) top = std::max({top, h.fraction_good[i], h.fraction_wrong[i]});
    hs.emplace_back(m, std::move(h));
  }
  if (hs.empty()) return "";
  // The shared y range ends on a tick (NiceTicks covers [0, top]).
  const std::vector<double> ticks = svg::NiceTicks(0.0, top > 0 ? top : 1.0);
  const double y_max = ticks.empty() ? 1.0 : ticks.back();
  std::string s = "<div class=\"plots\" id=\"tau-histograms\">";
  for (const auto& [m, h] : hs) {
    svg::PlotOptions o;
    o.title = m + ": " + std::to_string(h.n_good) + " good, " + std::to_string(h.n_wrong) + " wrong";
    o.x_label = "\xCF\x84 (predicted failure)";
    o.y_label = "fraction of the class";
    o.x_min = 0, o.x_max = 1, o.y_min = 0, o.y_max = y_max;
    o.width = 300;
    o.height = 220;
    s += PlotWithId(svg::Histogram(h.edges, {{"good", h.fraction_good}, {"wrong", h.fraction_wrong}}, o),
                    "plot-tau-shared-" + Slug(m));
  }
  return s + "</div>\n";
}

}  // namespace irl::reports::html
