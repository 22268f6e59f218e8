// The agent's URDF kinematics must be the simulator's: flange pose from urdfdom + Eigen equals
// MuJoCo's flange site at 100 seeded random configurations (1e-6 m, 1e-6 rad).
#include <gtest/gtest.h>

#include <random>

#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "sim/ground_truth.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

TEST(KinematicsParity, UrdfFlangeMatchesMujocoSiteAt100Configurations) {
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  auto world = World::Create(spec);
  SimState state(*world);
  const agent::geometry::RobotModel robot(irl::test_support::AssetsDir() + "/robot/ur10e.urdf");
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const io::JointVector lo = robot.LowerLimits(), hi = robot.UpperLimits();
  double worst_p = 0.0, worst_r = 0.0;
  for (int i = 0; i < 100; ++i) {
    io::JointVector q;
    for (int j = 0; j < io::kArmDof; ++j) {
      // Cover the full range of every joint.
      q[j] = 0.5 * (lo[j] + hi[j]) + 0.5 * (hi[j] - lo[j]) * u(rng);
      state.data()->qpos[world->arm_qpos_adr()[j]] = q[j];
    }
    RefreshKinematics(*world, state);
    const Eigen::Isometry3d X_WB = BaseInWorld(*world, state);
    const Eigen::Isometry3d X_BF_sim = X_WB.inverse() * SitePose(*world, state, world->flange_site());
    const Eigen::Isometry3d X_BF_agent = agent::geometry::ForwardKinematics(robot, q, agent::geometry::Frame::kFlange);
    const double dp = (X_BF_sim.translation() - X_BF_agent.translation()).norm();
    const double dr = Eigen::AngleAxisd(X_BF_sim.linear().transpose() * X_BF_agent.linear()).angle();
    worst_p = std::max(worst_p, dp);
    worst_r = std::max(worst_r, dr);
    ASSERT_LT(dp, 1e-6) << "configuration " << i;
    ASSERT_LT(dr, 1e-6) << "configuration " << i;
  }
  RecordProperty("worst_position_error_m", std::to_string(worst_p));
  RecordProperty("worst_rotation_error_rad", std::to_string(worst_r));
}

TEST(KinematicsParity, TcpAndCameraFramesMatchTheModel) {
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  auto world = World::Create(spec);
  SimState state(*world);
  const agent::geometry::RobotModel robot(irl::test_support::AssetsDir() + "/robot/ur10e.urdf");
  const io::JointVector q{0.3, -1.7, 1.6, -1.4, -1.57, 0.4};
  for (int j = 0; j < io::kArmDof; ++j) state.data()->qpos[world->arm_qpos_adr()[j]] = q[j];
  RefreshKinematics(*world, state);
  const Eigen::Isometry3d X_BW = BaseInWorld(*world, state).inverse();
  const Eigen::Isometry3d tcp_sim = X_BW * SitePose(*world, state, world->tcp_site());
  const Eigen::Isometry3d tcp_agent = agent::geometry::ForwardKinematics(robot, q, agent::geometry::Frame::kTcp);
  EXPECT_LT((tcp_sim.translation() - tcp_agent.translation()).norm(), 1e-9);
  // MuJoCo cameras look along -z with +y up; the optical frame is that rotated by pi about x.
  Eigen::Isometry3d cam_sim = X_BW * CameraPose(*world, state, world->wrist_camera());
  cam_sim.linear() = cam_sim.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Isometry3d cam_agent = agent::geometry::ForwardKinematics(robot, q, agent::geometry::Frame::kWristCamera);
  EXPECT_LT((cam_sim.translation() - cam_agent.translation()).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(cam_sim.linear().transpose() * cam_agent.linear()).angle(), 1e-9);
}

}  // namespace
}  // namespace irl::sim
