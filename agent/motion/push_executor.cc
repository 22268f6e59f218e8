#include "agent/motion/push_executor.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "agent/motion/arm_tracking.h"
#include "agent/motion/grasp_executor.h"

namespace irl::agent {
namespace {

constexpr int kWrist3 = io::kArmDof - 1;

// Largest t in [0, length] with p + t d inside the square |x|, |y| <= a (p inside it).
double ClipToSquare(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double a, double length) {
  double t = length;
  for (int i = 0; i < 2; ++i) {
    if (d[i] > 1e-12) t = std::min(t, (a - p[i]) / d[i]);
    if (d[i] < -1e-12) t = std::min(t, (-a - p[i]) / d[i]);
  }
  return std::max(t, 0.0);
}

}  // namespace

double PushDirectionAngle(int direction) { return direction * (2.0 * M_PI / kPushDirections); }

std::optional<PushPlan> PlanPush(const Push& push, const BinLayout& bin, const PushOptions& options) {
  if (push.direction < 0 || push.direction >= kPushDirections) return std::nullopt;
  const double a = bin.inner_half_size_m - options.wall_clearance_m;
  const Eigen::Vector2d p = Eigen::Vector2d(push.x, push.y) - bin.centre_B;
  if (!(a > 0.0) || std::abs(p.x()) > a || std::abs(p.y()) > a) return std::nullopt;
  const double angle = PushDirectionAngle(push.direction);
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  PushPlan plan;
  plan.push = push;
  plan.length_m = ClipToSquare(p, d, a, options.length_m);
  plan.shortened = plan.length_m < options.length_m;
  const double z = bin.floor_z_B + options.fingertip_above_floor_m + options.fingertip_below_tcp_m;
  plan.start_B = Eigen::Vector3d(push.x, push.y, z);
  const Eigen::Vector2d end = Eigen::Vector2d(push.x, push.y) + plan.length_m * d;
  plan.end_B = Eigen::Vector3d(end.x(), end.y(), z);
  return plan;
}

PushExecutor::PushExecutor(const geometry::RobotModel& model, BinLayout bin, PushOptions options)
    : model_(model), bin_(std::move(bin)), options_(std::move(options)) {}

void PushExecutor::Start(const Push& push, const io::Observation& obs,
                         const std::optional<io::JointVector>& current_target) {
  failure_reason_.clear();
  q_cmd_ = model_.Clamp(current_target ? *current_target : obs.joints.position);
  closing_from_ = closing_;
  plan_ = PlanPush(push, bin_, options_);
  Enter(Stage::kSettleClose, obs.time_s);
  if (!plan_) {
    Fail("outside_bin: the push starts outside the bin's square or has no direction 0..7");
    return;
  }
  if (!Plan(q_cmd_)) Fail(failure_reason_);
}

bool PushExecutor::Plan(const io::JointVector& q_start) {
  const PushPlan& p = *plan_;
  const double above = bin_.floor_z_B + bin_.wall_height_m + options_.approach_above_wall_m;
  // Jaws across the push: the closed fingers side by side face the direction of motion.
  const double across = PushDirectionAngle(p.push.direction) + M_PI / 2;
  struct Candidate {
    Eigen::Matrix3d R;
    geometry::IkResult ik;
  };
  std::vector<Candidate> candidates;
  for (double theta : {across, across + M_PI}) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = TopDownToolRotation(theta);
    X.translation() = Eigen::Vector3d(p.start_B.x(), p.start_B.y(), above);
    geometry::IkResult ik = geometry::SolveIk(model_, X, geometry::Frame::kTcp, q_start, options_.ik);
    if (ik.converged) candidates.push_back({X.linear(), ik});
  }
  if (candidates.empty()) {
    failure_reason_ = "ik_approach: no joint solution above the push start";
    return false;
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    return std::abs(a.ik.q[kWrist3] - q_start[kWrist3]) < std::abs(b.ik.q[kWrist3] - q_start[kWrist3]) - 1e-9;
  });
  const Candidate& c = candidates.front();
  auto pose = [&](const Eigen::Vector3d& t) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = c.R;
    X.translation() = t;
    return X;
  };
  const Eigen::Isometry3d X_above_start = pose({p.start_B.x(), p.start_B.y(), above});
  const Eigen::Isometry3d X_start = pose(p.start_B), X_end = pose(p.end_B);
  const Eigen::Isometry3d X_above_end = pose({p.end_B.x(), p.end_B.y(), above});
  approach_ = JointTrajectory(q_start, c.ik.q, model_.VelocityLimits(), options_.approach);
  descend_ = CartesianLine(X_above_start, X_start, options_.vertical);
  line_ = CartesianLine(X_start, X_end, options_.line);
  rise_ = CartesianLine(X_end, X_above_end, options_.vertical);
  return true;
}

