// Puts the object held in the gripper back where a grasp took it, driven by simulated time
// (io::Observation::time_s): the grasp's motion run backwards from wherever the arm stands.
//
//   settle -> carry (joint trajectory to above the place; skipped if the TCP is already over it)
//   settle -> lower (TCP straight line down to the place)
//   settle -> open (gripper_closing ramps to 0) -> open_wait
//   rise (TCP straight line up by above_m) -> done
//
// The place is the TCP pose of the grasp as executed (GraspExecutor::executed_grasp, its theta
// included: the object comes down turned as it was taken), release_above_m higher. Any IK
// failure ends in "failed", the arm holding where it is and the gripper as it was.
// Frames: B = robot base; TCP pose X_BT (metres, rad).
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "agent/motion/trajectory.h"
#include "sim/io/types.h"

namespace irl::agent {

struct PutBackOptions {
  double above_m = 0.12;            // carry height over the place, and the rise after the release, m
  double release_above_m = 0.003;   // TCP over the grasp's height at the release, m
  double over_place_m = 0.02;       // TCP this near the vertical of the place: no carry, m
  double open_ramp_s = 0.5;         // gripper_closing -> 0
  double open_wait_s = 0.3;         // after the ramp, before the rise
  double settle_position_tol_rad = 2e-3;
  double settle_velocity_tol_rad_s = 0.02;
  double settle_timeout_s = 3.0;    // proceed anyway after this
  double max_ik_step_rad = 0.5;     // larger joint jump between line samples = failure
  JointTrajectoryOptions carry;
  CartesianLineOptions line;
  geometry::IkOptions ik;
};

class PutBackExecutor {
 public:
  PutBackExecutor(const geometry::RobotModel& model, PutBackOptions options = {});

  // Plans and starts from `q_target` (the joint target commanded now) with the gripper at
  // `closing` (0 open .. 1 closed). On a planning failure the executor is Done() at once.
  void Start(const io::Grasp& taken, const io::Observation& obs, const io::JointVector& q_target, double closing);
  io::ArmCommand Tick(const io::Observation& obs);

  bool Done() const { return stage_ == Stage::kDone || stage_ == Stage::kFailed; }
  const std::string& failure_reason() const { return failure_reason_; }
  // "idle", "settle_carry", "carry", "settle_lower", "lower", "settle_open", "open", "open_wait",
  // "rise", "done", or "failed: <reason>".
  std::string Phase() const;

 private:
  enum class Stage { kIdle, kSettleCarry, kCarry, kSettleLower, kLower, kSettleOpen, kOpen, kOpenWait, kRise, kDone, kFailed };
  bool Settled(const io::Observation& obs) const;
  void Enter(Stage stage, double time_s);
  void Fail(const std::string& reason);
  bool FollowLine(const CartesianLine& line, double t_s, const char* what);
  io::ArmCommand Command() const;

  const geometry::RobotModel& model_;
  PutBackOptions options_;
  Stage stage_ = Stage::kIdle;
  double stage_start_s_ = 0.0;
  io::JointVector q_cmd_{};  // joint target commanded now, rad
  double closing_ = 0.0;     // gripper command now
  double closing_from_ = 0.0;
  Eigen::Isometry3d X_B_place_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_B_above_ = Eigen::Isometry3d::Identity();
  JointTrajectory carry_;
  CartesianLine lower_;
  CartesianLine rise_;
  std::string failure_reason_;
};

}  // namespace irl::agent
