#include "agent/geometry/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "agent/geometry/robot_model.h"
#include "tests/support/build_paths.h"

namespace irl::agent::geometry {
namespace {

const std::string kUrdfPath = std::string(irl::test_support::AssetsDir()) + "/robot/ur10e.urdf";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

io::JointVector RandomConfig(std::mt19937_64& rng, const RobotModel& model) {
  io::JointVector q{};
  for (int i = 0; i < io::kArmDof; ++i) {
    // Inside the limits, at most one turn each way (the URDF allows +-2 pi).
    const double lo = std::max(model.joints()[i].lower_rad, -M_PI);
    const double hi = std::min(model.joints()[i].upper_rad, M_PI);
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

// Independent reference: UR10e standard DH (UR's published table). The DH base frame is
// the URDF's base_link_inertia (rotated pi about z from base_link); DH frame 6 = flange.
Eigen::Isometry3d DhFlange(const io::JointVector& q) {
  const double a[6] = {0.0, -0.6127, -0.57155, 0.0, 0.0, 0.0};
  const double d[6] = {0.1807, 0.0, 0.0, 0.17415, 0.11985, 0.11655};
  const double alpha[6] = {M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
  Eigen::Isometry3d X(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  for (int i = 0; i < 6; ++i) {
    X = X * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(a[i], 0.0, d[i]) *
        Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  return X;
}

class KinematicsTest : public ::testing::Test {
 protected:
  KinematicsTest() : model_(kUrdfPath) {}
  RobotModel model_;
};

TEST_F(KinematicsTest, LoadsTheUrdfChain) {
  const char* names[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(model_.joints()[i].name, names[i]);
  EXPECT_DOUBLE_EQ(model_.joints()[2].lower_rad, -M_PI);
  EXPECT_DOUBLE_EQ(model_.joints()[2].upper_rad, M_PI);
  EXPECT_DOUBLE_EQ(model_.joints()[0].upper_rad, 2 * M_PI);
  EXPECT_NEAR(model_.joints()[0].velocity_limit_rad_s, 2.0 * M_PI / 3.0, 1e-12);
  EXPECT_NEAR(model_.joints()[5].velocity_limit_rad_s, M_PI, 1e-12);
  EXPECT_TRUE(model_.X_FT().translation().isApprox(Eigen::Vector3d(0, 0, 0.150), 1e-15));
  EXPECT_TRUE(model_.X_FC().translation().isApprox(Eigen::Vector3d(0, 0.085, 0.06), 1e-15));
  EXPECT_TRUE(model_.X_FC().linear().isIdentity(1e-15));
}

TEST(RobotModelTest, MissingFileNamesThePath) {
  try {
    RobotModel model("/nonexistent/dir/robot.urdf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/robot.urdf"), std::string::npos);
  }
}

TEST(RobotModelTest, BadUrdfNamesTheSource) {
  try {
    RobotModel::FromUrdfString("<robot name='x'><link name='base_link'/></robot>", "bad.urdf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf"), std::string::npos);
  }
  EXPECT_THROW(RobotModel::FromUrdfString("not xml at all", "junk.urdf"), std::runtime_error);
}

TEST_F(KinematicsTest, FlangeAtZeroMatchesHandDerivation) {
  // q = 0: base_link_inertia = Rz(pi); the arm stretches along -x of base_link_inertia,
  // i.e. +x of B: x = a2 + a3 = 0.6127 + 0.57155; the shoulder/wrist offsets d4 + d6
  // point along -y of base_link_inertia = +y of B; z = d1 - d5. R_BF = Rz(pi) Rx(pi/2).
  const Eigen::Isometry3d X_BF = ForwardKinematics(model_, io::JointVector{}, Frame::kFlange);
  EXPECT_NEAR(X_BF.translation().x(), 0.6127 + 0.57155, 1e-12);
  EXPECT_NEAR(X_BF.translation().y(), 0.17415 + 0.11655, 1e-12);
  EXPECT_NEAR(X_BF.translation().z(), 0.1807 - 0.11985, 1e-12);
  Eigen::Matrix3d R;
  R << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  EXPECT_TRUE(X_BF.linear().isApprox(R, 1e-12)) << X_BF.linear();
  // tcp 0.150 m along the flange z (= +y of B); camera at R (0, 0.085, 0.06).
  const Eigen::Vector3d p_tcp = ForwardKinematics(model_, {}, Frame::kTcp).translation();
  EXPECT_TRUE(p_tcp.isApprox(Eigen::Vector3d(1.18425, 0.4407, 0.06085), 1e-12)) << p_tcp;
  const Eigen::Vector3d p_cam = ForwardKinematics(model_, {}, Frame::kWristCamera).translation();
  EXPECT_TRUE(p_cam.isApprox(Eigen::Vector3d(1.18425, 0.2907 + 0.06, 0.06085 + 0.085), 1e-12))
      << p_cam;
}

TEST_F(KinematicsTest, FlangeMatchesUrDhTableAtRandomConfigurations) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200; ++k) {
    const io::JointVector q = RandomConfig(rng, model_);
    const Eigen::Isometry3d X = ForwardKinematics(model_, q, Frame::kFlange);
    const Eigen::Isometry3d X_dh = DhFlange(q);
    EXPECT_LT((X.translation() - X_dh.translation()).norm(), 1e-12);
    EXPECT_LT((X.linear() - X_dh.linear()).norm(), 1e-12);
  }
}

TEST_F(KinematicsTest, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(5);
  for (Frame frame : {Frame::kFlange, Frame::kTcp, Frame::kWristCamera}) {
    const io::JointVector q = RandomConfig(rng, model_);
    const Jacobian6 J = GeometricJacobian(model_, q, frame);
    const Eigen::Isometry3d X0 = ForwardKinematics(model_, q, frame);
    const double h = 1e-7;
    for (int i = 0; i < 6; ++i) {
      io::JointVector qp = q;
      qp[i] += h;
      const Eigen::Matrix<double, 6, 1> d = PoseError(ForwardKinematics(model_, qp, frame), X0) / h;
      EXPECT_LT((d - J.col(i)).norm(), 1e-5) << "joint " << i;
    }
  }
}

TEST_F(KinematicsTest, IkRoundTripAtRandomConfigurations) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> perturb(-0.3, 0.3);
  for (Frame frame : {Frame::kTcp, Frame::kFlange}) {
    for (int k = 0; k < 100; ++k) {
      const io::JointVector q_true = RandomConfig(rng, model_);
      const Eigen::Isometry3d X_target = ForwardKinematics(model_, q_true, frame);
      io::JointVector seed = q_true;
      for (double& s : seed) s += perturb(rng);
      IkOptions options;
      options.seed = k;
      const IkResult ik = SolveIk(model_, X_target, frame, seed, options);
      ASSERT_TRUE(ik.converged) << "config " << k;
      EXPECT_TRUE(model_.WithinLimits(ik.q));
      const Eigen::Isometry3d X = ForwardKinematics(model_, ik.q, frame);
      EXPECT_LT((X.translation() - X_target.translation()).norm(), 1e-6);
      EXPECT_LT(PoseError(X_target, X).tail<3>().norm(), 1e-6);
      EXPECT_LT(ik.position_error_m, 1e-8);
    }
  }
}

TEST_F(KinematicsTest, IkFromTheExactSolutionReturnsIt) {
  const io::JointVector q = {0.3, -1.2, 1.4, -1.8, -1.5, 0.7};
  const IkResult ik = SolveIk(model_, ForwardKinematics(model_, q, Frame::kTcp), Frame::kTcp, q);
  ASSERT_TRUE(ik.converged);
  EXPECT_EQ(ik.attempts, 1);
  EXPECT_LT(MaxJointDistance(ik.q, q), 1e-9);
}

TEST_F(KinematicsTest, IkIsDeterministic) {
  const io::JointVector q = {0.3, -1.2, 1.4, -1.8, -1.5, 0.7};
  const io::JointVector seed = {-2.0, 0.5, -2.5, 1.0, 2.0, -2.0};
  const Eigen::Isometry3d X = ForwardKinematics(model_, q, Frame::kTcp);
  const IkResult a = SolveIk(model_, X, Frame::kTcp, seed);
  const IkResult b = SolveIk(model_, X, Frame::kTcp, seed);
  ASSERT_TRUE(a.converged);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a.q[i], b.q[i]);
}

TEST_F(KinematicsTest, UnreachableTargetReportsFailureWithinLimits) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(2.5, 0.5, 0.3);
  const IkResult ik =
      SolveIk(model_, X, Frame::kTcp, io::JointVector{0.0, -1.9, 1.9, -1.5708, -1.5708, 0.0});
  EXPECT_FALSE(ik.converged);
  EXPECT_GT(ik.position_error_m, 0.5);
  EXPECT_TRUE(model_.WithinLimits(ik.q));
}

TEST(KinematicsLimitsTest, IkNeverLeavesTightLimits) {
  // The same robot with the elbow restricted to [0.2, 1.2] rad and shoulder_lift to
  // [-2.5, -0.5] rad.
  std::string xml = ReadFile(kUrdfPath);
  auto restrict_joint = [&xml](const std::string& joint, const std::string& lower,
                               const std::string& upper) {
    const auto j = xml.find("name=\"" + joint + "\"");
    ASSERT_NE(j, std::string::npos);
    const auto l = xml.find("lower=\"", j);
    const auto l_end = xml.find("\"", l + 7);
    xml.replace(l + 7, l_end - (l + 7), lower);
    const auto u = xml.find("upper=\"", j);
    const auto u_end = xml.find("\"", u + 7);
    xml.replace(u + 7, u_end - (u + 7), upper);
  };
  restrict_joint("elbow_joint", "0.2", "1.2");
  restrict_joint("shoulder_lift_joint", "-2.5", "-0.5");
  const RobotModel tight = RobotModel::FromUrdfString(xml, "tight.urdf");
  ASSERT_DOUBLE_EQ(tight.joints()[2].lower_rad, 0.2);
  ASSERT_DOUBLE_EQ(tight.joints()[1].upper_rad, -0.5);
  std::mt19937_64 rng(3);
  int converged = 0;
  for (int k = 0; k < 50; ++k) {
    io::JointVector q_true = RandomConfig(rng, tight);
    // Targets from the full robot, half of them with the elbow outside the tight range.
    if (k % 2 == 1) q_true[2] = -q_true[2];
    const Eigen::Isometry3d X = ForwardKinematics(tight, q_true, Frame::kTcp);
    io::JointVector seed{};
    const IkResult ik = SolveIk(tight, X, Frame::kTcp, seed);
    EXPECT_TRUE(tight.WithinLimits(ik.q)) << "config " << k;
    if (ik.converged) {
      ++converged;
      EXPECT_LT(
          (ForwardKinematics(tight, ik.q, Frame::kTcp).translation() - X.translation()).norm(),
          1e-6);
    }
  }
  EXPECT_GE(converged, 25);  // at least every in-range target
}

}  // namespace
}  // namespace irl::agent::geometry
