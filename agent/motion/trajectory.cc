#include "agent/motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace irl::agent {

double MinimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  const double t3 = tau * tau * tau;
  return t3 * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

double MinimumJerkDerivative(double tau) {
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  const double t2 = tau * tau;
  return 30.0 * t2 * (1.0 - 2.0 * tau + t2);  // 30 tau^2 (1 - tau)^2
}

JointTrajectory::JointTrajectory(const io::JointVector& q0, const io::JointVector& q1,
                                 const io::JointVector& velocity_limits_rad_s,
                                 const JointTrajectoryOptions& options)
    : q0_(q0), q1_(q1) {
  if (!(options.velocity_scale > 0.0) || !(options.max_velocity_rad_s > 0.0) ||
      !(options.max_acceleration_rad_s2 > 0.0)) {
    throw std::invalid_argument("JointTrajectory: velocity/acceleration limits must be > 0");
  }
  double duration = std::max(0.0, options.min_duration_s);
  for (int i = 0; i < io::kArmDof; ++i) {
    if (!(velocity_limits_rad_s[i] > 0.0)) {
      throw std::invalid_argument("JointTrajectory: joint velocity limits must be > 0");
    }
    const double distance = std::abs(q1[i] - q0[i]);
    const double v_max =
        std::min(options.velocity_scale * velocity_limits_rad_s[i], options.max_velocity_rad_s);
    duration = std::max(duration, kMinimumJerkPeakVelocity * distance / v_max);
    if (std::isfinite(options.max_acceleration_rad_s2)) {
      duration = std::max(duration, std::sqrt(kMinimumJerkPeakAcceleration * distance /
                                              options.max_acceleration_rad_s2));
    }
  }
  duration_s_ = duration;
}

JointSample JointTrajectory::Sample(double t_s) const {
  JointSample out;
  if (duration_s_ <= 0.0 || t_s >= duration_s_) {
    out.position = q1_;
    return out;  // velocity zero
  }
  if (t_s <= 0.0) {
    out.position = q0_;
    return out;
  }
  const double tau = t_s / duration_s_;
  const double s = MinimumJerk(tau);
  const double ds_dt = MinimumJerkDerivative(tau) / duration_s_;
  for (int i = 0; i < io::kArmDof; ++i) {
    const double dq = q1_[i] - q0_[i];
    out.position[i] = q0_[i] + s * dq;
    out.velocity[i] = ds_dt * dq;
  }
  return out;
}

CartesianLine::CartesianLine(const Eigen::Isometry3d& X_B_start, const Eigen::Isometry3d& X_B_end,
                             const CartesianLineOptions& options)
    : X_B_start_(X_B_start), X_B_end_(X_B_end) {
  if (!(options.max_linear_speed_m_s > 0.0) || !(options.max_angular_speed_rad_s > 0.0)) {
    throw std::invalid_argument("CartesianLine: speeds must be > 0");
  }
  quat_start_ = Eigen::Quaterniond(X_B_start.linear()).normalized();
  quat_end_ = Eigen::Quaterniond(X_B_end.linear()).normalized();
  const double distance = (X_B_end.translation() - X_B_start.translation()).norm();
  const double angle = quat_start_.angularDistance(quat_end_);
  duration_s_ = std::max({std::max(0.0, options.min_duration_s),
                          kMinimumJerkPeakVelocity * distance / options.max_linear_speed_m_s,
                          kMinimumJerkPeakVelocity * angle / options.max_angular_speed_rad_s});
}

Eigen::Isometry3d CartesianLine::Sample(double t_s) const {
  if (duration_s_ <= 0.0 || t_s >= duration_s_) return X_B_end_;
  if (t_s <= 0.0) return X_B_start_;
  const double s = MinimumJerk(t_s / duration_s_);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = quat_start_.slerp(s, quat_end_).toRotationMatrix();
  X.translation() = (1.0 - s) * X_B_start_.translation() + s * X_B_end_.translation();
  return X;
}

}  // namespace irl::agent
