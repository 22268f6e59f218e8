#include "agent/motion/put_back_executor.h"

#include <algorithm>
#include <utility>

#include "agent/motion/arm_tracking.h"
#include "agent/motion/grasp_executor.h"

namespace irl::agent {

PutBackExecutor::PutBackExecutor(const geometry::RobotModel& model, PutBackOptions options)
    : model_(model), options_(std::move(options)) {}

void PutBackExecutor::Start(const io::Grasp& taken, const io::Observation& obs, const io::JointVector& q_target,
                            double closing) {
  failure_reason_.clear();
  q_cmd_ = model_.Clamp(q_target);
  closing_ = closing_from_ = closing;
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  X_B_place_ = GraspToolPose(taken);
  X_B_place_.translation() += options_.release_above_m * up;
  X_B_above_ = X_B_place_;
  X_B_above_.translation() += options_.above_m * up;
  Enter(Stage::kSettleCarry, obs.time_s);
  const Eigen::Isometry3d X_now = geometry::ForwardKinematics(model_, q_cmd_, geometry::Frame::kTcp);
  const Eigen::Vector3d d = X_now.translation() - X_B_place_.translation();
  const bool over_place = d.head<2>().norm() <= options_.over_place_m && d.z() <= options_.above_m + options_.over_place_m;
  io::JointVector q_lower_from = q_cmd_;
  Eigen::Isometry3d X_lower_from = X_now;
  if (!over_place) {
    const geometry::IkResult ik = geometry::SolveIk(model_, X_B_above_, geometry::Frame::kTcp, q_cmd_, options_.ik);
    if (!ik.converged) return Fail("ik_above: no joint solution over the place");
    carry_ = JointTrajectory(q_cmd_, ik.q, model_.VelocityLimits(), options_.carry);
    q_lower_from = ik.q;
    X_lower_from = X_B_above_;
  } else {
    carry_ = JointTrajectory(q_cmd_, q_cmd_, model_.VelocityLimits(), options_.carry);
  }
  const geometry::IkResult at_place = geometry::SolveIk(model_, X_B_place_, geometry::Frame::kTcp, q_lower_from, options_.ik);
  if (!at_place.converged || geometry::MaxJointDistance(at_place.q, q_lower_from) > 1.0) {
    return Fail("ik_place: no joint solution for the place on the line down");
  }
  lower_ = CartesianLine(X_lower_from, X_B_place_, options_.line);
  rise_ = CartesianLine(X_B_place_, X_B_above_, options_.line);
}

bool PutBackExecutor::Settled(const io::Observation& obs) const {
  return ArmSettled(obs, q_cmd_, options_.settle_position_tol_rad, options_.settle_velocity_tol_rad_s);
}

void PutBackExecutor::Enter(Stage stage, double time_s) {
  stage_ = stage;
  stage_start_s_ = time_s;
}

void PutBackExecutor::Fail(const std::string& reason) {
  failure_reason_ = reason;
  stage_ = Stage::kFailed;
}

bool PutBackExecutor::FollowLine(const CartesianLine& line, double t_s, const char* what) {
  const auto error = StepAlongLine(model_, line, t_s, options_.ik, options_.max_ik_step_rad, &q_cmd_);
  if (error) Fail(std::string(what) + ": " + *error);
  return !error;
}

io::ArmCommand PutBackExecutor::Command() const {
  io::ArmCommand cmd;
  cmd.position = q_cmd_;
  cmd.gripper_closing = closing_;
  return cmd;
}

io::ArmCommand PutBackExecutor::Tick(const io::Observation& obs) {
  const double now = obs.time_s;
  for (int guard = 0; guard < 16; ++guard) {  // a few stage changes may happen within one tick
    const double t = now - stage_start_s_;
    const bool settle_over = t >= options_.settle_timeout_s || Settled(obs);
    switch (stage_) {
      case Stage::kIdle:
      case Stage::kDone:
      case Stage::kFailed:
        return Command();
      case Stage::kSettleCarry:
        if (!settle_over) return Command();
        Enter(Stage::kCarry, now);
        continue;
      case Stage::kCarry:
        q_cmd_ = carry_.Sample(t).position;
        if (t < carry_.duration_s()) return Command();
        Enter(Stage::kSettleLower, now);
        return Command();
      case Stage::kSettleLower:
        if (!settle_over) return Command();
        Enter(Stage::kLower, now);
        continue;
      case Stage::kLower:
        if (!FollowLine(lower_, t, "lower")) return Command();
        if (t >= lower_.duration_s()) Enter(Stage::kSettleOpen, now);
        return Command();
      case Stage::kSettleOpen:
        if (!settle_over) return Command();
        Enter(Stage::kOpen, now);
        continue;
      case Stage::kOpen: {
        const double a = options_.open_ramp_s > 0.0 ? std::clamp(t / options_.open_ramp_s, 0.0, 1.0) : 1.0;
        closing_ = closing_from_ * (1.0 - a);
        if (t < options_.open_ramp_s) return Command();
        closing_ = 0.0;
        Enter(Stage::kOpenWait, now);
        return Command();
      }
      case Stage::kOpenWait:
        if (t < options_.open_wait_s) return Command();
        Enter(Stage::kRise, now);
        continue;
      case Stage::kRise:
        if (!FollowLine(rise_, t, "rise")) return Command();
        if (t >= rise_.duration_s()) stage_ = Stage::kDone;
        return Command();
    }
  }
  return Command();
}

std::string PutBackExecutor::Phase() const {
  switch (stage_) {
    case Stage::kIdle: return "idle";
    case Stage::kSettleCarry: return "settle_carry";
    case Stage::kCarry: return "carry";
    case Stage::kSettleLower: return "settle_lower";
    case Stage::kLower: return "lower";
    case Stage::kSettleOpen: return "settle_open";
    case Stage::kOpen: return "open";
    case Stage::kOpenWait: return "open_wait";
    case Stage::kRise: return "rise";
    case Stage::kDone: return "done";
    case Stage::kFailed: return "failed: " + failure_reason_;
  }
  return "unknown";
}

}  // namespace irl::agent
