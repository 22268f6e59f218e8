// The agent's own kinematic model of the arm, read from its URDF (its prior knowledge).
//
// Frames: B = base_link (the robot base frame of sim/io/types.h), F = flange (ROS tool0),
// T = tcp (the gripper's tool-centre point), C = wrist_camera_optical (OpenCV optical frame).
// X_AB = pose of frame B in frame A; metres, radians.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "sim/io/types.h"

namespace irl::agent::geometry {

// Link names the agent expects in its URDF.
inline constexpr char kBaseLinkName[] = "base_link";
inline constexpr char kFlangeLinkName[] = "flange";
inline constexpr char kTcpLinkName[] = "tcp";
inline constexpr char kWristCameraLinkName[] = "wrist_camera_optical";

// One actuated (revolute) joint of the serial chain base_link -> flange.
struct RevoluteJoint {
  std::string name;
  // Pose of this joint's frame (at q = 0) in the previous actuated joint's child link
  // frame (for the first joint: in B). Includes every fixed joint in between.
  Eigen::Isometry3d X_prev_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit rotation axis, joint frame
  double lower_rad = 0.0;                           // position limits, rad
  double upper_rad = 0.0;
  double velocity_limit_rad_s = 0.0;  // from <limit velocity>, rad/s
  double effort_limit_nm = 0.0;       // from <limit effort>, N m
};

// The serial chain base_link -> flange (6 revolute joints, shoulder_pan..wrist_3) and the
// fixed frames tcp and wrist_camera_optical. Immutable after construction.
class RobotModel {
 public:
  // Parses the URDF file at `urdf_path`. Throws std::runtime_error naming the file when it
  // cannot be read or parsed, or when it does not describe the expected chain.
  explicit RobotModel(const std::string& urdf_path);

  // Parses URDF text; `source_name` names it in error messages.
  static RobotModel FromUrdfString(const std::string& urdf_xml, const std::string& source_name);

  const std::array<RevoluteJoint, io::kArmDof>& joints() const { return joints_; }
  const std::string& robot_name() const { return robot_name_; }
  const std::string& source() const { return source_; }

  // Pose of the flange in the last actuated joint's child link (wrist_3_link).
  const Eigen::Isometry3d& X_last_flange() const { return X_last_flange_; }
  // Hand-eye and tool offsets, fixed in the flange frame.
  const Eigen::Isometry3d& X_FT() const { return X_FT_; }
  const Eigen::Isometry3d& X_FC() const { return X_FC_; }

  io::JointVector LowerLimits() const;
  io::JointVector UpperLimits() const;
  io::JointVector VelocityLimits() const;
  // True when every q_i lies in [lower_i - tol, upper_i + tol].
  bool WithinLimits(const io::JointVector& q, double tol_rad = 0.0) const;
  // q with every joint clamped into its limits.
  io::JointVector Clamp(const io::JointVector& q) const;

 private:
  RobotModel() = default;
  void Load(const std::string& urdf_xml, const std::string& source_name);

  std::string source_;
  std::string robot_name_;
  std::array<RevoluteJoint, io::kArmDof> joints_;
  Eigen::Isometry3d X_last_flange_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_FT_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_FC_ = Eigen::Isometry3d::Identity();
};

}  // namespace irl::agent::geometry
