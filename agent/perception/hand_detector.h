// The operator's hands seen by the scene camera (hand-over, demonstrations): skin-coloured
// blobs of the scene RGB-D frame, located in the robot base frame B with the scene camera's
// calibrated pose X_BS (OpenCV optical frame in B). The table (pixels on the table plane)
// and what lies below it are removed first (the table's wood is close to skin in hue); of
// the skin blobs left, those of a hand's size are hands (the head is larger), each located
// by a sphere fit of the hand's radius. The operator faces the robot across the table
// (towards -x_B), so their right hand is the one with the larger y in B.
// Metres; pixels (u, v) = (column, row).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/perception/fingertip_detector.h"
#include "sim/io/types.h"

namespace irl::agent::perception {

struct HandBlob {
  int pixels = 0;
  Eigen::Vector2d centroid_px{0, 0};
  Eigen::Vector3d p_B{0, 0, 0};   // fitted sphere centre
  double radius_m = 0.0;          // apparent radius, from the blob's area and depth
};

struct Hands {
  std::optional<Eigen::Vector3d> left_B;   // the operator's left hand (smaller y in B)
  std::optional<Eigen::Vector3d> right_B;  // the operator's right hand (larger y in B)
  std::vector<HandBlob> blobs;             // every hand-sized skin blob, sorted by y in B
};

struct HandDetectorOptions {
  HueBand skin{6, 16, 45, 60};      // skin (hue ~13 of 180, saturation ~80 of 255)
  int max_saturation = 140;         // the operator's skin is unsaturated
  double hand_radius_m = 0.045;     // a hand, modelled as a sphere
  double min_radius_m = 0.02;       // apparent radius range of a hand blob
  double max_radius_m = 0.075;      // (the head, 0.11 m, is larger)
  int min_pixels = 20;
  double table_z_B = 0.0;           // table plane; points within table_margin_m of it or below are dropped
  double table_margin_m = 0.015;
  double midline_y_B = 0.0;         // one hand alone: right if its y is above this
};

Hands DetectHands(const io::RgbdFrame& scene, const Eigen::Isometry3d& X_BS,
                  const HandDetectorOptions& options = {});

}  // namespace irl::agent::perception
