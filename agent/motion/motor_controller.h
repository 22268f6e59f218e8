// The agent's motor programs, one at a time, driven by simulated time: a joint move
// (minimum-jerk trajectory, then wait until the arm has settled), a TCP move (damped
// least-squares IK for the target pose, then a joint move), the top-down grasp
// (GraspExecutor), the put-back of what a grasp took (PutBackExecutor) and a gripper ramp. Between programs the last command is held.
// Frames: B = robot base; X_BT = tool-centre-point pose (metres, radians).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "agent/motion/grasp_executor.h"
#include "agent/motion/put_back_executor.h"
#include "agent/geometry/robot_model.h"
#include "agent/motion/trajectory.h"
#include "sim/io/types.h"

namespace irl::agent {

struct MotorOptions {
  JointTrajectoryOptions joint_move;     // free-space moves
  double settle_position_tol_rad = 3e-3;
  double settle_velocity_tol_rad_s = 0.03;
  double settle_timeout_s = 2.0;         // a move is done after this even if not settled
  double gripper_ramp_s = 0.5;           // open / close ramps
  double gripper_wait_s = 0.3;           // after a ramp
  geometry::IkOptions ik;
  // The brake after Stop: on every tick until every joint is slower than this, the held target is
  // re-latched at the measured joints.
  double brake_rest_rad_s = 0.005;
};

class MotorController {
 public:
  MotorController(const geometry::RobotModel& model, GraspExecutorOptions grasp_options, MotorOptions options = {});

  // Holds the measured joints with the gripper open (call once, on the first tick).
  void Hold(const io::Observation& obs);
  void MoveJoints(const io::JointVector& q_target, const io::Observation& obs, const std::string& label);
  // False (nothing started) if the IK does not converge within the joint limits.
  bool MoveTcp(const Eigen::Isometry3d& X_BT, const io::Observation& obs, const std::string& label);
  void Grasp(const io::Grasp& grasp, const io::Observation& obs);
  void Gripper(double closing, const io::Observation& obs);  // 0 open .. 1 closed
  // Puts the object in the gripper back where the last grasp took it (its executed pose), opens
  // and rises (PutBackExecutor). failed() after it if the place was out of reach.
  void PutBack(const io::Observation& obs);
  // The last grasp started, as executed (z clamped, theta as turned), kept after Stop.
  const io::Grasp& last_grasp() const { return grasp_.executed_grasp(); }
  // Ends the program under way at once (no report; the gripper keeps its command) and brakes:
  // the held target is the measured joints, re-latched on every tick while any joint is faster
  // than MotorOptions::brake_rest_rad_s, then held. The position servos thus act as dampers,
  // braking at up to their torque limits, and the arm comes to rest where it stopped, without
  // being pulled back to where "stop" was heard. Busy() is false at once; a new program ends
  // the brake.
  void Stop(const io::Observation& obs);
  bool Braking() const { return braking_; }

  io::ArmCommand Tick(const io::Observation& obs);
  bool Busy() const { return program_ != Program::kIdle; }
  // The last finished program failed (IK, grasp planning).
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }
  // The report of the last finished grasp; reset when a grasp starts.
  const std::optional<io::GraspReport>& grasp_report() const { return grasp_report_; }
  std::string Phase() const;
  const io::ArmCommand& command() const { return command_; }
  // The TCP pose at the joint target now commanded.
  Eigen::Isometry3d CommandedTcp() const;

 private:
  enum class Program { kIdle, kJoints, kGrasp, kGripper, kPutBack };
  bool Settled(const io::Observation& obs) const;
  void Brake(const io::Observation& obs);  // one tick of the brake (Stop)

  const geometry::RobotModel& model_;
  MotorOptions options_;
  GraspExecutor grasp_;
  PutBackExecutor put_back_;
  Program program_ = Program::kIdle;
  std::string label_ = "idle";
  double start_s_ = 0.0;
  JointTrajectory trajectory_;
  double gripper_from_ = 0.0, gripper_to_ = 0.0;
  io::ArmCommand command_;
  bool braking_ = false;
  bool failed_ = false;
  std::string failure_;
  std::optional<io::GraspReport> grasp_report_;
};

}  // namespace irl::agent
