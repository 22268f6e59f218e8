// What the agent measures of a heap on its own heightmaps (agent/perception/heightmap.h), for
// the push rewards of thesis 4.2 (pure functions, no ground truth):
//
// - Proto-objects of the heightmap: 8-connected components of the cells higher than
//   min_height_m above the floor, inside the square of region_half_size_m about the map's
//   centre (the bin's inside: its walls are left out), of at least min_cells cells. Each has
//   its cell count, its centroid in B (the mean of its cell centres) and its highest cell.
// - Dispersion (the thesis's push reward): the mean distance (m) of the proto-objects'
//   centroids from their mean; 0 with fewer than two. Parts pushed apart raise it; a heap
//   that is one component has 0.
// - Image change (the reference's push reward, Zeng et al. 2018, VPG): the cells whose height
//   changed by more than min_change_m (and less than max_change_m, VPG's guard against
//   depth outliers) between two maps; the image changed when their area exceeds
//   min_changed_area_m2. VPG's 0.01 m, 0.3 m and 300 cells of 2 mm (1.2e-3 m^2) are the
//   defaults; the area is in m^2 so that it does not depend on the cell size.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "agent/perception/heightmap.h"

namespace irl::agent::perception {

struct HeapBlobOptions {
  double min_height_m = 0.004;         // lower cells are floor (depth noise, bevels)
  int min_cells = 6;                   // smaller components are noise (6 cells of 2 mm: 24 mm^2)
  double region_half_size_m = 0.145;   // about the map's centre: inside the bin's walls
};

struct HeapBlob {
  int cells = 0;
  Eigen::Vector2d centroid_B{0, 0};  // m
  double max_height_m = 0.0;
};

// Components sorted by their first cell in row-major order (deterministic).
std::vector<HeapBlob> HeapBlobs(const Heightmap& map, const HeapBlobOptions& options = HeapBlobOptions());

// Mean distance of the blobs' centroids from their mean, m (0 for fewer than two blobs).
double Dispersion(const std::vector<HeapBlob>& blobs);
double Dispersion(const Heightmap& map, const HeapBlobOptions& options = HeapBlobOptions());

struct ImageChangeOptions {
  double min_change_m = 0.01;
  double max_change_m = 0.3;
  double min_changed_area_m2 = 300 * 0.002 * 0.002;
};

// Cells whose |after - before| lies in (min_change_m, max_change_m). Throws
// std::invalid_argument if the two maps do not have the same grid.
int ChangedCells(const Heightmap& before, const Heightmap& after, const ImageChangeOptions& options = ImageChangeOptions());
// ChangedCells * pixel_m^2 > min_changed_area_m2.
bool ImageChanged(const Heightmap& before, const Heightmap& after, const ImageChangeOptions& options = ImageChangeOptions());

}  // namespace irl::agent::perception
