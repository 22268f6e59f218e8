#include "agent/motion/grasp_executor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "agent/agent.h"
#include "tests/agent/fake_plant.h"
#include "tests/support/build_paths.h"

namespace irl::agent {
namespace {

const std::string kUrdfPath = std::string(irl::test_support::AssetsDir()) + "/robot/ur10e.urdf";

struct RunResult {
  std::set<std::string> phases;
  double min_tcp_z = 1e9;
  double max_command_jump = 0.0;
  Eigen::Isometry3d X_BT_lowest = Eigen::Isometry3d::Identity();
  int ticks = 0;
};

RunResult RunToDone(const geometry::RobotModel& model, GraspExecutor& executor, fake::FakePlant& plant,
                    double max_time_s = 120.0) {
  RunResult r;
  io::JointVector previous = plant.observation().joints.position;
  while (!executor.Done() && plant.observation().time_s < max_time_s) {
    const io::ArmCommand cmd = executor.Tick(plant.observation());
    r.phases.insert(executor.Phase());
    EXPECT_TRUE(model.WithinLimits(cmd.position));
    EXPECT_GE(cmd.gripper_closing, 0.0);
    EXPECT_LE(cmd.gripper_closing, 1.0);
    r.max_command_jump = std::max(r.max_command_jump, geometry::MaxJointDistance(cmd.position, previous));
    previous = cmd.position;
    plant.Apply(cmd);
    const Eigen::Isometry3d X = geometry::ForwardKinematics(model, cmd.position, geometry::Frame::kTcp);
    if (X.translation().z() < r.min_tcp_z) {
      r.min_tcp_z = X.translation().z();
      r.X_BT_lowest = X;
    }
    ++r.ticks;
  }
  return r;
}

class GraspExecutorTest : public ::testing::Test {
 protected:
  GraspExecutorTest() : model_(kUrdfPath) {
    AgentConfig config;
    config.urdf_path = kUrdfPath;
    q_obs_ = ObservationPose(model_, config);
  }
  geometry::RobotModel model_;
  io::JointVector q_obs_{};
};

TEST(TopDownToolRotationTest, AxesFollowTheConvention) {
  const Eigen::Matrix3d R = TopDownToolRotation(0.3);
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-15));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0), 1e-15));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-15));
}

TEST_F(GraspExecutorTest, SucceedsWhenSomethingIsBetweenThePads) {
  fake::FakePlant plant(q_obs_, 0.03);
  GraspExecutor executor(model_);
  const io::Grasp grasp{0.80, 0.05, 0.04, 0.4};
  executor.Start(grasp, plant.observation());
  EXPECT_TRUE(executor.Active());
  const RunResult r = RunToDone(model_, executor, plant);
  ASSERT_TRUE(executor.Done()) << executor.Phase();
  EXPECT_EQ(executor.Phase(), "done");
  for (const char* phase : {"approach", "descend", "close", "close_wait", "lift", "hold"}) {
    EXPECT_TRUE(r.phases.count(phase)) << phase;
  }
  const auto report = executor.Report();
  ASSERT_TRUE(report.has_value());
  EXPECT_TRUE(report->sensed_success);
  EXPECT_NEAR(report->sensed_width_m, 0.03, 1e-12);
  EXPECT_NEAR(report->time_s, plant.observation().time_s - 0.02, 1e-9);
  EXPECT_NEAR(report->grasp.x, 0.80, 1e-12);
  EXPECT_NEAR(report->grasp.z, 0.04, 1e-12);
  // The lowest TCP pose is the grasp: position and a top-down jaw along theta (or +pi).
  EXPECT_LT((r.X_BT_lowest.translation() - Eigen::Vector3d(0.80, 0.05, 0.04)).norm(), 1e-6);
  EXPECT_TRUE(r.X_BT_lowest.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-6));
  const Eigen::Vector3d jaw = r.X_BT_lowest.linear().col(0);
  EXPECT_NEAR(std::abs(jaw.dot(Eigen::Vector3d(std::cos(0.4), std::sin(0.4), 0))), 1.0, 1e-9);
  EXPECT_NEAR(std::remainder(report->grasp.theta - 0.4, M_PI), 0.0, 1e-12);
  // After the lift the TCP is 0.05 m above the grasp; the gripper is closed.
  const io::ArmCommand hold = executor.Tick(plant.observation());
  EXPECT_NEAR(geometry::ForwardKinematics(model_, hold.position, geometry::Frame::kTcp).translation().z(), 0.09, 1e-6);
  EXPECT_EQ(hold.gripper_closing, 1.0);
  // Smooth: no command jumps (approach at 0.5 of the velocity limits, 20 ms ticks).
  EXPECT_LT(r.max_command_jump, 0.05);
}

