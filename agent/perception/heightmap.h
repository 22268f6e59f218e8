// The agent's top view of the bin (thesis 4.2, after Zeng et al.'s VPG): its own wrist depth
// frame, back-projected into the robot base frame B with its own camera pose (URDF forward
// kinematics + hand-eye), projected straight down onto an orthographic grid of square cells.
// Each cell holds the height (m) of the highest point that falls in it above the floor plane
// z_B = floor_z_B; no simulator ground truth is used.
//
// Grid: `cells` x `cells` cells of pixel_m (m) each, covering the square of side
// cells * pixel_m centred at centre_B. Cell (row r, column c) is the square whose centre is
//   x_B = centre_B.x - extent/2 + (c + 0.5) pixel_m,   y_B = centre_B.y - extent/2 + (r + 0.5) pixel_m:
// columns run along +x_B, rows along +y_B (row-major storage). The default (160 cells of 2 mm,
// 0.32 m) covers the bin's 0.30 m inner square and its walls' 1 cm tops; 2 mm is VPG's cell.
// Heights below the floor are 0; points above max_height_m are ignored (the gripper in view).
// A cell no depth pixel falls in (occlusion shadows, the sparse rim) takes the highest of its
// 8 neighbours that did get a point, else 0, in one pass.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/io/types.h"

namespace irl::agent::perception {

struct HeightmapSpec {
  Eigen::Vector2d centre_B{0.75, 0.0};  // m
  double floor_z_B = 0.0;               // the bin floor (table top) in B, m
  double pixel_m = 0.002;               // cell side, m
  int cells = 160;                      // cells per side
  double max_height_m = 0.3;            // higher points are not the bin's content
  double extent_m() const { return pixel_m * cells; }
};

struct Heightmap {
  HeightmapSpec spec;
  std::vector<float> height_m;  // cells x cells, row-major, metres above the floor
  float at(int row, int col) const { return height_m[static_cast<std::size_t>(row) * spec.cells + col]; }
  float& at(int row, int col) { return height_m[static_cast<std::size_t>(row) * spec.cells + col]; }
  // Centre of cell (row, col) in B's x-y plane, m.
  Eigen::Vector2d CellCentre(double row, double col) const;
  // The cell holding point (x_B, y_B); false if it is outside the grid.
  bool CellOf(const Eigen::Vector2d& p_B, int* row, int* col) const;
};

// An all-zero (empty floor) heightmap of `spec`. Throws std::invalid_argument if the spec is
// not a positive grid.
Heightmap EmptyHeightmap(const HeightmapSpec& spec);

// The heightmap of a wrist frame seen from camera pose X_BC (the agent's own forward kinematics
// at the joints it measured). Depth values that are not finite or not > 0 are skipped. Throws
// std::invalid_argument if the frame is not valid or the spec is not a positive grid.
Heightmap HeightmapFromDepth(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC, const HeightmapSpec& spec);

}  // namespace irl::agent::perception
