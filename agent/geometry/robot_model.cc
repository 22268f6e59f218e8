#include "agent/geometry/robot_model.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace irl::agent::geometry {
namespace {

// URDF pose -> Isometry3d. urdfdom stores origins as a translation and a unit quaternion
// computed from the fixed-axis rpy (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  quat.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = quat.toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::runtime_error("robot model '" + source + "': " + what);
}

// Joints from the root-most ancestor down to `link_name`, stopping at `stop_link`
// (exclusive). Fails if `stop_link` is not an ancestor.
std::vector<urdf::JointConstSharedPtr> JointsBetween(const urdf::ModelInterface& model,
                                                     const std::string& stop_link,
                                                     const std::string& link_name,
                                                     const std::string& source) {
  urdf::LinkConstSharedPtr link = model.getLink(link_name);
  if (!link) Fail(source, "missing link '" + link_name + "'");
  std::vector<urdf::JointConstSharedPtr> chain;
  while (link->name != stop_link) {
    if (!link->parent_joint) {
      Fail(source, "link '" + stop_link + "' is not an ancestor of '" + link_name + "'");
    }
    chain.push_back(link->parent_joint);
    link = model.getLink(link->parent_joint->parent_link_name);
    if (!link) Fail(source, "broken parent chain above '" + link_name + "'");
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Composition of fixed joints only, from `from_link` down to `to_link`.
Eigen::Isometry3d FixedTransform(const urdf::ModelInterface& model, const std::string& from_link,
                                 const std::string& to_link, const std::string& source) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const auto& joint : JointsBetween(model, from_link, to_link, source)) {
    if (joint->type != urdf::Joint::FIXED) {
      Fail(source, "joint '" + joint->name + "' between '" + from_link + "' and '" + to_link +
                       "' must be fixed");
    }
    X = X * ToIsometry(joint->parent_to_joint_origin_transform);
  }
  return X;
}

}  // namespace

RobotModel::RobotModel(const std::string& urdf_path) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) Fail(urdf_path, "cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  Load(text.str(), urdf_path);
}

RobotModel RobotModel::FromUrdfString(const std::string& urdf_xml, const std::string& source_name) {
  RobotModel model;
  model.Load(urdf_xml, source_name);
  return model;
}

void RobotModel::Load(const std::string& urdf_xml, const std::string& source_name) {
  source_ = source_name;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    Fail(source_, std::string("URDF parse error: ") + e.what());
  }
  if (!model) Fail(source_, "not a valid URDF document");
  robot_name_ = model->getName();

  // base_link -> flange: exactly kArmDof revolute joints, fixed joints folded in.
  const auto chain = JointsBetween(*model, kBaseLinkName, kFlangeLinkName, source_);
  Eigen::Isometry3d X_pending = Eigen::Isometry3d::Identity();
  int n = 0;
  for (const auto& joint : chain) {
    const Eigen::Isometry3d X_origin = ToIsometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) {
      X_pending = X_pending * X_origin;
      continue;
    }
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      Fail(source_, "joint '" + joint->name + "' must be revolute, continuous or fixed");
    }
    if (n >= io::kArmDof) {
      Fail(source_, "more than " + std::to_string(io::kArmDof) +
                        " actuated joints between base_link and flange");
    }
    RevoluteJoint& out = joints_[n++];
    out.name = joint->name;
    out.X_prev_joint = X_pending * X_origin;
    X_pending = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (axis.norm() < 1e-12) Fail(source_, "joint '" + joint->name + "' has a zero axis");
    out.axis = axis.normalized();
    if (joint->type == urdf::Joint::CONTINUOUS) {
      out.lower_rad = -std::numeric_limits<double>::infinity();
      out.upper_rad = std::numeric_limits<double>::infinity();
    } else {
      if (!joint->limits) Fail(source_, "joint '" + joint->name + "' has no <limit>");
      out.lower_rad = joint->limits->lower;
      out.upper_rad = joint->limits->upper;
      if (!(out.lower_rad <= out.upper_rad)) {
        Fail(source_, "joint '" + joint->name + "' has lower > upper");
      }
    }
    out.velocity_limit_rad_s = joint->limits ? joint->limits->velocity : 0.0;
    out.effort_limit_nm = joint->limits ? joint->limits->effort : 0.0;
    if (!(out.velocity_limit_rad_s > 0.0)) {
      Fail(source_, "joint '" + joint->name + "' needs a positive <limit velocity>");
    }
  }
  if (n != io::kArmDof) {
    Fail(source_, "expected " + std::to_string(io::kArmDof) +
                      " actuated joints between base_link and flange, found " + std::to_string(n));
  }
  X_last_flange_ = X_pending;
  X_FT_ = FixedTransform(*model, kFlangeLinkName, kTcpLinkName, source_);
  X_FC_ = FixedTransform(*model, kFlangeLinkName, kWristCameraLinkName, source_);
}

io::JointVector RobotModel::LowerLimits() const {
  io::JointVector v{};
  for (int i = 0; i < io::kArmDof; ++i) v[i] = joints_[i].lower_rad;
  return v;
}

io::JointVector RobotModel::UpperLimits() const {
  io::JointVector v{};
  for (int i = 0; i < io::kArmDof; ++i) v[i] = joints_[i].upper_rad;
  return v;
}

io::JointVector RobotModel::VelocityLimits() const {
  io::JointVector v{};
  for (int i = 0; i < io::kArmDof; ++i) v[i] = joints_[i].velocity_limit_rad_s;
  return v;
}

bool RobotModel::WithinLimits(const io::JointVector& q, double tol_rad) const {
  for (int i = 0; i < io::kArmDof; ++i) {
    if (!(q[i] >= joints_[i].lower_rad - tol_rad && q[i] <= joints_[i].upper_rad + tol_rad)) {
      return false;
    }
  }
  return true;
}

io::JointVector RobotModel::Clamp(const io::JointVector& q) const {
  io::JointVector out = q;
  for (int i = 0; i < io::kArmDof; ++i) {
    out[i] = std::clamp(q[i], joints_[i].lower_rad, joints_[i].upper_rad);
  }
  return out;
}

}  // namespace irl::agent::geometry
