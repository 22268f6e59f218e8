// Scripted top-down grasp, driven by simulated time (io::Observation::time_s).
//
//   settle -> approach (joint trajectory to the pregrasp, gripper open)
//   settle -> descend (TCP straight line down to the grasp)
//   settle -> close (gripper_closing ramps 0 -> 1) -> close_wait
//   settle -> lift (TCP straight line up) -> hold -> done (judged from the gripper width)
//
// Any IK failure ends in "failed" with a report whose sensed_success is false.
// Frames: B = robot base; TCP pose X_BT; grasp g = (x, y, z, theta) in B (metres, rad):
// tool z = -z_B (down), tool x = (cos theta, sin theta, 0) = jaw-closing direction,
// tool y = z x x. theta and theta + pi grip the same way; the executor uses the one that
// turns wrist_3 least from where it starts.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "agent/motion/trajectory.h"
#include "sim/io/types.h"

namespace irl::agent {

struct GraspExecutorOptions {
  double table_z_B = 0.0;                // table-top height in B, m
  double min_tcp_above_table_m = 0.013;  // fingers reach 10 mm below the TCP
  double pregrasp_height_m = 0.12;       // pregrasp TCP height above the grasp
  double lift_height_m = 0.05;
  double close_ramp_s = 0.6;  // gripper_closing 0 -> 1
  double close_wait_s = 0.4;
  double hold_wait_s = 0.5;                 // after the lift, before judging
  double success_min_width_m = 0.002;       // width above this = something between the pads
  double settle_position_tol_rad = 2e-3;    // |q - q_cmd| per joint
  double settle_velocity_tol_rad_s = 0.02;  // |qdot| per joint
  double settle_timeout_s = 3.0;            // proceed anyway after this
  double max_ik_step_rad = 0.5;             // larger joint jump between line samples = failure
  JointTrajectoryOptions approach;          // velocity_scale 0.5 of the URDF limits
  CartesianLineOptions line;                // 0.05 m/s peak TCP speed
  geometry::IkOptions ik;
};

// The tool orientation R_BT of a top-down grasp with jaw-closing direction angle theta.
Eigen::Matrix3d TopDownToolRotation(double theta_rad);
// X_BT of grasp g (no clamping).
Eigen::Isometry3d GraspToolPose(const io::Grasp& grasp);

class GraspExecutor {
 public:
  GraspExecutor(const geometry::RobotModel& model, GraspExecutorOptions options = {});

  // Plans and starts a grasp from the current state. `current_target` is the joint
  // target being commanded now (defaults to the measured joints); the executor holds it
  // until the arm has settled. On a planning failure the executor is Done() at once.
  void Start(const io::Grasp& grasp, const io::Observation& obs,
             const std::optional<io::JointVector>& current_target = std::nullopt);

  // Advances with the observation of this tick; returns the full command to apply.
  io::ArmCommand Tick(const io::Observation& obs);

  bool Active() const;  // started and not done
  bool Done() const;    // finished (success or failure)
  std::optional<io::GraspReport> Report() const { return report_; }
  // "idle", "settle_approach", "approach", ..., "done", or "failed: <reason>".
  std::string Phase() const;
  const std::string& failure_reason() const { return failure_reason_; }
  // The grasp as executed: z clamped above the table, theta of the chosen jaw direction.
  const io::Grasp& executed_grasp() const { return grasp_; }
  io::ArmCommand HoldCommand() const;

 private:
  enum class Stage {
    kIdle,
    kSettleApproach,
    kApproach,
    kSettleDescend,
    kDescend,
    kSettleClose,
    kClose,
    kCloseWait,
    kSettleLift,
    kLift,
    kHold,
    kDone,
    kFailed
  };

  bool Plan(const io::JointVector& q_start);
  bool Settled(const io::Observation& obs) const;
  void Enter(Stage stage, double time_s);
  void Fail(const std::string& reason, const io::Observation& obs);
  // Follows `line` at time t; false (and failed) if IK fails.
  bool FollowLine(const CartesianLine& line, double t_s, const io::Observation& obs,
                  const char* what);

  const geometry::RobotModel& model_;
  GraspExecutorOptions options_;
  Stage stage_ = Stage::kIdle;
  double stage_start_s_ = 0.0;
  io::Grasp grasp_;
  io::JointVector q_cmd_{};  // joint target commanded now, rad
  double closing_ = 0.0;     // gripper command now, 0 open .. 1 closed
  // Plan, computed in Start().
  Eigen::Isometry3d X_B_pregrasp_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_B_grasp_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_B_lift_ = Eigen::Isometry3d::Identity();
  io::JointVector q_pregrasp_{};
  JointTrajectory approach_;
  CartesianLine descend_;
  CartesianLine lift_;
  std::optional<io::GraspReport> report_;
  std::string failure_reason_;
};

}  // namespace irl::agent
