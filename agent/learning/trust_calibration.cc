// The calibration set of trust_net.h (torch-free): held-out views of the demonstrations labelled
// by the affordance network's own decisions, and the executed-grasp outcomes.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

#include "agent/learning/contact_check.h"
#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/synthetic_shapes.h"
#include "agent/learning/trust_net.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

// Chebyshev distance (crop pixels) of every pixel to the nearest object pixel of `pixels`
// (8-connected breadth-first search), capped at `cap`.
std::vector<int> ChebyshevDistance(const std::vector<std::uint8_t>& pixels, int n, int cap) {
  std::vector<int> dist(pixels.size(), cap);
  std::vector<int> frontier;
  for (int i = 0; i < n * n; ++i)
    if (pixels[i]) dist[i] = 0, frontier.push_back(i);
  for (int d = 1; d < cap && !frontier.empty(); ++d) {
    std::vector<int> next;
    for (int j : frontier) {
      const int r = j / n, c = j % n;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || rr >= n || cc < 0 || cc >= n) continue;
          const int q = rr * n + cc;
          if (dist[q] > d) dist[q] = d, next.push_back(q);
        }
    }
    frontier.swap(next);
  }
  return dist;
}

// Keeps the largest 8-connected component of view.shape (first in row-major order on ties), as
// ShapeFromDepth with keep_largest_component; dropped pixels lose their label and foreign flag.
void KeepLargestComponent(TrainingExample& view, std::vector<std::uint8_t>& foreign) {
  for (int i : OutsideLargestComponent(view.shape.pixels, view.shape.size))
    view.shape.pixels[i] = 0, view.labels.labels[i] = 0, foreign[i] = 0;
}

// A demonstration's heights carried through the views' random edits: the example with its labels
// replaced by the height code (millimetres, 1..127 on object pixels with a height, 0 elsewhere), so
// that Augment, AddDistractor and AddShapeNoise, whose draws depend on the shape only, move, erase
// and flip the heights exactly as they do the shape and its labels when they draw from a copy of
// the same stream.
constexpr double kHeightCodeM = 0.001;
TrainingExample HeightCoded(const TrainingExample& demo, const SensedHeights& h) {
  TrainingExample out = demo;
  for (std::size_t i = 0; i < out.labels.labels.size(); ++i)
    out.labels.labels[i] = demo.shape.pixels[i] && h.height_m[i] > 0.0f
                               ? static_cast<std::int8_t>(std::clamp<long>(std::lround(h.height_m[i] / kHeightCodeM), 1, 127))
                               : 0;
  return out;
}

}  // namespace

bool DecisionWrong(const ShapeImage& shape, const GraspMap& map, const LabelMap& labels) {
  return DecisionWrong(shape, map, labels, DecisionRule{});
}

bool DecisionWrong(const ShapeImage& shape, const GraspMap& map, const LabelMap& labels, const DecisionRule& rule,
                   const std::vector<std::uint8_t>* foreign) {
  if (labels.size != shape.size || labels.labels.size() != shape.pixels.size())
    throw std::invalid_argument("DecisionWrong: label map and shape sizes differ");
  if (foreign && foreign->size() != shape.pixels.size())
    throw std::invalid_argument("DecisionWrong: foreign mask and shape sizes differ");
  if (!(rule.authorised_tolerance_px >= 0.0) || !(rule.prohibited_clearance_px >= 0.0))
    throw std::invalid_argument("DecisionWrong: tolerances must be >= 0");
  const GraspPixel g = GraspFromMap(shape, map);
  if (!g.valid) return true;
  const int n = shape.size;
  const std::size_t at = static_cast<std::size_t>(g.row) * n + g.col;
  if (foreign && (*foreign)[at]) return true;  // on another object
  const std::int8_t own = labels.labels[at];
  if (own == -1) return true;
  // The nearest authorised and prohibited pixels within the larger radius (crop pixels).
  const double reach = std::max(rule.authorised_tolerance_px, rule.prohibited_clearance_px);
  const int R = static_cast<int>(std::ceil(reach));
  double near_auth = own == 1 ? 0.0 : std::numeric_limits<double>::infinity();
  double near_proh = std::numeric_limits<double>::infinity();
  for (int dr = -R; dr <= R; ++dr)
    for (int dc = -R; dc <= R; ++dc) {
      const int r = g.row + dr, c = g.col + dc;
      if (r < 0 || r >= n || c < 0 || c >= n) continue;
      const double d = std::sqrt(static_cast<double>(dr * dr + dc * dc));
      const std::int8_t l = labels.at(c, r);
      if (l == 1) near_auth = std::min(near_auth, d);
      if (l == -1) near_proh = std::min(near_proh, d);
    }
  if (near_proh <= rule.prohibited_clearance_px) return true;
  return !(near_auth <= rule.authorised_tolerance_px);
}

