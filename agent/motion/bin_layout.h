// The agent's calibrated knowledge of the bin cell (thesis 4.2), as a robot integrator would
// measure and enter it: where the bin is, how high its walls are and where the drop zone is.
// Plain data; frame B = robot base, metres. The runner fills it from the cell's layout, as a
// calibration would.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace irl::agent {

struct BinLayout {
  Eigen::Vector2d centre_B{0.75, 0.0};  // the bin's centre (x, y)
  double floor_z_B = 0.0;               // the bin floor (the table top)
  double inner_half_size_m = 0.15;      // the walls' inner faces are at +-this from the centre
  double wall_height_m = 0.05;          // above the floor
  Eigen::Vector2d drop_zone_B{0.75, -0.32};  // centre of the drop zone, on the table beside the bin
  double drop_height_m = 0.10;          // TCP height above the floor where a part is let go
};

// Whether (x, y) in B lies inside the bin's inner square shrunk by margin_m.
inline bool InsideBin(const BinLayout& bin, const Eigen::Vector2d& p_B, double margin_m = 0.0) {
  const Eigen::Vector2d d = p_B - bin.centre_B;
  const double a = bin.inner_half_size_m - margin_m;
  return d.x() >= -a && d.x() <= a && d.y() >= -a && d.y() <= a;
}

}  // namespace irl::agent
