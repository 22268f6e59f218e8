// IrlAgent's side of the skill leaves (skill_leaves.h): the conditions it checks against
// its memories and percepts, and the actions it runs on its motors (grasp, move to the
// hand, release, retreat) and the act-or-ask gate of the trust method.
// Frames: B = robot base, m.
#include "agent/cognition/irl_agent.h"

#include <cmath>

#include "agent/knowledge/goal.h"
#include "agent/learning/example_codec.h"

namespace irl::agent::cognition {
using nlohmann::json;

namespace {

constexpr double kLiftBeforeMoveM = 0.15;     // TCP rise before carrying an object away
constexpr double kLookForHandS = 3.0;         // MoveTo(hand) fails if the hand is not seen in this time

}  // namespace

// --- Conditions ------------------------------------------------------------------------------

bool IrlAgent::KnowsHuman() {
  const knowledge::Human* h = CurrentHuman();
  return h && h->Characterised();
}

bool IrlAgent::KnowsGoal(const std::string& task) { return semantic_.TaskGoal(task).has_value(); }

bool IrlAgent::KnowsObject(const std::string& object) { return perceptual_.Appearance(object) != nullptr; }

bool IrlAgent::GoalHolds(const std::string& goal) {
  const auto g = knowledge::ParseGoal(goal);
  if (!g) return false;
  for (const auto& p : g->conjunction) {
    std::vector<int> args;
    for (const auto& a : p.args) {
      const memory::Entity* e = working_.FindEntity(a);
      if (!e) return false;
      args.push_back(e->id);
    }
    if (!working_.Holds(p.name, args)) return false;
  }
  return true;
}

bool IrlAgent::IsHolding(const std::string& object) { return !held_object_.empty() && held_object_ == object; }

bool IrlAgent::IsHoldingSomething() { return !held_object_.empty(); }

bool IrlAgent::SeesObject(const std::string& object) { return FindInScene(object) != nullptr; }

bool IrlAgent::IsHuman(const std::string& human) { return CurrentHumanKey() == human; }

bool IrlAgent::HasAffordance(const std::string& human, const std::string& object) {
  return perceptual_.Affordance(human, object) != nullptr;
}

bool IrlAgent::Delivered(const std::string& location) { return !delivered_to_.empty() && delivered_to_ == location; }

// --- Actions ---------------------------------------------------------------------------------

bt::Status IrlAgent::Grasp(const std::string& human, const std::string& object, double now, bool first) {
  const io::Observation& obs = last_obs_;
  if (first) {
    action_stage_ = 0;
    if (!AtObservation()) {
      motor_->MoveJoints(q_observation_, obs, "to_observation");
      last_motion_ = "to_observation";
      scene_fresh_ = false;
    }
  }
  if (action_stage_ == 0) {
    if (!AtObservation() || !scene_fresh_) return bt::Status::kRunning;
    // A learned grasp keeps what the network saw, for the calibration of its sensed outcome.
    executed_grasp_.reset();
    std::optional<io::Grasp> g;
    const memory::AffordanceModel* am = perceptual_.Affordance(human, object);
    if (am && am->method == memory::AffordanceMethod::kCnn && FindInScene(object)) {
      const std::optional<learning::PipelineGrasp> p = LearnedGrasp(human, object);
      if (p) g = p->grasp;
      if (p && g && config_.trust.Enabled()) executed_grasp_ = ExecutedGrasp{human, object, p->shape};
    } else {
      g = GraspFor(human, object);
    }
    if (!g) return bt::Status::kFailure;
    episodic_.RecordBeforeAction(working_, "pickup(" + object + ")", now);
    motor_->Grasp(*g, obs);
    last_motion_ = "grasp";
    scene_fresh_ = false;
    action_stage_ = 1;
    last_grasp_human_ = human;
    const auto it = part_words_.find({last_grasp_human_, object});
    last_grasp_part_ = it == part_words_.end() ? "" : it->second;
    Trace({{"action", "grasp"}, {"object", object}, {"human", last_grasp_human_},
           {"grasp_B", {g->x, g->y, g->z, g->theta}}});
    return bt::Status::kRunning;
  }
  if (motor_->Busy()) return bt::Status::kRunning;
  const auto& report = motor_->grasp_report();
  if (report) grasp_reports_.push_back(*report);
  if (report && executed_grasp_ && executed_grasp_->object == object && executed_grasp_->human == human) {
    // The sensed outcome of the learned grasp (held or dropped) joins the model's calibration:
    // the next recalibration's set and the refit of every later decision (SensedCalibration).
    if (const memory::AffordanceModel* m = perceptual_.Affordance(human, object); m && m->method == memory::AffordanceMethod::kCnn) {
      memory::AffordanceModel updated = *m;
      learning::TrainingExample e;
      e.shape = executed_grasp_->shape;
      (report->sensed_success ? updated.held_grasps : updated.failed_grasps).push_back(learning::EncodeExample(e));
      // A shared model's dataset is its owner's (the preference is one).
      const std::string* owner = perceptual_.SharedFrom(human, object);
      perceptual_.SetAffordance(owner ? *owner : human, object, updated);
      Trace({{"memory", "perceptual"}, {"write", std::string(report->sensed_success ? "held" : "failed") + " grasp of " + object +
                                                     " kept for calibration"}});
    }
  }
  executed_grasp_.reset();
  if (!report || !report->sensed_success) return bt::Status::kFailure;
  held_object_ = object;
  delivered_to_.clear();
  const int e = EntityFor(memory::EntityKind::kPhysicalObject, object);
  working_.Assert("In", {e, EntityFor(memory::EntityKind::kLocation, "gripper")}, now);
  Trace({{"memory", "working"}, {"write", "In(" + object + ", gripper)"}});
  return bt::Status::kSuccess;
}

bt::Status IrlAgent::MoveTo(const std::string& loc, double now, bool first) {
  const io::Observation& obs = last_obs_;
  if (first) {
    action_stage_ = -1;  // waiting to see the hand
    move_started_s_ = now;
  }
  if (action_stage_ == -1) {
    const knowledge::Human* h = CurrentHuman();
    std::optional<Eigen::Vector3d> hand;
    if (loc == "hand" && h) hand = h->dominant_hand == "left" ? percepts_.left_hand_B : percepts_.right_hand_B;
    if (!hand) {
      // The scene camera may not have a fresh frame yet: look for the hand for a while.
      return now - move_started_s_ < kLookForHandS ? bt::Status::kRunning : bt::Status::kFailure;
    }
    action_stage_ = 0;
    target_B_ = *hand + Eigen::Vector3d(0, 0, io::kHandoverAboveHandM);
    Eigen::Isometry3d up = motor_->CommandedTcp();
    up.translation().z() += kLiftBeforeMoveM;
    episodic_.RecordBeforeAction(working_, "putin(" + loc + ")", now);
    if (!motor_->MoveTcp(up, obs, "lift")) return bt::Status::kFailure;
    last_motion_ = "lift";
    Trace({{"action", "move_to"}, {"location", loc},
           {"target_B", {target_B_.x(), target_B_.y(), target_B_.z()}}});
    return bt::Status::kRunning;
  }
  if (motor_->Busy()) return bt::Status::kRunning;
  if (action_stage_ == 0) {
    Eigen::Isometry3d X = motor_->CommandedTcp();
    X.translation() = target_B_;
    // Keep the tool top-down; try turning about z_B if the first orientation is out of reach.
    bool ok = false;
    for (int k = 0; k < 12 && !ok; ++k) {
      Eigen::Isometry3d Xk = X;
      Xk.linear() = Eigen::AngleAxisd(k * M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X.linear();
      ok = motor_->MoveTcp(Xk, obs, "to_hand");
    }
    if (!ok) return bt::Status::kFailure;
    last_motion_ = "to_hand";
    action_stage_ = 1;
    return bt::Status::kRunning;
  }
  return bt::Status::kSuccess;
}

bt::Status IrlAgent::OpenGripper(double now, bool first) {
  const io::Observation& obs = last_obs_;
  if (first) {
    motor_->Gripper(0.0, obs);
    return bt::Status::kRunning;
  }
  if (motor_->Busy()) return bt::Status::kRunning;
  const std::string obj = held_object_;
  if (!obj.empty()) {
    const int e = EntityFor(memory::EntityKind::kPhysicalObject, obj);
    working_.Retract("In", {e, EntityFor(memory::EntityKind::kLocation, "gripper")});
    working_.Assert("In", {e, EntityFor(memory::EntityKind::kLocation, "hand")}, now);
    Trace({{"memory", "working"}, {"write", "In(" + obj + ", hand)"}});
  }
  held_object_.clear();
  delivered_to_ = "hand";
  return bt::Status::kSuccess;
}

bt::Status IrlAgent::Retreat(double now, bool first) {
  const io::Observation& obs = last_obs_;
  if (first) {
    motor_->MoveJoints(q_observation_, obs, "retreat");
    last_motion_ = "retreat";
    scene_fresh_ = false;
    return bt::Status::kRunning;
  }
  return motor_->Busy() ? bt::Status::kRunning : bt::Status::kSuccess;
}

void IrlAgent::HaltAction(const std::string& type, double now_s) {
  if (type == "ClearBin") HaltBinClearing();
  // A "stop" halts the action under way (repair.cc); the motor program was ended with it.
  if (stopping_) Trace({{"halted", type}, {"time_s", now_s}});
}

bt::Status IrlAgent::TrustsGrasp(const std::string& human, const std::string& object, double now, bool first) {
  if (!config_.trust.Enabled()) return bt::Status::kSuccess;
  const memory::AffordanceModel* m = perceptual_.Affordance(human, object);
  // Nothing to score (the stand-in), or the person has just shown it during this request.
  if (!m || m->method != memory::AffordanceMethod::kCnn || shown_this_request_.count(object)) return bt::Status::kSuccess;
  if (first && !AtObservation()) {
    motor_->MoveJoints(q_observation_, last_obs_, "to_observation");
    last_motion_ = "to_observation";
    scene_fresh_ = false;
  }
  if (!AtObservation() || !scene_fresh_) return bt::Status::kRunning;
  // The same decision on the same view: a person's branch failed on it and the default branch
  // asks it again (skill_library.h).
  if (decision_ && decision_->human == human && decision_->object == object && decision_->scene_s == last_scene_s_) {
    return decision_->ask ? bt::Status::kFailure : bt::Status::kSuccess;
  }
  const SceneObject* o = FindInScene(object);
  if (!o) return bt::Status::kFailure;
  // One pipeline run gives both the decision the trust method scores (I, G, pixel) and the
  // grasp the agent would execute.
  const learning::PipelineGrasp p = *LearnedGrasp(human, object);
  // No grasp pixel at all (nothing of the object in view) is the riskiest decision.
  double tau = 1.0;
  if (p.pixel.valid) {
    const learning::TrustEstimate est = Estimator(human, object).Estimate(p.shape, p.map, p.pixel);
    tau = est.tau;
    // The method's calibration refitted to this model's sensed grasps.
    if (const std::optional<learning::PlattScaling> platt = SensedCalibration(human, object)) {
      tau = platt->Tau(est.score);
      Trace({{"trust_sensed_refit", object}, {"sensed", platt->samples}, {"sensed_wrong", platt->wrong},
             {"a", std::round(platt->a * 1e6) / 1e6}, {"b", std::round(platt->b * 1e6) / 1e6},
             {"method_tau", std::round(est.tau * 1e9) / 1e9}});
    }
  }
  // Beside the method, the height check: the person's grasps of this object were at these heights.
  if (p.grasp) {
    std::vector<double> shown;
    for (const memory::AffordanceDemo& demo : m->demos) {
      if (demo.authorised) shown.push_back(demo.height_m);
    }
    const double height_risk = HeightRisk(p.grasp->z - config_.body.table_z_B, shown, config_.trust.height_tolerance_m);
    if (height_risk > tau) {
      Trace({{"trust_height_check", object}, {"grasp_height_m", std::round((p.grasp->z - config_.body.table_z_B) * 1e6) / 1e6},
             {"method_tau", std::round(tau * 1e9) / 1e9}});
      tau = height_risk;
    }
  }
  const GateDecision gd = gate_.Decide(tau);
  io::GraspDecision d;
  d.index = gd.index;
  d.object = object;
  d.human = human;
  d.method = config_.trust.MethodName();
  d.tau = tau;
  d.threshold = gd.threshold;
  d.ask = gd.ask;
  d.has_grasp = p.grasp.has_value();
  if (p.grasp) d.grasp = *p.grasp;
  decisions_out_.push_back(d);
  decision_ = Decision{human, object, last_scene_s_, gd.ask, p.shape};
  last_decision_run_ = DecisionRun{gd.index, human, object, p, std::nullopt};
  if (p.grasp) {  // theta in B seen in the image of the camera looking down (crop axes = image axes)
    const Eigen::Vector3d d_C = clean_X_BC_.rotation().transpose() * Eigen::Vector3d(std::cos(p.grasp->theta), std::sin(p.grasp->theta), 0.0);
    last_decision_run_->closing_angle_crop_rad = std::atan2(d_C.y(), d_C.x());
  }
  Trace({{"trust", config_.trust.MethodName()}, {"object", object}, {"human", human}, {"decision", gd.index},
         {"tau", std::round(tau * 1e9) / 1e9}, {"threshold", gd.threshold}, {"act", gd.ask ? "ask" : "act"}});
  return gd.ask ? bt::Status::kFailure : bt::Status::kSuccess;
}

}  // namespace irl::agent::cognition