namespace {

// What a pixel the border flips turn on gets: nothing, the part it borders, or the highest value
// beside it (height codes).
enum class BorderLabel { kUnlabelled, kPart, kHighest };

TrainingExample ShapeNoise(const TrainingExample& example, double border_flip, double speckle, std::mt19937_64& rng,
                           BorderLabel border_label) {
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
      if (!v && border && border_label != BorderLabel::kUnlabelled) {
        // The object's edge seen one pixel wider: the part it borders (prohibited first), or the
        // highest value beside it.
        bool authorised = false, prohibited = false;
        std::int8_t highest = 0;
        for (int k = 0; k < 4; ++k) {
          const int C = c + dc[k], R = r + dr[k];
          if (C < 0 || C >= n || R < 0 || R >= n || !example.shape.at(C, R)) continue;
          const std::int8_t l = example.labels.labels[static_cast<std::size_t>(R) * n + C];
          prohibited = prohibited || l == -1;
          authorised = authorised || l == 1;
          highest = std::max(highest, l);
        }
        out.labels.labels[i] = border_label == BorderLabel::kHighest ? highest : prohibited ? -1 : authorised ? 1 : 0;
      }
    }
  return out;
}

}  // namespace

TrainingExample AddShapeNoise(const TrainingExample& example, double border_flip, double speckle,
                              std::mt19937_64& rng, bool border_takes_part) {
  return ShapeNoise(example, border_flip, speckle, rng, border_takes_part ? BorderLabel::kPart : BorderLabel::kUnlabelled);
}

bool AddDistractor(TrainingExample& view, std::vector<std::uint8_t>& foreign, const CalibrationOptions& o,
                   std::mt19937_64& rng) {
  const int n = view.shape.size;
  if (foreign.size() != view.shape.pixels.size()) foreign.assign(view.shape.pixels.size(), 0);
  if (view.shape.ObjectPixels() == 0) return false;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // The distractor: a synthetic shape (its labels unused), scaled, at the crop centre.
  PlacedShape d = RandomPretrainShape(rng, n);
  const double scale = o.distractor_scale_min + (o.distractor_scale_max - o.distractor_scale_min) * u01(rng);
  for (Primitive& p : d.primitives) p.centre *= scale, p.half *= scale;
  const double c = (n - 1) / 2.0;
  d.position = {c, c};
  const TrainingExample raster = Rasterize(d, n, view.shape.metres_per_px);
  std::vector<int> source;  // its pixels (row-major indices of the centred raster)
  for (int i = 0; i < n * n; ++i)
    if (raster.shape.pixels[i]) source.push_back(i);
  const double angle = 2.0 * M_PI * u01(rng);
  const int gap = std::min(o.distractor_max_gap_px, static_cast<int>(u01(rng) * (o.distractor_max_gap_px + 1)));
  if (source.empty()) return false;
  // Slide it in from `angle` (1 px steps from two crop widths away) until its Chebyshev distance
  // to the object is gap + 1 or less (gap 0: 8-connected, touching).
  const std::vector<int> dist = ChebyshevDistance(view.shape.pixels, n, 2 * n);
  int off_c = 0, off_r = 0;
  bool placed = false;
  for (int t = 2 * n; t >= 0 && !placed; --t) {
    off_c = static_cast<int>(std::lround(t * std::cos(angle)));
    off_r = static_cast<int>(std::lround(t * std::sin(angle)));
    int closest = 2 * n;
    for (int i : source) {
      const int r = i / n + off_r, cc = i % n + off_c;
      if (r >= 0 && r < n && cc >= 0 && cc < n) closest = std::min(closest, dist[static_cast<std::size_t>(r) * n + cc]);
    }
    placed = closest <= gap + 1;
  }
  if (!placed) return false;
  // Recentre on the centroid of everything seen (object + distractor, also outside the crop),
  // as ShapeFromDepth centres its crop on all object pixels.
  int shift_c = 0, shift_r = 0;
  if (o.distractor_recentre) {
    double sc = 0, sr = 0;
    long m = 0;
    for (int i = 0; i < n * n; ++i)
      if (view.shape.pixels[i]) sc += i % n, sr += i / n, ++m;
    for (int i : source) sc += i % n + off_c, sr += i / n + off_r, ++m;
    shift_c = static_cast<int>(std::lround(c - sc / m));
    shift_r = static_cast<int>(std::lround(c - sr / m));
  }
  TrainingExample out = Transform(view, 0.0, shift_c, shift_r);  // integer shift: exact
  std::vector<std::uint8_t> moved(foreign.size(), 0);
  for (int i = 0; i < n * n; ++i) {
    if (!foreign[i]) continue;
    const int r = i / n + shift_r, cc = i % n + shift_c;
    if (r >= 0 && r < n && cc >= 0 && cc < n) moved[static_cast<std::size_t>(r) * n + cc] = 1;
  }
  for (int i : source) {
    const int r = i / n + off_r + shift_r, cc = i % n + off_c + shift_c;
    if (r < 0 || r >= n || cc < 0 || cc >= n) continue;
    const std::size_t q = static_cast<std::size_t>(r) * n + cc;
    if (out.shape.pixels[q]) continue;  // the object stays on top (they touch, they do not overlap)
    out.shape.pixels[q] = 1;
    out.labels.labels[q] = 0;
    moved[q] = 1;
  }
  if (o.largest_component) KeepLargestComponent(out, moved);
  view = std::move(out);
  foreign = std::move(moved);
  return true;
}

