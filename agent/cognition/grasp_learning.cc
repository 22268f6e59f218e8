// IrlAgent's grasp preferences (thesis 4.3, 5, 7.2): the grasp for a (person, object)
// from the learned network or the demonstrated-point stand-in, the networks and trust
// estimators loaded from perceptual memory, and learning from demonstrations (training,
// refining, recalibrating the trust networks). Frames: B = robot base, O = object, m, rad.
#include "agent/cognition/irl_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agent/cognition/object_frame.h"
#include "agent/learning/example_codec.h"
#include "agent/learning/gripper_grasp.h"
#include "agent/learning/part_region.h"
#include "agent/learning/trust_net.h"
#include "agent/perception/fingertip_detector.h"
#include "sim/io/seed.h"

namespace irl::agent::cognition {
using nlohmann::json;

namespace {

// What a preference's authorised demonstrated pinches tell the gripper rule: their widths (its
// chord rules, learning::GripperGraspOptions::pinch_widths_m), their closings relative to the
// object's major axis (its axis term, pinch_axis_angles_rad) and their positions along it (its
// position term, pinch_axis_positions).
void SetPinchPriors(const memory::AffordanceModel& m, learning::GripperGraspOptions* o) {
  o->pinch_widths_m.clear();
  o->pinch_axis_angles_rad.clear();
  o->pinch_axis_positions.clear();
  for (const memory::AffordanceDemo& d : m.demos) {
    if (!d.authorised) continue;
    o->pinch_widths_m.push_back(
        learning::PinchWidth(d.thumb_B, d.index_B, perception::FingertipDetectorOptions{}.marker_radius_m));
    if (d.axis_closing_rad) o->pinch_axis_angles_rad.push_back(*d.axis_closing_rad);
    if (d.axis_position) o->pinch_axis_positions.push_back(*d.axis_position);
  }
}

}  // namespace

std::optional<learning::PipelineGrasp> IrlAgent::LearnedGrasp(const std::string& human_key,
                                                              const std::string& object) const {
  const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
  const SceneObject* o = FindInScene(object);
  if (!m || !o || m->method != memory::AffordanceMethod::kCnn) return std::nullopt;
  learning::GraspPipelineOptions po = learning::PipelineOnTable(config_.body.table_z_B);
  po.centre_px = o->proto.centroid_px;
  SetPinchPriors(*m, &po.gripper);
  return learning::RunGraspPipeline(Network(human_key, object), clean_frame_, clean_X_BC_, po);
}

std::optional<IrlAgent::DecisionIntermediates> IrlAgent::LastDecisionIntermediates() const {
  if (!last_decision_run_) return std::nullopt;
  DecisionIntermediates d;
  d.index = last_decision_run_->index;
  d.run = last_decision_run_->run;
  d.closing_angle_crop_rad = last_decision_run_->closing_angle_crop_rad;
  const memory::AffordanceModel* m = perceptual_.Affordance(last_decision_run_->human, last_decision_run_->object);
  if (m && !m->examples.empty()) d.example = learning::DecodeExample(m->examples.back());
  return d;
}

std::optional<io::Grasp> IrlAgent::GraspFor(const std::string& human_key, const std::string& object) const {
  const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
  const SceneObject* o = FindInScene(object);
  if (!m || !o) return std::nullopt;
  if (m->method == memory::AffordanceMethod::kCnn) return LearnedGrasp(human_key, object)->grasp;
  // Stand-in affordance (perceptual_memory.h): the mean authorised point and closing
  // direction, in the object frame, re-applied to the object as it lies now.
  Eigen::Vector2d mid(0, 0), dir(0, 0);
  double height = 0.0;
  int n = 0;
  for (const memory::AffordanceDemo& d : m->demos) {
    if (!d.authorised) continue;
    mid += d.midpoint_O;
    height += d.height_m;
    const double a = 2.0 * d.closing_O;  // axial mean: theta and theta + pi grip alike
    dir += Eigen::Vector2d(std::cos(a), std::sin(a));
    ++n;
  }
  if (n == 0) return std::nullopt;
  mid /= n;
  height /= n;
  const Eigen::Vector2d p = FromObjectFrame(o->proto, mid);
  io::Grasp g;
  g.x = p.x();
  g.y = p.y();
  g.z = config_.body.table_z_B + height;
  g.theta = o->proto.heading_rad + 0.5 * std::atan2(dir.y(), dir.x());
  return g;
}

const learning::AffordanceModel& IrlAgent::Network(const std::string& human_key, const std::string& object) const {
  auto it = networks_.find({human_key, object});
  if (it == networks_.end()) {
    const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
    if (!m || m->method != memory::AffordanceMethod::kCnn) throw std::logic_error("IrlAgent::Network: no network for " + human_key + ", " + object);
    it = networks_.emplace(std::make_pair(human_key, object), learning::AffordanceModel::Load(m->weights)).first;
  }
  return it->second;
}

const learning::TrustEstimator& IrlAgent::Estimator(const std::string& human_key, const std::string& object) const {
  auto it = estimators_.find({human_key, object});
  if (it == estimators_.end()) {
    const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
    std::unique_ptr<learning::TrustEstimator> e;
    const std::optional<learning::TrustMethod> method = config_.trust.method;
    const std::size_t nets = m ? m->trust_nets.size() : 0;
    if (method == learning::TrustMethod::kTrustNet && nets >= 1) {
      e = learning::MakeTrustNetEstimator(learning::TrustNet::Load(m->trust_nets[0]));
    } else if (method == learning::TrustMethod::kTrustNetWeightedEnsemble && nets >= 2) {
      e = learning::MakeWeightedTrustNetEnsemble(learning::TrustNet::Load(m->trust_nets[0]),
                                                 learning::TrustNet::Load(m->trust_nets[1]));
    } else if (method == learning::TrustMethod::kContactCheck) {
      e = learning::MakeContactCheckEstimator();  // no network: the pads' contacts on G
    } else {
      // map_value, or a model taught before the trust networks existed (a loaded state): the
      // map's own value at the chosen pixel, the baseline that needs no extra network.
      e = learning::MakeMapValueEstimator();
    }
    it = estimators_.emplace(std::make_pair(human_key, object), std::move(e)).first;
  }
  return *it->second;
}

std::optional<learning::PlattScaling> IrlAgent::SensedCalibration(const std::string& human_key,
                                                                  const std::string& object) const {
  const TrustConfig& tc = config_.trust;
  if (!(tc.sensed_platt_prior > 0.0)) return std::nullopt;
  if (tc.method != learning::TrustMethod::kTrustNet && tc.method != learning::TrustMethod::kTrustNetWeightedEnsemble) {
    return std::nullopt;
  }
  const memory::AffordanceModel* m = perceptual_.Affordance(human_key, object);
  if (!m || m->method != memory::AffordanceMethod::kCnn || m->trust_nets.empty()) return std::nullopt;
  if (m->failed_grasps.empty() && m->held_grasps.empty()) return std::nullopt;
  // Each sensed grasp as the current networks decide and score it now (the calibration set's
  // rule for executed grasps, learning::AppendExecutedOutcome).
  learning::GraspPipelineOptions po;
  SetPinchPriors(*m, &po.gripper);
  const learning::AffordanceModel& net = Network(human_key, object);
  const learning::TrustEstimator& e = Estimator(human_key, object);
  std::vector<double> logits;
  std::vector<bool> wrong;
  const auto add = [&](const std::string& bytes, bool failed) {
    const learning::ShapeImage shape = learning::DecodeExample(bytes).shape;
    const learning::GraspMap map = net.Predict(shape);
    const learning::GraspDecision d = learning::DecideGrasp(shape, map, po);
    if (!d.pixel.valid) return;
    logits.push_back(e.Estimate(shape, map, d.pixel).score);
    wrong.push_back(failed);
  };
  for (const std::string& b : m->failed_grasps) add(b, true);
  for (const std::string& b : m->held_grasps) add(b, false);
  if (logits.empty()) return std::nullopt;
  learning::PlattOptions o;
  o.prior = tc.sensed_platt_prior;
  return learning::FitPlatt(logits, wrong, o);
}

learning::TrainingExample IrlAgent::DemonstrationExample(const std::vector<memory::AffordanceDemo>& demos,
                                                         const SceneObject& o) const {
  // Thesis 4.3.2: the object's binary shape from a frame without the fingers in it, the label
  // map from the demonstrated fingertip positions: each gesture's area grown over the shape to
  // the part the person meant (learning::MakePartLabelMap, as in the protocols).
  learning::ShapeOptions so;
  so.table_z_B = config_.body.table_z_B;
  learning::TrainingExample ex;
  ex.shape = learning::ShapeFromDepth(clean_frame_, clean_X_BC_, so, o.proto.centroid_px);
  std::vector<learning::FingertipGesture> gestures;
  for (const memory::AffordanceDemo& d : demos) {
    gestures.push_back(learning::GestureFromBase(d.thumb_B, d.index_B, d.authorised, clean_frame_.intrinsics, clean_X_BC_));
  }
  ex.labels = learning::MakePartLabelMap(ex.shape, gestures);
  return ex;
}

std::vector<std::string> IrlAgent::Recalibrate(const std::string& human_key, const std::string& object,
                                               const learning::AffordanceModel& net, const memory::AffordanceModel& m,
                                               json* report) const {
  const TrustConfig& tc = config_.trust;
  if (tc.method != learning::TrustMethod::kTrustNet && tc.method != learning::TrustMethod::kTrustNetWeightedEnsemble) {
    return {};
  }
  // The calibration set comes only from what the agent knows (thesis 7.2): held-out
  // augmented views of its demonstrations, labelled by where the network's grasp falls on the
  // demonstrated label map, plus the grasps it executed and sensed failing.
  std::vector<learning::TrainingExample> examples;
  for (const std::string& b : m.examples) examples.push_back(learning::DecodeExample(b));
  const std::string key = human_key + "." + object + "." + std::to_string(m.examples.size());
  learning::CalibrationOptions co;
  SetPinchPriors(m, &co.grasp.gripper);  // the rule the agent executes
  std::vector<learning::TrustSample> cal = learning::CalibrationSet(
      net, examples, tc.calibration_views, io::StreamSeed(config_.body.seed, "agent.trust.calibration." + key), co);
  for (const std::string& b : m.failed_grasps) {
    learning::AppendExecutedOutcome(cal, net, learning::DecodeExample(b).shape, true, tc.failed_grasp_weight, co.grasp);
  }
  for (const std::string& b : m.held_grasps) {
    learning::AppendExecutedOutcome(cal, net, learning::DecodeExample(b).shape, false, tc.failed_grasp_weight, co.grasp);
  }
  int failures = 0;
  for (const learning::TrustSample& t : cal) failures += t.wrong ? 1 : 0;
  std::vector<std::string> nets;
  json trained = json::array();
  const std::vector<double> gammas = tc.method == learning::TrustMethod::kTrustNet ? std::vector<double>{1.0} : std::vector<double>{1.0, 100.0};
  for (double gamma : gammas) {
    learning::TrustNetOptions to;
    to.gamma = gamma;
    to.epochs = tc.trustnet_epochs;
    to.seed = io::StreamSeed(config_.body.seed, "agent.trust.net." + key + "." + std::to_string(static_cast<int>(gamma)));
    learning::TrustNetReport tr;
    nets.push_back(learning::TrustNet::Train(cal, to, &tr).Save());
    trained.push_back({{"gamma", gamma}, {"steps", tr.steps}, {"first_epoch_loss", tr.first_epoch_loss},
                       {"last_epoch_loss", tr.last_epoch_loss}});
  }
  *report = {{"calibration_views", tc.calibration_views}, {"failed_grasps", m.failed_grasps.size()},
             {"held_grasps", m.held_grasps.size()},
             {"samples", cal.size()}, {"wrong", failures}, {"trust_nets", trained}};
  return nets;
}

memory::AffordanceModel IrlAgent::LearnGrasp(const std::string& human_key, const std::string& object,
                                             const std::vector<memory::AffordanceDemo>& demos, const SceneObject& o,
                                             bool refine, double now, json* report) const {
  const memory::AffordanceModel* old = perceptual_.Affordance(human_key, object);
  refine = refine && old && old->method == memory::AffordanceMethod::kCnn && config_.affordance_method == memory::AffordanceMethod::kCnn;
  memory::AffordanceModel m;
  if (refine) m = *old;
  m.demos.insert(m.demos.end(), demos.begin(), demos.end());
  m.learned_from = Learned(now);
  *report = nullptr;
  if (config_.affordance_method != memory::AffordanceMethod::kCnn) {
    m.method = memory::AffordanceMethod::kDemonstratedPoint;
    m.demos = demos;
    return m;
  }
  m.method = memory::AffordanceMethod::kCnn;
  const learning::TrainingExample ex = DemonstrationExample(demos, o);
  // Each new authorised pinch's closing and position relative to the object's axis, in the
  // lesson's own crop.
  for (std::size_t k = m.demos.size() - demos.size(); k < m.demos.size(); ++k) {
    memory::AffordanceDemo& d = m.demos[k];
    if (!d.authorised) continue;
    const learning::FingertipGesture g =
        learning::GestureFromBase(d.thumb_B, d.index_B, true, clean_frame_.intrinsics, clean_X_BC_);
    const std::optional<learning::PinchOnAxis> on = learning::PinchOnShapeAxis(ex.shape, g);
    d.axis_closing_rad = on ? on->closing_rad : std::nullopt;
    d.axis_position = on ? std::optional<double>(on->position) : std::nullopt;
  }
  std::vector<learning::TrainingExample> examples;
  for (const std::string& b : m.examples) examples.push_back(learning::DecodeExample(b));
  examples.push_back(ex);
  if (config_.trust.Enabled()) m.examples.push_back(learning::EncodeExample(ex));
  learning::TrainOptions to;
  to.tuples_per_demonstration = config_.train_tuples_per_demonstration;
  to.encoder_file = config_.encoder_file;
  to.seed = io::StreamSeed(config_.body.seed, "agent.affordance." + human_key + "." + object +
                                                  (refine ? "." + std::to_string(examples.size()) : std::string()));
  learning::AffordanceModel current;
  if (refine) {
    // Thesis 7.3.1: a few epochs from the current weights, on every example so far.
    current = Network(human_key, object);
    to.init_from = &current;
    // retrain_tuples is the retraining's budget in all, shared by the examples so far.
    to.tuples_per_demonstration = std::max<int>(
        1, (config_.trust.retrain_tuples + static_cast<int>(examples.size()) - 1) / static_cast<int>(examples.size()));
    to.epochs = config_.trust.retrain_epochs;
  }
  learning::TrainReport tr;
  const learning::AffordanceModel net = learning::AffordanceModel::Train(examples, to, &tr);
  m.weights = net.Save();
  // Deterministic figures only (the wall time goes to no result).
  *report = {{"tuples_per_demonstration", to.tuples_per_demonstration}, {"tuples", tr.tuples}, {"epochs", to.epochs},
             {"from_current_weights", refine},
             {"examples", examples.size()}, {"steps", tr.steps}, {"first_epoch_loss", tr.first_epoch_loss},
             {"last_epoch_loss", tr.last_epoch_loss}, {"authorised_pixels", ex.labels.Count(1)},
             {"prohibited_pixels", ex.labels.Count(-1)}, {"object_pixels", ex.shape.ObjectPixels()}};
  if (config_.trust.Enabled()) {
    json cal = nullptr;
    m.trust_nets = Recalibrate(human_key, object, net, m, &cal);
    if (!cal.is_null()) (*report)["calibration"] = cal;
  }
  return m;
}

}  // namespace irl::agent::cognition
