#include "reports/html/bin_learning_section.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "reports/html/page.h"
#include "reports/svg_plot.h"

namespace irl::reports::html {
namespace {

// [[x, y], ...] with numeric x and y (null rates are left out).
std::vector<std::pair<double, double>> Points(const Json& a) {
  std::vector<std::pair<double, double>> p;
  if (!a.is_array()) return p;
  for (const Json& xy : a) {
    if (!xy.is_array() || xy.size() != 2) continue;
    const auto x = Number(xy[0]), y = Number(xy[1]);
    if (x && y) p.emplace_back(*x, *y);
  }
  return p;
}

struct Curve {
  std::string label;  // "<reward> seed <s>"
  const Json* entry;  // metrics.bin_picking.<reward>.learning_curves[i]
};

// The reference marks of `metric`: a marker at (moves, rate) when the figure has a move count,
// else a horizontal line over [0, x_max].
void AddReferences(const Json& marks, const std::string& metric, double x_max, std::vector<svg::Series>* out) {
  if (!marks.is_array()) return;
  for (const Json& m : marks) {
    if (Str(At(m, "metric")) != metric) continue;
    const auto rate = Number(At(m, "rate"));
    if (!rate) continue;
    const std::string name = Str(At(m, "text"), Str(At(m, "source")));
    if (const auto moves = Number(At(m, "moves"))) {
      out->push_back({name, {{*moves, *rate}}, true});
    } else {
      out->push_back({name, {{0.0, *rate}, {x_max, *rate}}, false});
    }
  }
}

}  // namespace

std::string BinLearningSection(const Json& metrics) {
  const Json& bin = At(metrics, "bin_picking");
  if (!bin.is_object() || bin.empty()) return "";
  std::vector<Curve> curves;
  const Json* marks = &Null();
  double x_max = 0.0, window = 0.0;
  for (auto it = bin.begin(); it != bin.end(); ++it) {
    const Json& lc = At(it.value(), "learning_curves");
    if (At(it.value(), "reference_marks").is_array()) marks = &At(it.value(), "reference_marks");
    if (!lc.is_array()) continue;
    for (const Json& c : lc) {
      curves.push_back({it.key() + " seed " + Text(At(c, "seed")), &c});
      x_max = std::max(x_max, Number(At(c, "train_moves")).value_or(0.0));
      window = Number(At(At(c, "smoothed"), "window_moves")).value_or(window);
    }
  }
  if (marks->is_array()) {
    for (const Json& m : *marks) x_max = std::max(x_max, Number(At(m, "moves")).value_or(0.0));
  }
  x_max = std::max(x_max, 1.0);

  std::vector<svg::Series> completion, grasp;
  for (const Curve& c : curves) {
    const Json& smoothed = At(*c.entry, "smoothed");
    completion.push_back({c.label, Points(At(smoothed, "completion")), false});
    grasp.push_back({c.label + ": grasp success", Points(At(smoothed, "grasp_success")), false});
    grasp.push_back({c.label + ": push then grasp", Points(At(smoothed, "push_then_grasp")), false});
    const double end = Number(At(*c.entry, "train_moves")).value_or(0.0);
    if (const auto t = Number(At(*c.entry, "test_completion_rate")))
      completion.push_back({c.label + ": greedy test", {{end, *t}}, true});
  }
  AddReferences(*marks, "completion_rate", x_max, &completion);
  AddReferences(*marks, "push_then_grasp_rate", x_max, &grasp);

  svg::PlotOptions o;
  o.x_label = "training moves";
  o.x_min = 0, o.x_max = x_max, o.y_min = 0, o.y_max = 1;
  o.width = 560;
  o.height = 340;
  o.title = "Completion over training moves";
  o.y_label = "heaps cleared (rate)";
  const std::string completion_svg = PlotWithId(svg::LinePlot(completion, o), "plot-bin-completion");
  o.title = "Grasp success and pushes followed by a successful grasp";
  o.y_label = "rate";
  const std::string grasp_svg = PlotWithId(svg::LinePlot(grasp, o), "plot-bin-grasp");

  std::string s = SectionOpen("s-bin-learning", "Bin picking: learning curves beside the thesis and VPG");
  s += "<p class=\"muted\">Per push reward and training seed, at the end of each training heap: the rate over the "
       "training heaps that ended within the last " +
       Escape(svg::Num(window)) +
       " moves (exploring, learning). Markers at the end of training: the greedy test on fresh heaps. Reference "
       "marks: the thesis's completion after 2000 moves (a marker at 2000 moves) and the reference's (VPG, Zeng et "
       "al. 2018) figures at the end of its training (horizontal lines).</p>\n";
  s += "<div class=\"plots\">" + completion_svg + grasp_svg + "</div>\n";
  return s + "</section>\n";
}

}  // namespace irl::reports::html
