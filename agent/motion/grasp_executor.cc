#include "agent/motion/grasp_executor.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "agent/motion/arm_tracking.h"

namespace irl::agent {
namespace {

constexpr int kWrist3 = io::kArmDof - 1;

double WrapAngle(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace

Eigen::Matrix3d TopDownToolRotation(double theta_rad) {
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  const Eigen::Vector3d x(std::cos(theta_rad), std::sin(theta_rad), 0.0);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

Eigen::Isometry3d GraspToolPose(const io::Grasp& grasp) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = TopDownToolRotation(grasp.theta);
  X.translation() = Eigen::Vector3d(grasp.x, grasp.y, grasp.z);
  return X;
}

GraspExecutor::GraspExecutor(const geometry::RobotModel& model, GraspExecutorOptions options)
    : model_(model), options_(std::move(options)) {}

void GraspExecutor::Start(const io::Grasp& grasp, const io::Observation& obs,
                          const std::optional<io::JointVector>& current_target) {
  report_.reset();
  failure_reason_.clear();
  q_cmd_ = model_.Clamp(current_target ? *current_target : obs.joints.position);
  closing_ = 0.0;
  grasp_ = grasp;
  grasp_.z = std::max(grasp.z, options_.table_z_B + options_.min_tcp_above_table_m);
  grasp_.theta = WrapAngle(grasp.theta);
  Enter(Stage::kSettleApproach, obs.time_s);
  if (!Plan(q_cmd_)) Fail(failure_reason_, obs);
}

bool GraspExecutor::Plan(const io::JointVector& q_start) {
  struct Candidate {
    double theta;
    geometry::IkResult pregrasp;
  };
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  std::vector<Candidate> candidates;
  for (double theta : {grasp_.theta, WrapAngle(grasp_.theta + M_PI)}) {
    io::Grasp g = grasp_;
    g.theta = theta;
    Eigen::Isometry3d X = GraspToolPose(g);
    X.translation() += options_.pregrasp_height_m * up;
    geometry::IkResult ik = geometry::SolveIk(model_, X, geometry::Frame::kTcp, q_start, options_.ik);
    if (ik.converged) candidates.push_back({theta, ik});
  }
  if (candidates.empty()) {
    failure_reason_ = "ik_pregrasp: no joint solution for the pregrasp pose";
    return false;
  }
  // Least wrist_3 turn first, then least overall joint motion.
  std::stable_sort(
      candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
        const double wa = std::abs(a.pregrasp.q[kWrist3] - q_start[kWrist3]);
        const double wb = std::abs(b.pregrasp.q[kWrist3] - q_start[kWrist3]);
        if (std::abs(wa - wb) > 1e-9) return wa < wb;
        return geometry::MaxJointDistance(a.pregrasp.q, q_start) < geometry::MaxJointDistance(b.pregrasp.q, q_start);
      });
  for (const Candidate& c : candidates) {
    io::Grasp g = grasp_;
    g.theta = c.theta;
    const Eigen::Isometry3d X_grasp = GraspToolPose(g);
    Eigen::Isometry3d X_pre = X_grasp;
    X_pre.translation() += options_.pregrasp_height_m * up;
    Eigen::Isometry3d X_lift = X_grasp;
    X_lift.translation() += options_.lift_height_m * up;
    const geometry::IkResult at_grasp = geometry::SolveIk(model_, X_grasp, geometry::Frame::kTcp, c.pregrasp.q, options_.ik);
    if (!at_grasp.converged ||
        geometry::MaxJointDistance(at_grasp.q, c.pregrasp.q) > 1.0) {  // a branch change, not a line
      failure_reason_ = "ik_grasp: no joint solution for the grasp pose";
      continue;
    }
    const geometry::IkResult at_lift = geometry::SolveIk(model_, X_lift, geometry::Frame::kTcp, at_grasp.q, options_.ik);
    if (!at_lift.converged) {
      failure_reason_ = "ik_lift: no joint solution for the lift pose";
      continue;
    }
    grasp_.theta = c.theta;
    X_B_pregrasp_ = X_pre;
    X_B_grasp_ = X_grasp;
    X_B_lift_ = X_lift;
    q_pregrasp_ = c.pregrasp.q;
    approach_ = JointTrajectory(q_start, q_pregrasp_, model_.VelocityLimits(), options_.approach);
    descend_ = CartesianLine(X_B_pregrasp_, X_B_grasp_, options_.line);
    lift_ = CartesianLine(X_B_grasp_, X_B_lift_, options_.line);
    failure_reason_.clear();
    return true;
  }
  return false;
}

bool GraspExecutor::Settled(const io::Observation& obs) const {
  return ArmSettled(obs, q_cmd_, options_.settle_position_tol_rad, options_.settle_velocity_tol_rad_s);
}

void GraspExecutor::Enter(Stage stage, double time_s) {
  stage_ = stage;
  stage_start_s_ = time_s;
}

void GraspExecutor::Fail(const std::string& reason, const io::Observation& obs) {
  failure_reason_ = reason;
  stage_ = Stage::kFailed;
  io::GraspReport report;
  report.grasp = grasp_;
  report.sensed_success = false;
  report.sensed_width_m = obs.joints.gripper_width_m;
  report.time_s = obs.time_s;
  report_ = report;
}

bool GraspExecutor::FollowLine(const CartesianLine& line, double t_s, const io::Observation& obs,
                               const char* what) {
  const auto error = StepAlongLine(model_, line, t_s, options_.ik, options_.max_ik_step_rad, &q_cmd_);
  if (error) Fail(std::string(what) + ": " + *error, obs);
  return !error;
}

io::ArmCommand GraspExecutor::HoldCommand() const {
  io::ArmCommand cmd;
  cmd.position = q_cmd_;
  cmd.gripper_closing = closing_;
  return cmd;
}

io::ArmCommand GraspExecutor::Tick(const io::Observation& obs) {
  const double now = obs.time_s;
  // A few stage changes may happen within one tick (e.g. settled -> start the motion).
  for (int guard = 0; guard < 16; ++guard) {
    const double t = now - stage_start_s_;
    const bool settle_over = t >= options_.settle_timeout_s || Settled(obs);
    switch (stage_) {
      case Stage::kIdle:
      case Stage::kDone:
      case Stage::kFailed:
        return HoldCommand();
      case Stage::kSettleApproach:
        if (!settle_over) return HoldCommand();
        Enter(Stage::kApproach, now);
        continue;
      case Stage::kApproach:
        q_cmd_ = approach_.Sample(t).position;
        if (t < approach_.duration_s()) return HoldCommand();
        Enter(Stage::kSettleDescend, now);
        return HoldCommand();
      case Stage::kSettleDescend:
        if (!settle_over) return HoldCommand();
        Enter(Stage::kDescend, now);
        continue;
      case Stage::kDescend:
        if (!FollowLine(descend_, t, obs, "descend")) return HoldCommand();
        if (t >= descend_.duration_s()) Enter(Stage::kSettleClose, now);
        return HoldCommand();
      case Stage::kSettleClose:
        if (!settle_over) return HoldCommand();
        Enter(Stage::kClose, now);
        continue;
      case Stage::kClose:
        closing_ =
            options_.close_ramp_s > 0.0 ? std::clamp(t / options_.close_ramp_s, 0.0, 1.0) : 1.0;
        if (t < options_.close_ramp_s) return HoldCommand();
        closing_ = 1.0;
        Enter(Stage::kCloseWait, now);
        return HoldCommand();
      case Stage::kCloseWait:
        if (t < options_.close_wait_s) return HoldCommand();
        Enter(Stage::kSettleLift, now);
        continue;
      case Stage::kSettleLift:
        if (!settle_over) return HoldCommand();
        Enter(Stage::kLift, now);
        continue;
      case Stage::kLift:
        if (!FollowLine(lift_, t, obs, "lift")) return HoldCommand();
        if (t >= lift_.duration_s()) Enter(Stage::kHold, now);
        return HoldCommand();
      case Stage::kHold: {
        if (t < options_.hold_wait_s) return HoldCommand();
        io::GraspReport report;
        report.grasp = grasp_;
        report.sensed_width_m = obs.joints.gripper_width_m;
        report.sensed_success = obs.joints.gripper_width_m > options_.success_min_width_m;
        report.time_s = now;
        report_ = report;
        stage_ = Stage::kDone;
        return HoldCommand();
      }
    }
  }
  return HoldCommand();
}

bool GraspExecutor::Active() const {
  return stage_ != Stage::kIdle && stage_ != Stage::kDone && stage_ != Stage::kFailed;
}

bool GraspExecutor::Done() const { return stage_ == Stage::kDone || stage_ == Stage::kFailed; }

std::string GraspExecutor::Phase() const {
  switch (stage_) {
    case Stage::kIdle:
      return "idle";
    case Stage::kSettleApproach:
      return "settle_approach";
    case Stage::kApproach:
      return "approach";
    case Stage::kSettleDescend:
      return "settle_descend";
    case Stage::kDescend:
      return "descend";
    case Stage::kSettleClose:
      return "settle_close";
    case Stage::kClose:
      return "close";
    case Stage::kCloseWait:
      return "close_wait";
    case Stage::kSettleLift:
      return "settle_lift";
    case Stage::kLift:
      return "lift";
    case Stage::kHold:
      return "hold";
    case Stage::kDone:
      return "done";
    case Stage::kFailed:
      return "failed: " + failure_reason_;
  }
  return "unknown";
}

}  // namespace irl::agent
