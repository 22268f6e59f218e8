// The calibration set of trust_net.h (torch-free): held-out views of the demonstrations labelled
// by the affordance network's own decisions, and the executed-grasp outcomes.
#include <random>
#include <stdexcept>

#include "agent/learning/trust_net.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {

bool DecisionWrong(const ShapeImage& shape, const GraspMap& map, const LabelMap& labels) {
  if (labels.size != shape.size || labels.labels.size() != shape.pixels.size())
    throw std::invalid_argument("DecisionWrong: label map and shape sizes differ");
  const GraspPixel g = GraspFromMap(shape, map);
  return !g.valid || labels.at(g.col, g.row) != 1;
}

TrainingExample AddShapeNoise(const TrainingExample& example, double border_flip, double speckle,
                              std::mt19937_64& rng) {
  if (!(border_flip >= 0.0 && border_flip <= 1.0) || !(speckle >= 0.0 && speckle <= 1.0))
    throw std::invalid_argument("AddShapeNoise: probabilities must be in [0, 1]");
  const int n = example.shape.size;
  TrainingExample out = example;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const std::uint8_t v = example.shape.at(c, r);
      bool border = false;  // a 4-neighbour has the other value
      const int dc[] = {1, -1, 0, 0}, dr[] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int C = c + dc[k], R = r + dr[k];
        if (C >= 0 && C < n && R >= 0 && R < n && example.shape.at(C, R) != v) border = true;
      }
      const double draw = u(rng);  // one draw per pixel, whatever the branch (a stable stream)
      if (draw >= (border ? border_flip : speckle)) continue;
      const std::size_t i = static_cast<std::size_t>(r) * n + c;
      out.shape.pixels[i] = v ? 0 : 1;
      out.labels.labels[i] = 0;  // a flipped-off pixel loses its label, a flipped-on one is unlabelled
    }
  return out;
}

std::vector<TrustSample> CalibrationSet(const AffordanceModel& model, const std::vector<TrainingExample>& demos,
                                        int n, std::uint64_t seed, const CalibrationOptions& options) {
  if (!model.Valid()) throw std::invalid_argument("CalibrationSet: untrained affordance model");
  if (demos.empty()) throw std::invalid_argument("CalibrationSet: no demonstration");
  if (n < 0) throw std::invalid_argument("CalibrationSet: n < 0");
  for (const TrainingExample& d : demos)
    if (d.shape.size != model.input_size() || d.labels.size != d.shape.size ||
        d.labels.labels.size() != d.shape.pixels.size())
      throw std::invalid_argument("CalibrationSet: demonstration size differs from the model's input");
  std::mt19937_64 rng = io::MakeStream(seed, "trust.calibration");
  std::vector<TrustSample> out;
  out.reserve(n);
  for (int k = 0; k < n; ++k) {
    TrainingExample view = Augment(demos[k % demos.size()], options.augment, rng);
    if (options.border_flip > 0.0 || options.speckle > 0.0)
      view = AddShapeNoise(view, options.border_flip, options.speckle, rng);
    TrustSample s;
    s.map = model.Predict(view.shape);
    s.wrong = DecisionWrong(view.shape, s.map, view.labels);
    s.shape = std::move(view.shape);
    s.source = TrustSample::Source::kHeldOutView;
    out.push_back(std::move(s));
  }
  return out;
}

void AppendExecutedOutcome(std::vector<TrustSample>& set, const AffordanceModel& model, const ShapeImage& shape,
                           bool wrong, double weight) {
  if (!model.Valid()) throw std::invalid_argument("AppendExecutedOutcome: untrained affordance model");
  if (!(weight > 0.0)) throw std::invalid_argument("AppendExecutedOutcome: weight must be positive");
  TrustSample s;
  s.shape = shape;
  s.map = model.Predict(shape);
  s.wrong = wrong;
  s.weight = weight;
  s.source = TrustSample::Source::kExecutedGrasp;
  set.push_back(std::move(s));
}

}  // namespace irl::agent::learning