bool PushExecutor::Settled(const io::Observation& obs) const {
  return ArmSettled(obs, q_cmd_, options_.settle_position_tol_rad, options_.settle_velocity_tol_rad_s);
}

bool PushExecutor::FollowLine(const CartesianLine& line, double t_s, const char* what) {
  const auto error = StepAlongLine(model_, line, t_s, options_.ik, options_.max_ik_step_rad, &q_cmd_);
  if (error) Fail(std::string(what) + ": " + *error);
  return !error;
}

void PushExecutor::Enter(Stage stage, double time_s) {
  stage_ = stage;
  stage_start_s_ = time_s;
}

void PushExecutor::Fail(const std::string& reason) {
  failure_reason_ = reason;
  stage_ = Stage::kFailed;
}

io::ArmCommand PushExecutor::HoldCommand() const {
  io::ArmCommand cmd;
  cmd.position = q_cmd_;
  cmd.gripper_closing = closing_;
  return cmd;
}

io::ArmCommand PushExecutor::Tick(const io::Observation& obs) {
  const double now = obs.time_s;
  for (int guard = 0; guard < 16; ++guard) {
    const double t = now - stage_start_s_;
    const bool settle_over = t >= options_.settle_timeout_s || Settled(obs);
    switch (stage_) {
      case Stage::kIdle:
      case Stage::kDone:
      case Stage::kFailed:
        return HoldCommand();
      case Stage::kSettleClose:
        if (!settle_over) return HoldCommand();
        Enter(Stage::kClose, now);
        continue;
      case Stage::kClose: {
        const double s = options_.close_ramp_s > 0.0 ? std::clamp(t / options_.close_ramp_s, 0.0, 1.0) : 1.0;
        closing_ = closing_from_ + (1.0 - closing_from_) * s;
        if (s < 1.0) return HoldCommand();
        Enter(Stage::kApproach, now);
        continue;
      }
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
        if (!FollowLine(descend_, t, "descend")) return HoldCommand();
        if (t >= descend_.duration_s()) Enter(Stage::kPush, now);
        return HoldCommand();
      case Stage::kPush:
        if (!FollowLine(line_, t, "push")) return HoldCommand();
        if (t >= line_.duration_s()) Enter(Stage::kRise, now);
        return HoldCommand();
      case Stage::kRise:
        if (!FollowLine(rise_, t, "rise")) return HoldCommand();
        if (t >= rise_.duration_s()) Enter(Stage::kDone, now);
        return HoldCommand();
    }
  }
  return HoldCommand();
}

bool PushExecutor::Active() const { return stage_ != Stage::kIdle && !Done(); }
bool PushExecutor::Done() const { return stage_ == Stage::kDone || stage_ == Stage::kFailed; }
bool PushExecutor::Failed() const { return stage_ == Stage::kFailed; }

std::string PushExecutor::Phase() const {
  switch (stage_) {
    case Stage::kIdle: return "idle";
    case Stage::kSettleClose: return "settle_close";
    case Stage::kClose: return "close";
    case Stage::kApproach: return "approach";
    case Stage::kSettleDescend: return "settle_descend";
    case Stage::kDescend: return "descend";
    case Stage::kPush: return "push";
    case Stage::kRise: return "rise";
    case Stage::kDone: return "done";
    case Stage::kFailed: return "failed: " + failure_reason_;
  }
  return "idle";
}

}  // namespace irl::agent
