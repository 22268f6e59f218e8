// The scripted-grasp agent of the smoke scenarios: it executes the grasp the scenario gives
// (io::Instruction); the interactive agent of DESIGN.md §4 is agent/cognition/irl_agent.h. It knows
// only what a real robot would: its URDF, its camera geometry and what it senses
// (io::Observation) and hears (io::Heard).
//
// Behaviour: move to the observation pose; wait for an Instruction with a grasp (queued
// if it arrives earlier); say "OK, I pick up the <object>."; run the GraspExecutor; report
// the GraspReport; say "I have it." or "I could not grasp it."; done, holding the pose.
// Frames: B = robot base (metres, radians).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "agent/motion/grasp_executor.h"
#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "agent/motion/trajectory.h"
#include "sim/io/types.h"

namespace irl::agent {

struct AgentConfig {
  std::string urdf_path;                           // the agent's URDF (assets/robot/ur10e.urdf)
  double table_z_B = 0.0;                          // table-top height in B, m
  Eigen::Vector3d workspace_centre_B{0.75, 0, 0};  // looked at from above; z ignored
  double observation_camera_height_m = 0.55;       // camera centre above the table
  std::uint64_t seed = 0;                          // seeds IK perturbations
};

// Nominal IK seed of the observation pose: elbow up, wrist down.
inline constexpr io::JointVector kObservationSeed = {0.0, -1.9, 1.9, -1.5708, -1.5708, 0.0};

// The wrist camera's pose X_BC at the observation pose: optical axis (+z_C) along -z_B,
// centre observation_camera_height_m above the table over the workspace centre, image x
// axis (+x_C) along -y_B, hence image down (+y_C) along -x_B (towards the robot base):
// the top of the image looks away from the robot.
Eigen::Isometry3d ObservationCameraPose(const AgentConfig& config);

// Joint configuration realising ObservationCameraPose (deterministic IK from
// kObservationSeed). Throws std::runtime_error if it is unreachable.
io::JointVector ObservationPose(const geometry::RobotModel& model, const AgentConfig& config);

class Agent {
 public:
  explicit Agent(const AgentConfig& config);

  io::AgentOutput Tick(const io::Observation& obs, const io::Heard& heard);

  const geometry::RobotModel& model() const { return *model_; }
  const io::JointVector& observation_pose() const { return q_observation_; }

 private:
  enum class Stage { kStart, kToObservation, kWaitInstruction, kGrasping, kDone };

  std::string PhaseName() const;
  io::Speech Say(const std::string& text, double time_s) const;

  AgentConfig config_;
  std::unique_ptr<geometry::RobotModel> model_;  // stable address: the executor keeps a reference
  io::JointVector q_observation_{};
  std::unique_ptr<GraspExecutor> executor_;
  Stage stage_ = Stage::kStart;
  double stage_start_s_ = 0.0;
  JointTrajectory to_observation_;
  io::ArmCommand command_;             // held when idle
  std::deque<io::Instruction> queue_;  // instructions with a grasp, not yet executed
  std::optional<io::Instruction> current_;
};

}  // namespace irl::agent
