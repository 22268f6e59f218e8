// Proto-objects from depth (thesis 6.2.2): what stands on the table, before the agent knows
// what it is. The wrist RGB-D frame is back-projected into the robot base frame B with the
// agent's own camera pose (URDF forward kinematics + hand-eye); pixels within a margin of
// the table plane are table, the rest are grouped into 8-connected components, and each
// component large enough becomes a proto-object with its 3D centroid, extent, mean colour
// and a principal-axis shape descriptor. Metres, radians, frame B.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/io/types.h"

namespace irl::agent::perception {

struct ProtoObject {
  int pixels = 0;                    // image area of the component
  Eigen::Vector2d centroid_px{0, 0}; // (u, v)
  Eigen::Vector3d centroid_B{0, 0, 0};
  double height_m = 0.0;             // highest point above the table
  Eigen::Vector2d extent_m{0, 0};    // along the major and minor horizontal axes
  double yaw_rad = 0.0;              // direction of the major axis in B's x-y plane, (-pi/2, pi/2]
  double elongation = 1.0;           // sqrt of the ratio of the principal variances (>= 1)
  // The major axis oriented towards the footprint's longer tail (positive third moment),
  // in (-pi, pi]: an object frame that survives a half turn of the object. axis_skew = |third
  // standardised moment| along it; near 0 (a symmetric footprint) the heading is unreliable.
  double heading_rad = 0.0;
  double axis_skew = 0.0;
  std::array<double, 3> mean_rgb{0, 0, 0};  // 0..255
  std::array<int, 4> bbox_px{0, 0, 0, 0};   // u0, v0, u1, v1 (inclusive)
};

struct ProtoObjectOptions {
  double table_z_B = 0.0;            // table-top height in B, m
  double table_margin_m = 0.004;     // a point this close to the table is table (depth noise, bevels)
  int min_pixels = 60;               // smaller components are noise
  // Only points above the workspace square (centre, half-size) count; others are ignored.
  Eigen::Vector2d workspace_centre_B{0.75, 0.0};
  double workspace_half_size_m = 0.2;
};

// Detects proto-objects in a wrist frame seen from camera pose X_BC. Components are sorted by
// image position (row-major order of their first pixel) so the result is deterministic.
std::vector<ProtoObject> DetectProtoObjects(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                                            const ProtoObjectOptions& options);

}  // namespace irl::agent::perception
