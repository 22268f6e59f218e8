// TrustNet-style external failure predictor beside the affordance network (thesis 7.2.2,
// appendix A.2). Convention (reports/trust_metrics.h): positive = failure = ask,
// tau = P(failure | G, I) in [0, 1], higher = riskier; the agent asks iff tau >= tau_thresh.
//
//   demonstrations --Augment (stream "trust.calibration", never the training's), a distractor
//   object (own stream), sensor noise--> held-out views --AffordanceModel::Predict, DecideGrasp
//   (the grasp pipeline's rule: the pixel, angle and pads the agent would execute)--> decision
//   --label: ContactWrong (contact_check.h): a pad pressing a distractor or prohibited pixel, or
//   either pad pressing mostly off the (transformed) demonstrated part = wrong--> calibration set
//   D_cal (+ executed-grasp outcomes)
//   --TrustNet::Train (weighted BCE, eq. A.2)--> tau = TrustNet::Predict(I, G, decision, sensed
//   heights), the decision seen in the gripper's frame (gripper_frame.h)
//
// Torch-free header (pimpl): the network lives in trust_net.cc. Images as affordance_learner.h.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/contact_check.h"
#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/gripper_frame.h"

namespace irl::agent::learning {

// ---------------------------------------------------------------------------------------------
// The calibration set.

// One labelled decision of the affordance network: what TrustNet sees (I, G) and the outcome.
struct TrustSample {
  ShapeImage shape;   // I
  GraspMap map;       // G = the affordance network's map of I
  // The decision: the executed pixel and closing angle (grasp_pipeline.h DecideGrasp on I, G);
  // empty = the argmax of G (GraspFromMap), for samples made without the pipeline.
  std::optional<GraspPixel> decision;
  // The depth sensed around the decision (gripper_frame.h), when the sample has one: the held-out
  // views of demonstrations whose heights were given, executed grasps. Empty: heights unknown.
  std::optional<SensedHeights> sensed;
  bool wrong = false; // the decision failed / would fail (the positive class)
  double weight = 1.0;  // per-sample weight in the loss (> 0)
  enum class Source { kHeldOutView, kExecutedGrasp } source = Source::kHeldOutView;
};

// The labelling rule of the held-out views: the decision (GraspFromMap of G on I) is wrong when
// it is invalid (no object pixel), or its pixel is not on the authorised band of `labels`
// (label != 1: outside it, label 0, or on a prohibited band, label -1).
bool DecisionWrong(const ShapeImage& shape, const GraspMap& map, const LabelMap& labels);

// The same rule with tolerances (crop pixels) and the pixels of other objects: the decision is
// wrong when it is invalid, on a `foreign` pixel (another object in view; may be null), on a
// prohibited pixel or within prohibited_clearance_px of one (the pads would touch it); otherwise
// right when an authorised pixel is within authorised_tolerance_px (0 = on the band itself).
// With both tolerances 0 and no foreign mask it is the rule above. Throws std::invalid_argument
// on mismatched sizes or negative tolerances.
struct DecisionRule {
  double authorised_tolerance_px = 0.0;
  double prohibited_clearance_px = 0.0;
};
bool DecisionWrong(const ShapeImage& shape, const GraspMap& map, const LabelMap& labels, const DecisionRule& rule,
                   const std::vector<std::uint8_t>* foreign = nullptr);

enum class CalibrationLabel { kPadContacts, kArgmaxBand };

struct CalibrationOptions {
  // The held-out views: the training's augmentation (translation, rotation, random erasing), a
  // little harsher on erasing so that the set contains failures (a view whose band is mostly
  // erased must be refused), and a sensor-noise model the agent knows it has: each pixel on the
  // object's one-pixel border flips with `border_flip` (a ragged depth edge), each other pixel
  // with `speckle` (isolated wrong depth returns). Labels follow I: a flipped-off pixel loses
  // its label, a flipped-on one gets 0.
  AugmentOptions augment = [] {
    AugmentOptions a;
    a.max_erasures = 4;
    a.erase_max_px = 12;
    return a;
  }();
  double border_flip = 0.15;
  double speckle = 0.003;
  // Labels of the pixels the border flips turn on (AddShapeNoise's border_takes_part): a pad
  // closing on a ragged edge still lands on the part behind it. Off = such a pixel is unlabelled,
  // and a pad pressing only it counts as off the part (on a small part such as a screw head the
  // pads press one or two edge pixels, so nearly every noisy view was labelled wrong).
  bool border_takes_part = true;
  // Another object in view (the agent knows its table is not always clear; its segmentation keeps
  // what touches the object): with probability distractor_fraction a view gets a distractor, one
  // of the agent's own synthetic shapes (synthetic_shapes.h, RandomPretrainShape, never the object
  // library) scaled by a factor uniform in [distractor_scale_min, distractor_scale_max], slid in
  // from a uniform direction until its Chebyshev gap to the object is a uniform 0..distractor_max_gap_px
  // crop pixels (0 = 8-connected, touching). Its pixels are label 0 and foreign: an argmax there is
  // wrong. The view is then shifted (whole pixels) so that the centroid of object + distractor is
  // the crop centre (distractor_recentre: ShapeFromDepth centres its crop on every object pixel)
  // and, with largest_component, reduced to its largest 8-connected component as
  // ShapeOptions::keep_largest_component does (a larger, detached distractor then replaces the
  // object). Drawn from its own stream, so the views without a distractor keep their draws. With
  // largest_component, every view is also reduced to its largest component after the sensor noise
  // (isolated speckle and erased-off pieces never reach the network in use either).
  double distractor_fraction = 0.3;
  double distractor_scale_min = 0.6, distractor_scale_max = 1.4;
  // With the demonstrations' heights (CalibrationViews' demo_heights), a distractor's height above
  // the table: uniform in [min, max], m, from the stream "trust.calibration.height".
  double distractor_height_min_m = 0.01, distractor_height_max_m = 0.08;
  int distractor_max_gap_px = 1;
  bool distractor_recentre = true;
  bool largest_component = true;
  // The label's tolerances, metres on the table plane (converted with the view's metres_per_px):
  // the pads are 22 mm wide (assets/robot: half-width 11 mm), so an argmax within 11 mm of the
  // demonstrated authorised band still puts them on it, and one within 11 mm of a prohibited band
  // touches it. 0 and 0 = the exact band rule.
  double authorised_tolerance_m = 0.011;
  double prohibited_clearance_m = 0.011;
  // The label of a view. kPadContacts (the default): the grasp the agent would execute on the view
  // (DecideGrasp with `grasp`, the same rule and gripper as the grasp pipeline) judged by
  // ContactWrong (contact_check.h): both pads' pressed pixels over the view's transformed part
  // labels and its foreign mask. kArgmaxBand: DecisionWrong with CalibrationRule (the argmax of G
  // against the demonstrated band with the tolerances above).
  CalibrationLabel label = CalibrationLabel::kPadContacts;
  GraspPipelineOptions grasp;
  ContactCheckOptions contact;
};

// The sensor-noise model of CalibrationOptions on one example (I and L together), drawing from rng.
// A flipped-off pixel loses its label; a flipped-on one is unlabelled (0), or, with
// border_takes_part, a flipped-on border pixel (a ragged depth edge: the object seen one pixel
// wider) takes the label of the part it borders: -1 if a 4-neighbour of the original is
// prohibited, else 1 if one is authorised, else 0. Isolated speckle stays 0. (The calibration
// views' heights take the highest of those neighbours instead.)
TrainingExample AddShapeNoise(const TrainingExample& example, double border_flip, double speckle,
                              std::mt19937_64& rng, bool border_takes_part = false);

// The distractor of CalibrationOptions pasted into `view` (I, L and `foreign`, the mask of other
// objects' pixels, resized to I when it differs), drawing from rng. Returns false (view unchanged)
// when the view has no object pixel or the distractor found no place.
bool AddDistractor(TrainingExample& view, std::vector<std::uint8_t>& foreign, const CalibrationOptions& options,
                   std::mt19937_64& rng);

// One held-out view: I, its transformed labels, the foreign mask, whether it has a distractor.
struct CalibrationView {
  TrainingExample example;
  std::vector<std::uint8_t> foreign;  // 1 = a distractor pixel (label 0), same layout as I
  bool distractor = false;
  // With the demonstrations' heights: the view's, moved, erased and flipped with I; distractor
  // pixels get the distractor's drawn height; pixels the sensor model turned off are missing returns.
  std::optional<SensedHeights> sensed;
};

// The n views of CalibrationSet, before prediction: Augment (stream io::MakeStream(seed,
// "trust.calibration")), AddDistractor (stream "trust.calibration.distractor": one draw per view
// whether it gets one, then the distractor's draws), AddShapeNoise (the first stream).
// demo_heights (may be null): one height profile per demonstration (SenseHeights on the frame it
// was cut from), carried into every view's `sensed`; the views themselves are the same with or
// without it. Deterministic. Throws std::invalid_argument on no demonstration, n < 0, bad options
// or height profiles that do not match the demonstrations.
std::vector<CalibrationView> CalibrationViews(const std::vector<TrainingExample>& demos, int n, std::uint64_t seed,
                                              const CalibrationOptions& options = {},
                                              const std::vector<SensedHeights>* demo_heights = nullptr);

// The rule of CalibrationSet for a view of pitch metres_per_px (m per crop pixel).
DecisionRule CalibrationRule(const CalibrationOptions& options, double metres_per_px);

// n held-out augmented views of the demonstrations (round-robin, CalibrationViews), each
// predicted by `model` and labelled with DecisionWrong (CalibrationRule, the view's foreign mask)
// against the view's transformed label map. The affordance training uses the stream
// "learning.augment", so with the training's seed the views are still new ones. Deterministic.
// Throws std::invalid_argument on an untrained model, no demonstration, n < 0 or mismatched sizes.
// With demo_heights, every sample carries its view's heights (TrustSample::sensed).
std::vector<TrustSample> CalibrationSet(const AffordanceModel& model, const std::vector<TrainingExample>& demos,
                                        int n, std::uint64_t seed, const CalibrationOptions& options = {},
                                        const std::vector<SensedHeights>* demo_heights = nullptr);

// The outcome of a grasp the agent executed and sensed (dropped, or corrected by the operator =
// wrong; held and accepted = right), appended to the calibration set for the next TrustNet
// training. `weight` lets a sensed outcome count more than one synthetic view.
// The sample's decision is the grasp pipeline's on that shape (DecideGrasp with `grasp`); `sensed`
// (may be null) the depth sensed around it.
void AppendExecutedOutcome(std::vector<TrustSample>& set, const AffordanceModel& model, const ShapeImage& shape,
                           bool wrong, double weight = 1.0, const GraspPipelineOptions& grasp = {},
                           const SensedHeights* sensed = nullptr);

// ---------------------------------------------------------------------------------------------
// The loss (eq. A.2, written out): with y = 1 for a failure and p = tau,
//   L = -(1/n) sum_i s_i [ w_fail y_i log p_i + w_success (1 - y_i) log(1 - p_i) ],
// s_i the sample weights (1 when empty), log clamped at log(1e-12). Plain BCE (eq. 7.1) is
// w_fail = w_success = 1. The risk appetite gamma = w_fail / w_success (w_success = 1): gamma > 1
// makes a missed failure costlier, so tau rises and failures gather at high tau. The thesis's eq.
// A.2 is garbled in the source (both terms log tau-hat, gamma = omega_1 / omega_0 with omega_1 on
// the (1 - tau) term); we follow its description of figure A.3 (gamma = 100 concentrates the bad
// predictions, gamma = 1 the good ones), which only holds with gamma weighting failures.
// Computed with the same tensor code as the training. Throws std::invalid_argument on mismatched
// sizes, an empty input, p outside [0, 1] or negative weights.
double WeightedBce(const std::vector<double>& p, const std::vector<int>& wrong, double w_fail, double w_success,
                   const std::vector<double>& sample_weights = {});

// ---------------------------------------------------------------------------------------------
// The network.

struct TrustNetOptions {
  double gamma = 1.0;       // risk appetite, w_fail / w_success (1 = plain BCE)
  int epochs = 40;
  int batch_size = 32;
  double learning_rate = 3e-3;  // Adam
  double weight_decay = 1e-4;   // L2 on the weights
  std::uint64_t seed = 1;
  int threads = 1;          // intra-op threads (DESIGN.md §3: one)
};

struct TrustNetReport {
  double first_epoch_loss = 0.0, last_epoch_loss = 0.0;
  int steps = 0, parameters = 0, samples = 0, failures = 0;
};

// tau = sigmoid(f(I, G, decision, sensed)). Architecture (trust_net.cc): a global branch on 64 x 64
// channels [I, G on the object, a Gaussian spot at the decision's pixel] (three stride-2
// convolutions, mean and max pooling); a gripper branch on the decision's gripper frame
// (gripper_frame.h: 40 x 40 cells of 3 mm rotated to the closing angle and centred on the grasp,
// channels shape, map, height, pad patches; three stride-2 convolutions, mean and max pooled, and
// its 5 x 5 x 16 output reduced by a 1 x 1 convolution to 2 channels and kept in place, so that
// where something lies relative to the pads survives); 6 summary scalars of G (its value at the
// pixel, the best value farther than 8 px from it, their margin, mean G on the object, the object
// fraction with G > 0 and with G within 0.1 of the maximum) and the frame's 4 scalars (heights
// known, z against the local top, missing returns, width against the opening); all concatenated
// into a 32-unit ReLU layer and one sigmoid. Without sensed heights the height channel and its
// scalars are 0 (a network trained without heights is used without them).
class TrustNet {
 public:
  TrustNet();  // untrained (Valid() false)
  ~TrustNet();
  TrustNet(const TrustNet&);  // shares the immutable trained weights
  TrustNet& operator=(const TrustNet&);
  TrustNet(TrustNet&&) noexcept;
  TrustNet& operator=(TrustNet&&) noexcept;

