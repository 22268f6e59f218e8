// Forward kinematics, geometric Jacobian and damped-least-squares inverse kinematics of the
// agent's arm (free functions over a RobotModel, Pinocchio style).
//
// Frames: B = base_link; F = flange; T = tcp; C = wrist_camera_optical. Metres, radians.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "agent/geometry/robot_model.h"
#include "sim/io/types.h"

namespace irl::agent::geometry {

enum class Frame { kFlange, kTcp, kWristCamera };

using Jacobian6 = Eigen::Matrix<double, 6, io::kArmDof>;

// X_BX: pose of `frame` in B at joint positions q (rad).
Eigen::Isometry3d ForwardKinematics(const RobotModel& model, const io::JointVector& q, Frame frame);

// Geometric Jacobian of `frame`'s origin, expressed in B: rows 0-2 linear velocity (m/s per
// rad/s), rows 3-5 angular velocity (rad/s per rad/s).
Jacobian6 GeometricJacobian(const RobotModel& model, const io::JointVector& q, Frame frame);

// Pose error of `X_B_current` relative to `X_B_target`, in B: (p_target - p, rotation vector
// of R_target R^T). Zero when they coincide.
Eigen::Matrix<double, 6, 1> PoseError(const Eigen::Isometry3d& X_B_target,
                                      const Eigen::Isometry3d& X_B_current);

struct IkOptions {
  int max_iterations = 200;            // Levenberg-Marquardt iterations per attempt
  double position_tolerance_m = 1e-6;  // converged below both tolerances
  double orientation_tolerance_rad = 1e-6;
  double initial_damping = 0.05;  // lambda; adapted per iteration
  double max_step_rad = 0.4;      // largest joint change per iteration
  int max_attempts = 24;          // the seed, then perturbed seeds
  double perturbation_rad = 0.6;  // perturbation scale of the second attempt; grows
  std::uint64_t seed = 0;         // seeds the perturbation stream (mt19937_64)
};

struct IkResult {
  bool converged = false;
  io::JointVector q{};  // always within the joint limits; best found if not converged
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
  int attempts = 0;    // attempts used (1 = converged from the seed)
  int iterations = 0;  // total iterations over all attempts
};

// Joint positions q such that ForwardKinematics(model, q, frame) = X_B_target. Tries the
// seed first, then deterministic perturbations of it of growing size; every iterate is
// clamped to the joint limits; full-turn joints are wrapped to lie nearest the seed.
IkResult SolveIk(const RobotModel& model, const Eigen::Isometry3d& X_B_target, Frame frame,
                 const io::JointVector& seed, const IkOptions& options = IkOptions());

// Largest |a_i - b_i|, rad.
double MaxJointDistance(const io::JointVector& a, const io::JointVector& b);

}  // namespace irl::agent::geometry
