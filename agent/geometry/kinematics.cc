#include "agent/geometry/kinematics.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>

namespace irl::agent::geometry {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// Pose of the flange in B, and optionally every joint's axis (in B) and origin (in B).
Eigen::Isometry3d FlangePose(const RobotModel& model, const io::JointVector& q,
                             Eigen::Matrix<double, 3, io::kArmDof>* axes_B,
                             Eigen::Matrix<double, 3, io::kArmDof>* origins_B) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < io::kArmDof; ++i) {
    const RevoluteJoint& joint = model.joints()[i];
    X = X * joint.X_prev_joint;  // joint frame at q_i = 0
    if (axes_B) axes_B->col(i) = X.linear() * joint.axis;
    if (origins_B) origins_B->col(i) = X.translation();
    X = X * Eigen::Isometry3d(Eigen::AngleAxisd(q[i], joint.axis));
  }
  return X * model.X_last_flange();
}

const Eigen::Isometry3d& FrameInFlange(const RobotModel& model, Frame frame) {
  static const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();
  switch (frame) {
    case Frame::kTcp:
      return model.X_FT();
    case Frame::kWristCamera:
      return model.X_FC();
    case Frame::kFlange:
    default:
      return kIdentity;
  }
}

// Shifts full-turn joints by multiples of 2 pi towards `reference`, staying within limits.
io::JointVector WrapTowards(const RobotModel& model, io::JointVector q,
                            const io::JointVector& reference) {
  for (int i = 0; i < io::kArmDof; ++i) {
    const RevoluteJoint& joint = model.joints()[i];
    for (int k = 0; k < 4; ++k) {
      const double d = q[i] - reference[i];
      if (d > M_PI && q[i] - kTwoPi >= joint.lower_rad) {
        q[i] -= kTwoPi;
      } else if (d < -M_PI && q[i] + kTwoPi <= joint.upper_rad) {
        q[i] += kTwoPi;
      } else {
        break;
      }
    }
  }
  return q;
}

struct Attempt {
  bool converged = false;
  io::JointVector q{};
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
  int iterations = 0;
};

// One Levenberg-Marquardt run from `q0` (already within limits).
Attempt RunLm(const RobotModel& model, const Eigen::Isometry3d& X_B_target, Frame frame,
              const io::JointVector& q0, const IkOptions& options) {
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  Attempt out;
  io::JointVector q = q0;
  Vector6 e = PoseError(X_B_target, ForwardKinematics(model, q, frame));
  double cost = e.squaredNorm();
  double lambda = options.initial_damping;
  // Polish well below the tolerance so callers get FK-consistent solutions.
  const double polish_p = 1e-3 * options.position_tolerance_m;
  const double polish_o = 1e-3 * options.orientation_tolerance_rad;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (e.head<3>().norm() < polish_p && e.tail<3>().norm() < polish_o) break;
    ++out.iterations;
    const Jacobian6 J = GeometricJacobian(model, q, frame);
    const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
    const Eigen::Matrix<double, 6, 6> A =
        JJt + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::Matrix<double, io::kArmDof, 1> dq = J.transpose() * A.partialPivLu().solve(e);
    const double max_dq = dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(max_dq)) break;
    if (max_dq > options.max_step_rad) dq *= options.max_step_rad / max_dq;
    io::JointVector q_new = q;
    for (int i = 0; i < io::kArmDof; ++i) q_new[i] += dq[i];
    q_new = model.Clamp(q_new);
    const Vector6 e_new = PoseError(X_B_target, ForwardKinematics(model, q_new, frame));
    const double cost_new = e_new.squaredNorm();
    if (cost_new < cost) {
      q = q_new;
      e = e_new;
      cost = cost_new;
      lambda = std::max(0.3 * lambda, 1e-9);
    } else {
      lambda *= 4.0;
      if (lambda > 1e4) break;  // stuck (limits or unreachable)
    }
  }
  out.q = q;
  out.position_error_m = e.head<3>().norm();
  out.orientation_error_rad = e.tail<3>().norm();
  out.converged = out.position_error_m < options.position_tolerance_m &&
                  out.orientation_error_rad < options.orientation_tolerance_rad;
  return out;
}

}  // namespace

Eigen::Isometry3d ForwardKinematics(const RobotModel& model, const io::JointVector& q,
                                    Frame frame) {
  return FlangePose(model, q, nullptr, nullptr) * FrameInFlange(model, frame);
}

Jacobian6 GeometricJacobian(const RobotModel& model, const io::JointVector& q, Frame frame) {
  Eigen::Matrix<double, 3, io::kArmDof> axes, origins;
  const Eigen::Isometry3d X_BX =
      FlangePose(model, q, &axes, &origins) * FrameInFlange(model, frame);
  const Eigen::Vector3d p = X_BX.translation();
  Jacobian6 J;
  for (int i = 0; i < io::kArmDof; ++i) {
    const Eigen::Vector3d z = axes.col(i);
    J.block<3, 1>(0, i) = z.cross(p - origins.col(i));
    J.block<3, 1>(3, i) = z;
  }
  return J;
}

Eigen::Matrix<double, 6, 1> PoseError(const Eigen::Isometry3d& X_B_target,
                                      const Eigen::Isometry3d& X_B_current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = X_B_target.translation() - X_B_current.translation();
  const Eigen::AngleAxisd aa(X_B_target.linear() * X_B_current.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

IkResult SolveIk(const RobotModel& model, const Eigen::Isometry3d& X_B_target, Frame frame,
                 const io::JointVector& seed, const IkOptions& options) {
  IkResult result;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const io::JointVector seed_clamped = model.Clamp(seed);
  bool have_best = false;
  double best_cost = 0.0;
  const int attempts = std::max(1, options.max_attempts);
  for (int a = 0; a < attempts; ++a) {
    io::JointVector q0 = seed_clamped;
    if (a > 0) {
      // Growing perturbations: close to the seed first, up to about +-pi.
      const double scale = std::min(M_PI, options.perturbation_rad * (1.0 + 3.0 * a / attempts));
      for (int i = 0; i < io::kArmDof; ++i) q0[i] += scale * unit(rng);
      q0 = model.Clamp(q0);
    }
    const Attempt attempt = RunLm(model, X_B_target, frame, q0, options);
    result.iterations += attempt.iterations;
    result.attempts = a + 1;
    const double cost = attempt.position_error_m + attempt.orientation_error_rad;
    if (!have_best || cost < best_cost) {
      have_best = true;
      best_cost = cost;
      result.q = attempt.q;
      result.position_error_m = attempt.position_error_m;
      result.orientation_error_rad = attempt.orientation_error_rad;
    }
    if (attempt.converged) {
      result.converged = true;
      result.q = WrapTowards(model, attempt.q, seed_clamped);
      result.position_error_m = attempt.position_error_m;
      result.orientation_error_rad = attempt.orientation_error_rad;
      break;
    }
  }
  return result;
}

double MaxJointDistance(const io::JointVector& a, const io::JointVector& b) {
  double m = 0.0;
  for (int i = 0; i < io::kArmDof; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace irl::agent::geometry