  // Deterministic: the same samples, options and seed give bit-identical weights. Throws
  // std::invalid_argument on an empty set, mismatched sizes or bad options. A set with one class
  // only trains (tau goes to that class), it is the caller's business to check failures > 0.
  static TrustNet Train(const std::vector<TrustSample>& samples, const TrustNetOptions& options,
                        TrustNetReport* report = nullptr);

  bool Valid() const { return impl_ != nullptr; }
  int input_size() const;
  double gamma() const;
  // tau in [0, 1] for the decision `decision` on I (null: the argmax of G, GraspFromMap), with the
  // depth sensed around it (null: unknown; ignored when the network was trained without heights,
  // trained_with_heights() false). Throws std::invalid_argument on size mismatch.
  double Predict(const ShapeImage& shape, const GraspMap& map, const GraspPixel* decision = nullptr,
                 const SensedHeights* sensed = nullptr) const;
  // The logit z of the same decision (the network's float32 output; Predict = 1 / (1 + e^-z) in
  // double): a ranking key that does not saturate where tau rounds to 0 or 1.
  double PredictLogit(const ShapeImage& shape, const GraspMap& map, const GraspPixel* decision = nullptr,
                      const SensedHeights* sensed = nullptr) const;
  // Whether any training sample had sensed heights (else they are never fed to the network).
  bool trained_with_heights() const;

  std::string Save() const;
  static TrustNet Load(const std::string& bytes);  // throws std::runtime_error on bad bytes
  std::vector<float> Weights() const;

  struct Impl;

 private:
  explicit TrustNet(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

}  // namespace irl::agent::learning
