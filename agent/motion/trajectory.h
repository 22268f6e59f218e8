// Time-parameterised motions: joint-space point-to-point (quintic minimum jerk) and
// Cartesian straight lines of the TCP (sampled by the caller and turned into joints by IK).
// Time t in seconds from the start of the motion; joints in rad; poses X_B* in B, metres.
#pragma once

#include <Eigen/Geometry>
#include <limits>

#include "sim/io/types.h"

namespace irl::agent {

// Minimum-jerk time scaling s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 on tau in [0, 1], and
// its peak derivatives: max ds/dtau = 15/8, max d2s/dtau2 = 10/sqrt(3).
double MinimumJerk(double tau);
double MinimumJerkDerivative(double tau);
inline constexpr double kMinimumJerkPeakVelocity = 1.875;
inline constexpr double kMinimumJerkPeakAcceleration = 5.773502691896258;

struct JointTrajectoryOptions {
  double velocity_scale = 0.5;  // fraction of each joint's velocity limit
  double max_velocity_rad_s = std::numeric_limits<double>::infinity();  // absolute cap
  double max_acceleration_rad_s2 = std::numeric_limits<double>::infinity();
  double min_duration_s = 0.0;
};

struct JointSample {
  io::JointVector position{};  // rad
  io::JointVector velocity{};  // rad/s
};

// q0 -> q1 with one minimum-jerk profile shared by all joints; its duration is the
// smallest that keeps every joint's peak speed <= min(velocity_scale * limit_i,
// max_velocity_rad_s) (and peak acceleration <= max_acceleration_rad_s2).
class JointTrajectory {
 public:
  JointTrajectory() = default;  // zero-length, at the origin
  JointTrajectory(const io::JointVector& q0, const io::JointVector& q1,
                  const io::JointVector& velocity_limits_rad_s,
                  const JointTrajectoryOptions& options = JointTrajectoryOptions());

  // Clamped to [0, duration]: before the start = q0, after the end = q1 exactly.
  JointSample Sample(double t_s) const;
  double duration_s() const { return duration_s_; }
  const io::JointVector& start() const { return q0_; }
  const io::JointVector& end() const { return q1_; }

 private:
  io::JointVector q0_{};
  io::JointVector q1_{};
  double duration_s_ = 0.0;
};

struct CartesianLineOptions {
  double max_linear_speed_m_s = 0.05;    // peak TCP speed
  double max_angular_speed_rad_s = 0.5;  // peak rotation rate
  double min_duration_s = 0.0;
};

// Straight line of a frame's origin from X_B_start to X_B_end with orientation by slerp,
// both on the same minimum-jerk time scaling (so speed is zero at both ends).
class CartesianLine {
 public:
  CartesianLine() = default;
  CartesianLine(const Eigen::Isometry3d& X_B_start, const Eigen::Isometry3d& X_B_end,
                const CartesianLineOptions& options = CartesianLineOptions());

  // Clamped to [0, duration]; the end pose is returned exactly after the end.
  Eigen::Isometry3d Sample(double t_s) const;
  double duration_s() const { return duration_s_; }
  const Eigen::Isometry3d& start() const { return X_B_start_; }
  const Eigen::Isometry3d& end() const { return X_B_end_; }

 private:
  Eigen::Isometry3d X_B_start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_B_end_ = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond quat_start_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond quat_end_ = Eigen::Quaterniond::Identity();
  double duration_s_ = 0.0;
};

}  // namespace irl::agent
