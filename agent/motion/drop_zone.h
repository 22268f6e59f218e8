// Where the agent lets go of a part it took out of the bin: the TCP top-down over the drop
// zone's centre, BinLayout::drop_height_m above the bin floor (frame B, metres, radians). The
// motor controller reaches it with MoveTcp and opens the gripper there.
#pragma once

#include <Eigen/Geometry>

#include "agent/motion/bin_layout.h"
#include "agent/motion/grasp_executor.h"

namespace irl::agent {

// theta_rad: the jaw-closing direction (as in io::Grasp), kept from the grasp so the wrist
// does not turn on the way.
inline Eigen::Isometry3d DropToolPose(const BinLayout& bin, double theta_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = TopDownToolRotation(theta_rad);
  X.translation() = Eigen::Vector3d(bin.drop_zone_B.x(), bin.drop_zone_B.y(), bin.floor_z_B + bin.drop_height_m);
  return X;
}

}  // namespace irl::agent
