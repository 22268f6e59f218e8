#include "agent/motion/put_back_executor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "agent/agent.h"
#include "agent/motion/grasp_executor.h"
#include "tests/agent/fake_plant.h"
#include "tests/support/build_paths.h"

namespace irl::agent {
namespace {

const std::string kUrdfPath = std::string(irl::test_support::AssetsDir()) + "/robot/ur10e.urdf";

class PutBackExecutorTest : public ::testing::Test {
 protected:
  PutBackExecutorTest() : model_(kUrdfPath) {
    AgentConfig config;
    config.urdf_path = kUrdfPath;
    q_obs_ = ObservationPose(model_, config);
  }
  Eigen::Isometry3d Tcp(const io::JointVector& q) const {
    return geometry::ForwardKinematics(model_, q, geometry::Frame::kTcp);
  }
  // The joints of a grasp taken at `g`, then carried `carry_B` away (gripper closed).
  io::JointVector Carried(const io::Grasp& g, const Eigen::Vector3d& carry_B) const {
    Eigen::Isometry3d X = GraspToolPose(g);
    X.translation() += carry_B;
    const geometry::IkResult ik = geometry::SolveIk(model_, X, geometry::Frame::kTcp, q_obs_);
    EXPECT_TRUE(ik.converged);
    return ik.q;
  }
  geometry::RobotModel model_;
  io::JointVector q_obs_{};
};

struct PutBackRun {
  double release_tcp_z = -1.0;          // TCP height when the gripper first opens, m
  Eigen::Isometry3d X_release = Eigen::Isometry3d::Identity();
  double min_tcp_z = 1e9;
  double max_command_jump = 0.0;
  bool opened_above_place = false;       // the gripper opened with the TCP off the place
  std::set<std::string> phases;
  double duration_s = 0.0;
};

PutBackRun RunToDone(const geometry::RobotModel& model, PutBackExecutor& executor, fake::FakePlant& plant,
              const Eigen::Vector3d& place_B) {
  PutBackRun r;
  io::JointVector previous = plant.observation().joints.position;
  while (!executor.Done() && plant.observation().time_s < 120.0) {
    const io::ArmCommand cmd = executor.Tick(plant.observation());
    r.phases.insert(executor.Phase());
    EXPECT_TRUE(model.WithinLimits(cmd.position));
    const Eigen::Isometry3d X = geometry::ForwardKinematics(model, cmd.position, geometry::Frame::kTcp);
    r.min_tcp_z = std::min(r.min_tcp_z, X.translation().z());
    if (cmd.gripper_closing < 1.0 && r.release_tcp_z < 0) {
      r.release_tcp_z = X.translation().z();
      r.X_release = X;
      r.opened_above_place = (X.translation() - place_B).norm() > 1e-4;
    }
    r.max_command_jump = std::max(r.max_command_jump, geometry::MaxJointDistance(cmd.position, previous));
    previous = cmd.position;
    plant.Apply(cmd);
  }
  r.duration_s = plant.observation().time_s;
  return r;
}

TEST_F(PutBackExecutorTest, CarriedAwayItComesBackDownWhereItWasTakenTurnedAsTaken) {
  const io::Grasp taken{0.78, -0.09, 0.013, -1.18};
  const io::JointVector q = Carried(taken, Eigen::Vector3d(-0.05, 0.10, 0.15));
  fake::FakePlant plant(q, 0.027);
  PutBackExecutor executor(model_);
  executor.Start(taken, plant.observation(), q, 1.0);
  const Eigen::Vector3d place(0.78, -0.09, 0.013 + 0.003);
  const PutBackRun r = RunToDone(model_, executor, plant, place);
  ASSERT_EQ(executor.Phase(), "done");
  for (const char* phase : {"carry", "lower", "open", "open_wait", "rise"}) EXPECT_TRUE(r.phases.count(phase)) << phase;
  EXPECT_GT(r.duration_s, 5.0);  // a line down of 0.12 m and one up at 0.05 m/s at most
  EXPECT_FALSE(r.opened_above_place);
  EXPECT_NEAR(r.release_tcp_z, place.z(), 1e-6);
  EXPECT_NEAR(r.min_tcp_z, place.z(), 1e-6);  // never lower than the place
  // Jaw along theta itself, not theta + pi: the object comes down as it lay.
  EXPECT_GT(r.X_release.linear().col(0).dot(Eigen::Vector3d(std::cos(-1.18), std::sin(-1.18), 0)), 1.0 - 1e-6);
  // Released, then 0.12 m up over the place; the gripper open.
  const io::ArmCommand end = executor.Tick(plant.observation());
  EXPECT_EQ(end.gripper_closing, 0.0);
  EXPECT_LT((Tcp(end.position).translation() - (place + Eigen::Vector3d(0, 0, 0.12))).norm(), 1e-6);
  EXPECT_LT(r.max_command_jump, 0.05);
}

TEST_F(PutBackExecutorTest, StoppedInTheLiftItGoesStraightDown) {
  const io::Grasp taken{0.80, 0.05, 0.03, 0.4};
  const io::JointVector q = Carried(taken, Eigen::Vector3d(0, 0, 0.03));
  fake::FakePlant plant(q, 0.03);
  PutBackExecutor executor(model_);
  executor.Start(taken, plant.observation(), q, 1.0);
  bool carried = false;
  double max_xy_off = 0.0;
  const Eigen::Vector3d place(0.80, 0.05, 0.033);
  while (!executor.Done() && plant.observation().time_s < 60.0) {
    const io::ArmCommand cmd = executor.Tick(plant.observation());
    carried = carried || executor.Phase() == "carry";
    max_xy_off = std::max(max_xy_off, (Tcp(cmd.position).translation() - place).head<2>().norm());
    plant.Apply(cmd);
  }
  ASSERT_EQ(executor.Phase(), "done");
  EXPECT_FALSE(carried);
  EXPECT_LT(max_xy_off, 1e-3);
}

TEST_F(PutBackExecutorTest, UnreachablePlaceFailsAtOnceHoldingWhereItIs) {
  PutBackExecutor executor(model_);
  fake::FakePlant plant(q_obs_, 0.03);
  executor.Start(io::Grasp{2.5, 0.0, 0.05, 0.0}, plant.observation(), q_obs_, 1.0);
  EXPECT_TRUE(executor.Done());
  EXPECT_NE(executor.Phase().find("failed"), std::string::npos);
  const io::ArmCommand cmd = executor.Tick(plant.observation());
  EXPECT_LT(geometry::MaxJointDistance(cmd.position, q_obs_), 1e-12);
  EXPECT_EQ(cmd.gripper_closing, 1.0);  // still holding
}

}  // namespace
}  // namespace irl::agent
