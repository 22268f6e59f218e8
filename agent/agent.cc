#include "agent/agent.h"

#include <stdexcept>
#include <utility>

#include "sim/io/seed.h"

namespace irl::agent {

Eigen::Isometry3d ObservationCameraPose(const AgentConfig& config) {
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);  // image x: -y_B
  R.col(2) = Eigen::Vector3d(0.0, 0.0, -1.0);  // optical axis: down
  R.col(1) = R.col(2).cross(R.col(0));         // image y: -x_B
  X_BC.linear() = R;
  X_BC.translation() = Eigen::Vector3d(config.workspace_centre_B.x(), config.workspace_centre_B.y(),
                                       config.table_z_B + config.observation_camera_height_m);
  return X_BC;
}

io::JointVector ObservationPose(const geometry::RobotModel& model, const AgentConfig& config) {
  geometry::IkOptions options;
  options.seed = io::StreamSeed(config.seed, "agent.ik.observation_pose");
  const geometry::IkResult ik =
      geometry::SolveIk(model, ObservationCameraPose(config), geometry::Frame::kWristCamera, kObservationSeed, options);
  if (!ik.converged) {
    throw std::runtime_error("observation pose unreachable for robot model '" + model.source() +
                             "'");
  }
  return ik.q;
}

Agent::Agent(const AgentConfig& config)
    : config_(config), model_(std::make_unique<geometry::RobotModel>(config.urdf_path)) {
  q_observation_ = ObservationPose(*model_, config_);
  GraspExecutorOptions options;
  options.table_z_B = config_.table_z_B;
  options.ik.seed = io::StreamSeed(config_.seed, "agent.ik.grasp");
  executor_ = std::make_unique<GraspExecutor>(*model_, options);
}

io::Speech Agent::Say(const std::string& text, double time_s) const {
  io::Speech speech;
  speech.speaker = "robot";
  speech.text = text;
  speech.confidence = 1.0;
  speech.time_s = time_s;
  return speech;
}

std::string Agent::PhaseName() const {
  switch (stage_) {
    case Stage::kStart:
      return "start";
    case Stage::kToObservation:
      return "to_observation_pose";
    case Stage::kWaitInstruction:
      return "wait_instruction";
    case Stage::kGrasping:
      return "grasp:" + executor_->Phase();
    case Stage::kDone:
      return "done";
  }
  return "unknown";
}

io::AgentOutput Agent::Tick(const io::Observation& obs, const io::Heard& heard) {
  io::AgentOutput out;
  const double now = obs.time_s;
  for (const io::Instruction& instruction : heard.instructions) {
    if (instruction.has_grasp) queue_.push_back(instruction);
  }

  if (stage_ == Stage::kStart) {
    // From wherever the arm is (possibly already at the observation pose).
    command_.position = model_->Clamp(obs.joints.position);
    command_.gripper_closing = 0.0;
    to_observation_ = JointTrajectory(command_.position, q_observation_, model_->VelocityLimits(),
                                      JointTrajectoryOptions());
    stage_ = Stage::kToObservation;
    stage_start_s_ = now;
  }
  if (stage_ == Stage::kToObservation) {
    const double t = now - stage_start_s_;
    command_.position = to_observation_.Sample(t).position;
    if (t >= to_observation_.duration_s()) {
      stage_ = Stage::kWaitInstruction;
      stage_start_s_ = now;
    }
  }
  if (stage_ == Stage::kWaitInstruction && !queue_.empty()) {
    current_ = queue_.front();
    queue_.pop_front();
    const std::string object = current_->object.empty() ? "object" : current_->object;
    out.speech.push_back(Say("OK, I pick up the " + object + ".", now));
    executor_->Start(current_->grasp, obs, command_.position);
    stage_ = Stage::kGrasping;
    stage_start_s_ = now;
  }
  if (stage_ == Stage::kGrasping) {
    command_ = executor_->Tick(obs);
    if (executor_->Done()) {
      const std::optional<io::GraspReport> report = executor_->Report();
      const bool held = report && report->sensed_success;
      if (report) out.grasp_reports.push_back(*report);
      out.speech.push_back(Say(held ? "I have it." : "I could not grasp it.", now));
      stage_ = Stage::kDone;
      stage_start_s_ = now;
      out.phase = "grasp:" + executor_->Phase();  // the finishing phase, on this tick
    }
  }
  out.command = command_;
  out.done = stage_ == Stage::kDone;
  if (out.phase.empty()) out.phase = PhaseName();
  return out;
}

}  // namespace irl::agent
