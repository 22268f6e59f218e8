// The IRL agent's use of its detectors (agent/perception/): ArUco identity tags and
// fingertip markers in the wrist camera, the person's hands in the calibrated scene camera.
// Frames: B = robot base; X_BC wrist camera, X_BS scene camera (optical frames), metres.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "sim/io/types.h"

namespace irl::agent::cognition {

struct FingertipPositions {
  std::optional<Eigen::Vector3d> thumb_B;  // marker sphere centres
  std::optional<Eigen::Vector3d> index_B;
};

struct HandPositions {
  std::optional<Eigen::Vector3d> left_B;  // the person's own left and right
  std::optional<Eigen::Vector3d> right_B;
};

std::vector<int> DetectTagIds(const io::RgbdFrame& wrist, const Eigen::Isometry3d& X_BC);
FingertipPositions LocateFingertips(const io::RgbdFrame& wrist, const Eigen::Isometry3d& X_BC);
HandPositions LocateHands(const io::RgbdFrame& scene, const Eigen::Isometry3d& X_BS, double table_z_B);

}  // namespace irl::agent::cognition
