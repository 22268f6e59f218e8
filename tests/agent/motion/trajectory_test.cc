#include "agent/motion/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace irl::agent {
namespace {

const io::JointVector kLimits = {2.0944, 2.0944, 3.1416, 3.1416, 3.1416, 3.1416};

TEST(MinimumJerkTest, ProfileShape) {
  EXPECT_DOUBLE_EQ(MinimumJerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(MinimumJerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(MinimumJerk(0.5), 0.5);
  EXPECT_NEAR(MinimumJerkDerivative(0.5), kMinimumJerkPeakVelocity, 1e-12);
  EXPECT_DOUBLE_EQ(MinimumJerkDerivative(0.0), 0.0);
  EXPECT_DOUBLE_EQ(MinimumJerkDerivative(1.0), 0.0);
}

TEST(JointTrajectoryTest, RespectsScaledVelocityLimitsAndEndsExactly) {
  const io::JointVector q0 = {0.0, -1.9, 1.9, -1.57, -1.57, 0.0};
  const io::JointVector q1 = {1.2, -1.0, 0.4, -2.5, -1.2, 3.0};
  JointTrajectoryOptions options;
  options.velocity_scale = 0.5;
  const JointTrajectory traj(q0, q1, kLimits, options);
  ASSERT_GT(traj.duration_s(), 0.0);
  double peak_ratio = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = traj.duration_s() * k / 2000.0;
    const JointSample s = traj.Sample(t);
    for (int i = 0; i < 6; ++i) {
      const double ratio = std::abs(s.velocity[i]) / (0.5 * kLimits[i]);
      EXPECT_LE(ratio, 1.0 + 1e-12);
      peak_ratio = std::max(peak_ratio, ratio);
    }
  }
  EXPECT_GT(peak_ratio, 0.999);  // the shortest such duration: the limit is reached
  const JointSample start = traj.Sample(0.0);
  const JointSample end = traj.Sample(traj.duration_s());
  const JointSample after = traj.Sample(traj.duration_s() + 5.0);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(start.position[i], q0[i]);
    EXPECT_EQ(end.position[i], q1[i]);
    EXPECT_EQ(after.position[i], q1[i]);
    EXPECT_EQ(start.velocity[i], 0.0);
    EXPECT_EQ(end.velocity[i], 0.0);
  }
}

TEST(JointTrajectoryTest, VelocityIsTheDerivativeOfPosition) {
  const io::JointVector q0 = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  const io::JointVector q1 = {-0.5, 0.9, -0.3, 1.4, 0.0, -1.6};
  const JointTrajectory traj(q0, q1, kLimits);
  const double h = 1e-6;
  for (double f : {0.1, 0.3, 0.5, 0.77}) {
    const double t = f * traj.duration_s();
    const JointSample a = traj.Sample(t - h), b = traj.Sample(t + h), s = traj.Sample(t);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR((b.position[i] - a.position[i]) / (2 * h), s.velocity[i], 1e-6);
    }
  }
}

TEST(JointTrajectoryTest, AbsoluteCapAndAccelerationLimit) {
  const io::JointVector q0{};
  const io::JointVector q1 = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  JointTrajectoryOptions options;
  options.velocity_scale = 1.0;
  options.max_velocity_rad_s = 0.25;
  const JointTrajectory capped(q0, q1, kLimits, options);
  EXPECT_NEAR(capped.duration_s(), kMinimumJerkPeakVelocity * 1.0 / 0.25, 1e-12);
  options.max_velocity_rad_s = 100.0;
  options.max_acceleration_rad_s2 = 1.0;
  const JointTrajectory acc(q0, q1, kLimits, options);
  EXPECT_NEAR(acc.duration_s(), std::sqrt(kMinimumJerkPeakAcceleration), 1e-12);
}

TEST(JointTrajectoryTest, ZeroLengthMotionIsImmediate) {
  const io::JointVector q = {0.1, -1.0, 1.0, -1.5, -1.5, 0.2};
  const JointTrajectory traj(q, q, kLimits);
  EXPECT_EQ(traj.duration_s(), 0.0);
  const JointSample s = traj.Sample(0.0);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s.position[i], q[i]);
  JointTrajectoryOptions options;
  options.min_duration_s = 0.5;
  EXPECT_EQ(JointTrajectory(q, q, kLimits, options).duration_s(), 0.5);
}

TEST(CartesianLineTest, StraightBoundedSpeedExactEnds) {
  Eigen::Isometry3d X0 = Eigen::Isometry3d::Identity();
  X0.translation() = Eigen::Vector3d(0.7, 0.1, 0.3);
  Eigen::Isometry3d X1 = X0;
  X1.translation() = Eigen::Vector3d(0.7, 0.1, 0.18);
  X1.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CartesianLineOptions options;
  options.max_linear_speed_m_s = 0.05;
  const CartesianLine line(X0, X1, options);
  EXPECT_NEAR(line.duration_s(), kMinimumJerkPeakVelocity * 0.12 / 0.05, 1e-12);
  const double dt = 1e-3;
  double peak = 0.0;
  Eigen::Vector3d previous = line.Sample(0.0).translation();
  for (double t = dt; t <= line.duration_s() + dt; t += dt) {
    const Eigen::Isometry3d X = line.Sample(t);
    const Eigen::Vector3d p = X.translation();
    EXPECT_NEAR(p.x(), 0.7, 1e-12);
    EXPECT_NEAR(p.y(), 0.1, 1e-12);
    peak = std::max(peak, (p - previous).norm() / dt);
    previous = p;
    EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
  }
  EXPECT_LE(peak, 0.05 + 1e-9);
  EXPECT_GT(peak, 0.049);
  EXPECT_TRUE(line.Sample(0.0).isApprox(X0, 0.0));
  const Eigen::Isometry3d end = line.Sample(line.duration_s());
  EXPECT_EQ(end.translation(), X1.translation());
  EXPECT_EQ(end.linear(), X1.linear());
  // Halfway in time = halfway along the line and the rotation (symmetric profile).
  const Eigen::Isometry3d mid = line.Sample(0.5 * line.duration_s());
  EXPECT_NEAR(mid.translation().z(), 0.24, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(mid.linear()).angle(), 0.1, 1e-12);
}

}  // namespace
}  // namespace irl::agent
