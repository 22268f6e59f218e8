#include "agent/agent.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/agent/fake_plant.h"
#include "tests/support/build_paths.h"

namespace irl::agent {
namespace {

const std::string kUrdfPath = std::string(irl::test_support::AssetsDir()) + "/robot/ur10e.urdf";

AgentConfig TestConfig() {
  AgentConfig config;
  config.urdf_path = kUrdfPath;
  return config;
}

TEST(ObservationPoseTest, CameraLooksStraightDownAtTheRightHeight) {
  const geometry::RobotModel model(kUrdfPath);
  AgentConfig config = TestConfig();
  for (double height : {0.55, 0.45, 0.7}) {
    config.observation_camera_height_m = height;
    config.table_z_B = 0.02;
    const io::JointVector q = ObservationPose(model, config);
    const Eigen::Isometry3d X_BC = geometry::ForwardKinematics(model, q, geometry::Frame::kWristCamera);
    EXPECT_TRUE(X_BC.translation().isApprox(Eigen::Vector3d(0.75, 0.0, 0.02 + height), 1e-9))
        << X_BC.translation();
    EXPECT_TRUE(X_BC.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));
    EXPECT_TRUE(X_BC.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-9));
    EXPECT_TRUE(X_BC.linear().col(1).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-9));
    // Far from the limits.
    for (int i = 0; i < 6; ++i) {
      EXPECT_GT(q[i] - model.joints()[i].lower_rad, 1.0) << i;
      EXPECT_GT(model.joints()[i].upper_rad - q[i], 1.0) << i;
    }
  }
}

TEST(ObservationPoseTest, ElbowUpWristDownDeterministic) {
  const geometry::RobotModel model(kUrdfPath);
  const io::JointVector q = ObservationPose(model, TestConfig());
  const io::JointVector q2 = ObservationPose(model, TestConfig());
  for (int i = 0; i < 6; ++i) EXPECT_EQ(q[i], q2[i]);
  // Shoulder lifting (negative) with a positive elbow: the elbow is above the shoulder and
  // the wrist; the wrist points down (wrist_2 = -pi/2).
  EXPECT_LT(q[1], 0.0);
  EXPECT_GT(q[2], 0.0);
  EXPECT_NEAR(q[4], -M_PI / 2, 1e-6);
  // Elbow position: origin of the forearm link. Compare with DH: z_elbow = d1 - a2 sin(q2).
  const double z_elbow = 0.1807 + 0.6127 * std::sin(-q[1]);
  EXPECT_GT(z_elbow, 0.1807 + 0.3);
  const double z_wrist = geometry::ForwardKinematics(model, q, geometry::Frame::kFlange).translation().z();
  EXPECT_GT(z_elbow, z_wrist);
  EXPECT_LT(geometry::MaxJointDistance(q, kObservationSeed), 0.7);
}

struct EpisodeLog {
  std::vector<io::AgentOutput> outputs;
  std::vector<std::string> robot_speech;
  std::vector<io::GraspReport> reports;
  int done_tick = -1;
};

EpisodeLog RunEpisode(Agent& agent, fake::FakePlant& plant, int instruction_tick,
                      double max_time_s = 90.0) {
  EpisodeLog log;
  int tick = 0;
  while (plant.observation().time_s < max_time_s) {
    io::Heard heard;
    if (tick == instruction_tick) {
      io::Instruction instruction;
      instruction.verb = "pickup";
      instruction.object = "mug";
      instruction.has_grasp = true;
      instruction.grasp = io::Grasp{0.78, 0.04, 0.05, 0.7};
      heard.instructions.push_back(instruction);
    }
    const io::AgentOutput out = agent.Tick(plant.observation(), heard);
    EXPECT_FALSE(out.phase.empty());
    EXPECT_TRUE(agent.model().WithinLimits(out.command.position));
    for (double v : out.command.position) EXPECT_TRUE(std::isfinite(v));
    for (const io::Speech& s : out.speech) {
      EXPECT_EQ(s.speaker, "robot");
      log.robot_speech.push_back(s.text);
    }
    for (const io::GraspReport& r : out.grasp_reports) log.reports.push_back(r);
    if (out.done && log.done_tick < 0) log.done_tick = tick;
    log.outputs.push_back(out);
    plant.Apply(out.command);
    ++tick;
    if (log.done_tick >= 0 && tick > log.done_tick + 50) break;
  }
  return log;
}

TEST(AgentTest, GoesToTheObservationPoseThenPicksUp) {
  Agent agent(TestConfig());
  const io::JointVector home = {0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
  fake::FakePlant plant(home, 0.03);
  // The instruction arrives on the first tick, before the agent is at the observation pose.
  const EpisodeLog log = RunEpisode(agent, plant, 0);
  ASSERT_GE(log.done_tick, 0);
  EXPECT_EQ(log.outputs.front().phase, "to_observation_pose");
  ASSERT_EQ(log.reports.size(), 1u);
  EXPECT_TRUE(log.reports[0].sensed_success);
  ASSERT_EQ(log.robot_speech.size(), 2u);
  EXPECT_EQ(log.robot_speech[0], "OK, I pick up the mug.");
  EXPECT_EQ(log.robot_speech[1], "I have it.");
  // The report comes on the tick that first says done.
  EXPECT_EQ(log.outputs[log.done_tick].grasp_reports.size(), 1u);
  // It went through the observation pose before grasping (the queued instruction starts
  // the grasp as soon as it is there).
  bool visited = false;
  for (const io::AgentOutput& out : log.outputs) {
    if (geometry::MaxJointDistance(out.command.position, agent.observation_pose()) < 1e-12) visited = true;
    if (out.phase.rfind("grasp:", 0) == 0) break;
  }
  EXPECT_TRUE(visited);
  // After done it keeps holding the same command.
  const io::ArmCommand last = log.outputs.back().command;
  const io::ArmCommand before = log.outputs[log.done_tick].command;
  EXPECT_LT(geometry::MaxJointDistance(last.position, before.position), 1e-12);
  EXPECT_EQ(last.gripper_closing, 1.0);
  EXPECT_TRUE(log.outputs.back().done);
}

TEST(AgentTest, WorksWhenStartingAtTheObservationPoseAndReportsFailure) {
  Agent agent(TestConfig());
  fake::FakePlant plant(agent.observation_pose(), 0.0);  // nothing is grasped
  const EpisodeLog log = RunEpisode(agent, plant, 25);
  ASSERT_GE(log.done_tick, 0);
  ASSERT_EQ(log.reports.size(), 1u);
  EXPECT_FALSE(log.reports[0].sensed_success);
  ASSERT_EQ(log.robot_speech.size(), 2u);
  EXPECT_EQ(log.robot_speech[1], "I could not grasp it.");
  // Before the instruction it waits at the observation pose.
  EXPECT_EQ(log.outputs[10].phase, "wait_instruction");
  EXPECT_LT(geometry::MaxJointDistance(log.outputs[10].command.position, agent.observation_pose()), 1e-12);
  EXPECT_FALSE(log.outputs[10].done);
}

TEST(AgentTest, BadUrdfPathThrowsWithThePath) {
  AgentConfig config;
  config.urdf_path = "/no/such/robot.urdf";
  try {
    Agent agent(config);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/robot.urdf"), std::string::npos);
  }
}

}  // namespace
}  // namespace irl::agent
