// Identity tags (thesis 6.2.3): an operator identifies themself by showing the wrist camera
// an ArUco marker (dictionary DICT_4X4_50). The detector finds the markers in an RGB-D
// frame and, with the frame's depth and the camera pose X_BC, locates each tag's centre in
// the robot base frame B. Pixels (u, v) = (column, row) as in io::Intrinsics; metres.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/io/types.h"

namespace irl::agent::perception {

struct TagDetection {
  int id = -1;                                  // ArUco id in DICT_4X4_50
  // The marker's corners in its own order: top-left, top-right, bottom-right, bottom-left
  // of the marker image (clockwise as seen on the printed face).
  std::array<Eigen::Vector2d, 4> corners_px{};
  Eigen::Vector2d centre_px{0, 0};              // intersection of the diagonals
  bool has_position = false;                    // depth was valid at the centre
  Eigen::Vector3d centre_B{0, 0, 0};            // the tag centre on its face, in B
  // Unit direction of the marker's +x (top-left -> top-right) and of its image "up"
  // (bottom-left -> top-left) in B; valid with has_position (zero otherwise).
  Eigen::Vector3d x_axis_B{0, 0, 0};
  Eigen::Vector3d up_axis_B{0, 0, 0};
};

struct TagDetectorOptions {
  int min_side_px = 12;        // smaller markers (too far away) are ignored
  int depth_window_px = 2;     // median depth over a (2w+1)^2 window at the centre
};

class TagDetector {
 public:
  explicit TagDetector(const TagDetectorOptions& options = {});

  // All markers of DICT_4X4_50 in the frame's RGB, sorted by id (then by centre u, v).
  // X_BC: the pose of the frame's camera (OpenCV optical frame) in B.
  std::vector<TagDetection> Detect(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC) const;

 private:
  TagDetectorOptions options_;
};

}  // namespace irl::agent::perception