std::vector<CalibrationView> CalibrationViews(const std::vector<TrainingExample>& demos, int n, std::uint64_t seed,
                                              const CalibrationOptions& options,
                                              const std::vector<SensedHeights>* demo_heights) {
  if (demos.empty()) throw std::invalid_argument("CalibrationViews: no demonstration");
  if (n < 0) throw std::invalid_argument("CalibrationViews: n < 0");
  if (demo_heights) {
    if (demo_heights->size() != demos.size())
      throw std::invalid_argument("CalibrationViews: one height profile per demonstration expected");
    for (std::size_t i = 0; i < demos.size(); ++i)
      if ((*demo_heights)[i].height_m.size() != demos[i].shape.pixels.size() ||
          (*demo_heights)[i].missing.size() != demos[i].shape.pixels.size())
        throw std::invalid_argument("CalibrationViews: height profile and demonstration sizes differ");
  }
  const CalibrationOptions& o = options;
  if (!(o.distractor_fraction >= 0.0 && o.distractor_fraction <= 1.0) || o.distractor_max_gap_px < 0 ||
      !(o.distractor_scale_min > 0.0 && o.distractor_scale_max >= o.distractor_scale_min) ||
      !(o.authorised_tolerance_m >= 0.0) || !(o.prohibited_clearance_m >= 0.0))
    throw std::invalid_argument("CalibrationViews: bad distractor or tolerance options");
  std::mt19937_64 rng = io::MakeStream(seed, "trust.calibration");
  std::mt19937_64 drng = io::MakeStream(seed, "trust.calibration.distractor");  // its own stream
  std::mt19937_64 hrng = io::MakeStream(seed, "trust.calibration.height");      // distractor heights
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<CalibrationView> out;
  out.reserve(n);
  for (int k = 0; k < n; ++k) {
    CalibrationView v;
    const std::size_t demo = k % demos.size();
    std::optional<TrainingExample> coded;  // the heights, edited as the view (HeightCoded)
    std::mt19937_64 copy = rng;
    v.example = Augment(demos[demo], o.augment, rng);
    if (demo_heights) coded = Augment(HeightCoded(demos[demo], (*demo_heights)[demo]), o.augment, copy);
    v.foreign.assign(v.example.shape.pixels.size(), 0);
    if (u01(drng) < o.distractor_fraction) {
      copy = drng;
      v.distractor = AddDistractor(v.example, v.foreign, o, drng);
      if (coded) {
        std::vector<std::uint8_t> foreign(v.foreign.size(), 0);
        AddDistractor(*coded, foreign, o, copy);
      }
    }
    const std::vector<std::uint8_t> before_noise = v.example.shape.pixels;
    if (o.border_flip > 0.0 || o.speckle > 0.0) {
      copy = rng;
      v.example = ShapeNoise(v.example, o.border_flip, o.speckle, rng,
                             o.border_takes_part ? BorderLabel::kPart : BorderLabel::kUnlabelled);
      // The heights of such a pixel: the highest beside it (the edge of what it borders).
      if (coded) {
        *coded = ShapeNoise(*coded, o.border_flip, o.speckle, copy,
                            o.border_takes_part ? BorderLabel::kHighest : BorderLabel::kUnlabelled);
      }
      for (std::size_t i = 0; i < v.foreign.size(); ++i) v.foreign[i] &= v.example.shape.pixels[i];
    }
    // What the sensor returned, before the pipeline's own filtering below.
    const std::vector<std::uint8_t> after_noise = v.example.shape.pixels;
    if (o.largest_component) {
      // ShapeFromDepth keeps the largest component: isolated speckle and erased-off pieces never
      // reach the network in use, so a view keeps none either.
      KeepLargestComponent(v.example, v.foreign);
      if (coded) {
        std::vector<std::uint8_t> foreign(v.foreign.size(), 0);
        KeepLargestComponent(*coded, foreign);
      }
    }
    if (coded) {
      if (coded->shape.pixels != v.example.shape.pixels)
        throw std::logic_error("CalibrationViews: the height profile diverged from its view");
      SensedHeights h;
      h.height_m.assign(v.example.shape.pixels.size(), 0.0f);
      h.missing.assign(v.example.shape.pixels.size(), 0.0f);
      // A distractor is one of the agent's synthetic shapes: its height is drawn (one draw per view).
      const double distractor_m = o.distractor_height_min_m +
                                  (o.distractor_height_max_m - o.distractor_height_min_m) * u01(hrng);
      for (std::size_t i = 0; i < h.height_m.size(); ++i) {
        if (v.foreign[i]) h.height_m[i] = static_cast<float>(distractor_m);
        else if (v.example.shape.pixels[i]) h.height_m[i] = static_cast<float>(coded->labels.labels[i] * kHeightCodeM);
        // A pixel the sensor model turned off is a missing return (a ragged depth edge).
        if (before_noise[i] && !after_noise[i]) h.missing[i] = 1.0f;
      }
      v.sensed = std::move(h);
    }
    out.push_back(std::move(v));
  }
  return out;
}

