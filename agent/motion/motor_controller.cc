#include "agent/motion/motor_controller.h"

#include <algorithm>
#include <cmath>

#include "agent/geometry/kinematics.h"
#include "agent/motion/arm_tracking.h"

namespace irl::agent {
namespace {

// The put-back moves as the grasp does (its carry as the grasp's approach, its lines as the
// grasp's), over the place at the grasp's pregrasp height.
PutBackOptions PutBackLike(const GraspExecutorOptions& g) {
  PutBackOptions o;
  o.above_m = g.pregrasp_height_m;
  o.settle_position_tol_rad = g.settle_position_tol_rad;
  o.settle_velocity_tol_rad_s = g.settle_velocity_tol_rad_s;
  o.settle_timeout_s = g.settle_timeout_s;
  o.max_ik_step_rad = g.max_ik_step_rad;
  o.carry = g.approach;
  o.line = g.line;
  o.ik = g.ik;
  return o;
}

}  // namespace

MotorController::MotorController(const geometry::RobotModel& model, GraspExecutorOptions grasp_options,
                                 MotorOptions options)
    : model_(model), options_(options), grasp_(model, grasp_options), put_back_(model, PutBackLike(grasp_options)) {}

void MotorController::Hold(const io::Observation& obs) {
  command_.position = model_.Clamp(obs.joints.position);
  command_.gripper_closing = 0.0;
  program_ = Program::kIdle;
  label_ = "idle";
  braking_ = false;
}

void MotorController::MoveJoints(const io::JointVector& q_target, const io::Observation& obs,
                                 const std::string& label) {
  trajectory_ = JointTrajectory(command_.position, model_.Clamp(q_target), model_.VelocityLimits(),
                                options_.joint_move);
  program_ = Program::kJoints;
  braking_ = false;
  label_ = label;
  start_s_ = obs.time_s;
  failed_ = false;
  failure_.clear();
}

bool MotorController::MoveTcp(const Eigen::Isometry3d& X_BT, const io::Observation& obs,
                              const std::string& label) {
  const geometry::IkResult ik = geometry::SolveIk(model_, X_BT, geometry::Frame::kTcp, command_.position, options_.ik);
  if (!ik.converged) {
    failed_ = true;
    failure_ = label + ": the target pose is out of reach";
    return false;
  }
  MoveJoints(ik.q, obs, label);
  return true;
}

void MotorController::Grasp(const io::Grasp& grasp, const io::Observation& obs) {
  grasp_report_.reset();
  failed_ = false;
  failure_.clear();
  grasp_.Start(grasp, obs, command_.position);
  program_ = Program::kGrasp;
  braking_ = false;
  label_ = "grasp";
  start_s_ = obs.time_s;
}

void MotorController::Gripper(double closing, const io::Observation& obs) {
  gripper_from_ = command_.gripper_closing;
  gripper_to_ = std::clamp(closing, 0.0, 1.0);
  program_ = Program::kGripper;
  braking_ = false;
  label_ = closing > 0.5 ? "close_gripper" : "open_gripper";
  start_s_ = obs.time_s;
  failed_ = false;
  failure_.clear();
}

void MotorController::PutBack(const io::Observation& obs) {
  failed_ = false;
  failure_.clear();
  put_back_.Start(grasp_.executed_grasp(), obs, command_.position, command_.gripper_closing);
  program_ = Program::kPutBack;
  braking_ = false;
  label_ = "put_back";
  start_s_ = obs.time_s;
}

void MotorController::Stop(const io::Observation& obs) {
  program_ = Program::kIdle;
  label_ = "stopped";
  grasp_report_.reset();
  Brake(obs);  // the target of the program under way is dropped at once
}

void MotorController::Brake(const io::Observation& obs) {
  double fastest = 0.0;
  for (double v : obs.joints.velocity) fastest = std::max(fastest, std::abs(v));
  command_.position = model_.Clamp(obs.joints.position);
  braking_ = fastest >= options_.brake_rest_rad_s;
}

bool MotorController::Settled(const io::Observation& obs) const {
  return ArmSettled(obs, command_.position, options_.settle_position_tol_rad, options_.settle_velocity_tol_rad_s);
}

io::ArmCommand MotorController::Tick(const io::Observation& obs) {
  const double t = obs.time_s - start_s_;
  switch (program_) {
    case Program::kIdle:
      if (braking_) Brake(obs);
      break;
    case Program::kJoints:
      command_.position = trajectory_.Sample(t).position;
      if (t >= trajectory_.duration_s() &&
          (Settled(obs) || t >= trajectory_.duration_s() + options_.settle_timeout_s)) {
        program_ = Program::kIdle;
      }
      break;
    case Program::kGrasp:
      command_ = grasp_.Tick(obs);
      if (grasp_.Done()) {
        grasp_report_ = grasp_.Report();
        if (!grasp_report_ || !grasp_.failure_reason().empty()) {
          failed_ = !grasp_.failure_reason().empty();
          failure_ = grasp_.failure_reason();
        }
        program_ = Program::kIdle;
      }
      break;
    case Program::kPutBack:
      command_ = put_back_.Tick(obs);
      if (put_back_.Done()) {
        failed_ = !put_back_.failure_reason().empty();
        failure_ = put_back_.failure_reason();
        program_ = Program::kIdle;
      }
      break;
    case Program::kGripper: {
      const double a = options_.gripper_ramp_s > 0 ? std::min(1.0, t / options_.gripper_ramp_s) : 1.0;
      command_.gripper_closing = gripper_from_ + (gripper_to_ - gripper_from_) * a;
      if (t >= options_.gripper_ramp_s + options_.gripper_wait_s) program_ = Program::kIdle;
      break;
    }
  }
  return command_;
}

std::string MotorController::Phase() const {
  if (program_ == Program::kGrasp) return "grasp:" + grasp_.Phase();
  if (program_ == Program::kPutBack) return "put_back:" + put_back_.Phase();
  return program_ == Program::kIdle ? "idle" : label_;
}

Eigen::Isometry3d MotorController::CommandedTcp() const {
  return geometry::ForwardKinematics(model_, command_.position, geometry::Frame::kTcp);
}

}  // namespace irl::agent
