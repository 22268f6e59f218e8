// The rotated views of the bin Q-learner (bin_q_learner.h), as nearest-cell index maps.
//
// Grids are square and row-major, rows along +y, columns along +x; a grid of n cells and a
// canvas of m >= n cells share their centre. The view of rotation k (angle phi = k * 45 deg)
// is the canvas whose +x axis is the world direction phi: canvas cell at offset d' (in cells,
// from the centre) shows the grid cell at offset R(phi) d'. So a push or a jaw axis along the
// view's +x is one along phi in the world.
#pragma once

#include <vector>

namespace irl::agent::learning {

// Rotation k's angle, rad (k * pi / 4).
double BinRotationAngle(int k);

// For every canvas cell (m x m) of rotation k's view, the grid cell (n x n) it shows, or -1
// when that falls outside the grid (floor). Throws std::invalid_argument unless m >= n > 0.
std::vector<int> RotatedViewSource(int n, int m, int k);

// For every grid cell (n x n), the canvas cell of rotation k's view that shows it (always
// inside when m >= n * sqrt(2) + 2). Throws std::invalid_argument unless it is.
std::vector<int> RotatedViewCellOf(int n, int m, int k);

}  // namespace irl::agent::learning