DecisionRule CalibrationRule(const CalibrationOptions& o, double metres_per_px) {
  if (!(metres_per_px > 0.0)) throw std::invalid_argument("CalibrationRule: metres_per_px must be > 0");
  return {o.authorised_tolerance_m / metres_per_px, o.prohibited_clearance_m / metres_per_px};
}

std::vector<TrustSample> CalibrationSet(const AffordanceModel& model, const std::vector<TrainingExample>& demos,
                                        int n, std::uint64_t seed, const CalibrationOptions& options,
                                        const std::vector<SensedHeights>* demo_heights) {
  if (!model.Valid()) throw std::invalid_argument("CalibrationSet: untrained affordance model");
  if (demos.empty()) throw std::invalid_argument("CalibrationSet: no demonstration");
  if (n < 0) throw std::invalid_argument("CalibrationSet: n < 0");
  for (const TrainingExample& d : demos)
    if (d.shape.size != model.input_size() || d.labels.size != d.shape.size ||
        d.labels.labels.size() != d.shape.pixels.size())
      throw std::invalid_argument("CalibrationSet: demonstration size differs from the model's input");
  std::vector<CalibrationView> views = CalibrationViews(demos, n, seed, options, demo_heights);
  std::vector<TrustSample> out;
  out.reserve(n);
  for (CalibrationView& v : views) {
    TrustSample s;
    s.map = model.Predict(v.example.shape);
    const GraspDecision d = DecideGrasp(v.example.shape, s.map, options.grasp);
    s.decision = d.pixel;
    s.wrong = options.label == CalibrationLabel::kPadContacts
                  ? ContactWrong(v.example.shape, v.example.labels, d.pixel, d.pads, &v.foreign, options.contact)
                  : DecisionWrong(v.example.shape, s.map, v.example.labels,
                                  CalibrationRule(options, v.example.shape.metres_per_px), &v.foreign);
    s.shape = std::move(v.example.shape);
    s.sensed = std::move(v.sensed);
    s.source = TrustSample::Source::kHeldOutView;
    out.push_back(std::move(s));
  }
  return out;
}
void AppendExecutedOutcome(std::vector<TrustSample>& set, const AffordanceModel& model, const ShapeImage& shape,
                           bool wrong, double weight, const GraspPipelineOptions& grasp,
                           const SensedHeights* sensed) {
  if (!model.Valid()) throw std::invalid_argument("AppendExecutedOutcome: untrained affordance model");
  if (!(weight > 0.0)) throw std::invalid_argument("AppendExecutedOutcome: weight must be positive");
  TrustSample s;
  s.shape = shape;
  s.map = model.Predict(shape);
  s.decision = DecideGrasp(shape, s.map, grasp).pixel;
  if (sensed) s.sensed = *sensed;
  s.wrong = wrong;
  s.weight = weight;
  s.source = TrustSample::Source::kExecutedGrasp;
  set.push_back(std::move(s));
}

}  // namespace irl::agent::learning