TEST_F(GraspExecutorTest, FailsWhenThePadsClose) {
  fake::FakePlant plant(q_obs_, 0.0);
  GraspExecutor executor(model_);
  executor.Start(io::Grasp{0.70, -0.10, 0.03, -1.0}, plant.observation());
  RunToDone(model_, executor, plant);
  ASSERT_TRUE(executor.Done());
  const auto report = executor.Report();
  ASSERT_TRUE(report.has_value());
  EXPECT_FALSE(report->sensed_success);
  EXPECT_NEAR(report->sensed_width_m, 0.0, 1e-12);
}

TEST_F(GraspExecutorTest, ChoosesTheJawDirectionThatTurnsTheWristLeast) {
  // theta and theta + pi are the same grasp; the wrist should turn by less than pi/2.
  for (double theta : {0.0, 1.0, 2.0, 3.0, -2.5, -1.2}) {
    fake::FakePlant plant(q_obs_, 0.03);
    GraspExecutor executor(model_);
    executor.Start(io::Grasp{0.75, 0.0, 0.05, theta}, plant.observation());
    double max_wrist_turn = 0.0;
    while (!executor.Done() && plant.observation().time_s < 60.0) {
      const io::ArmCommand cmd = executor.Tick(plant.observation());
      max_wrist_turn = std::max(max_wrist_turn, std::abs(cmd.position[5] - q_obs_[5]));
      plant.Apply(cmd);
    }
    ASSERT_TRUE(executor.Done());
    EXPECT_LE(max_wrist_turn, M_PI / 2 + 0.35) << "theta " << theta;  // + pan change
    EXPECT_NEAR(std::remainder(executor.executed_grasp().theta - theta, M_PI), 0.0, 1e-12);
  }
}

TEST_F(GraspExecutorTest, ClampsTheGraspAboveTheTable) {
  fake::FakePlant plant(q_obs_, 0.02);
  GraspExecutorOptions options;
  options.table_z_B = 0.01;
  GraspExecutor executor(model_, options);
  executor.Start(io::Grasp{0.75, 0.0, -0.05, 0.0}, plant.observation());
  const RunResult r = RunToDone(model_, executor, plant);
  ASSERT_TRUE(executor.Done());
  EXPECT_NEAR(executor.executed_grasp().z, 0.023, 1e-12);
  EXPECT_NEAR(r.min_tcp_z, 0.023, 1e-6);
  EXPECT_TRUE(executor.Report()->sensed_success);
}

TEST_F(GraspExecutorTest, UnreachableGraspFailsAtOnceWithAReason) {
  fake::FakePlant plant(q_obs_, 0.03);
  GraspExecutor executor(model_);
  executor.Start(io::Grasp{2.5, 0.0, 0.05, 0.0}, plant.observation());
  EXPECT_TRUE(executor.Done());
  EXPECT_FALSE(executor.Active());
  EXPECT_NE(executor.Phase().find("failed"), std::string::npos);
  EXPECT_NE(executor.failure_reason().find("ik_pregrasp"), std::string::npos);
  ASSERT_TRUE(executor.Report().has_value());
  EXPECT_FALSE(executor.Report()->sensed_success);
  // Still a valid command: hold where it is.
  const io::ArmCommand cmd = executor.Tick(plant.observation());
  EXPECT_LT(geometry::MaxJointDistance(cmd.position, q_obs_), 1e-12);
}

TEST_F(GraspExecutorTest, WaitsForSettlingButNeverHangs) {
  // A plant that never settles (joints stay 0.1 rad off): the executor moves on after
  // the 3 s timeouts and still finishes.
  GraspExecutor executor(model_);
  io::Observation obs;
  for (int i = 0; i < 6; ++i) obs.joints.position[i] = q_obs_[i] + 0.1;
  obs.joints.gripper_width_m = 0.085;
  executor.Start(io::Grasp{0.75, 0.0, 0.05, 0.0}, obs, q_obs_);
  int ticks = 0;
  while (!executor.Done() && ticks < 20000) {
    const io::ArmCommand cmd = executor.Tick(obs);
    for (int i = 0; i < 6; ++i) obs.joints.position[i] = cmd.position[i] + 0.1;
    obs.joints.gripper_width_m = 0.085 * (1.0 - cmd.gripper_closing);
    obs.time_s += 0.02;
    ++ticks;
    if (ticks == 10) {
      EXPECT_EQ(executor.Phase(), "settle_approach");
    }
  }
  ASSERT_TRUE(executor.Done());
  EXPECT_FALSE(executor.Report()->sensed_success);
  EXPECT_GT(obs.time_s, 4 * 3.0);  // four settle phases, each timed out
}

}  // namespace
}  // namespace irl::agent
