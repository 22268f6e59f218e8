#include "agent/perception/heightmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agent/geometry/camera_geometry.h"

namespace irl::agent::perception {
namespace {

void CheckSpec(const HeightmapSpec& spec) {
  if (!(spec.pixel_m > 0.0) || spec.cells <= 0 || !(spec.max_height_m > 0.0)) {
    throw std::invalid_argument("heightmap: pixel_m, cells and max_height_m must be > 0");
  }
}

}  // namespace

Eigen::Vector2d Heightmap::CellCentre(double row, double col) const {
  const double half = spec.extent_m() / 2;
  return {spec.centre_B.x() - half + (col + 0.5) * spec.pixel_m, spec.centre_B.y() - half + (row + 0.5) * spec.pixel_m};
}

bool Heightmap::CellOf(const Eigen::Vector2d& p_B, int* row, int* col) const {
  const double half = spec.extent_m() / 2;
  const double c = std::floor((p_B.x() - spec.centre_B.x() + half) / spec.pixel_m);
  const double r = std::floor((p_B.y() - spec.centre_B.y() + half) / spec.pixel_m);
  if (!(c >= 0 && c < spec.cells && r >= 0 && r < spec.cells)) return false;
  *row = static_cast<int>(r);
  *col = static_cast<int>(c);
  return true;
}

Heightmap EmptyHeightmap(const HeightmapSpec& spec) {
  CheckSpec(spec);
  Heightmap map;
  map.spec = spec;
  map.height_m.assign(static_cast<std::size_t>(spec.cells) * spec.cells, 0.0f);
  return map;
}

Heightmap HeightmapFromDepth(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC, const HeightmapSpec& spec) {
  CheckSpec(spec);
  if (!frame.valid()) throw std::invalid_argument("heightmap: the depth frame is not valid");
  const int n = spec.cells;
  // Highest point per cell; -1 = no point fell in it.
  std::vector<float> top(static_cast<std::size_t>(n) * n, -1.0f);
  Heightmap map = EmptyHeightmap(spec);
  const io::Intrinsics& k = frame.intrinsics;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double z = frame.depth[static_cast<std::size_t>(v) * k.width + u];
      if (!std::isfinite(z) || !(z > 0.0)) continue;
      const Eigen::Vector3d p = X_BC * geometry::PixelToCamera(u, v, z, k);
      const double h = p.z() - spec.floor_z_B;
      if (h > spec.max_height_m) continue;
      int row = 0, col = 0;
      if (!map.CellOf(p.head<2>(), &row, &col)) continue;
      float& t = top[static_cast<std::size_t>(row) * n + col];
      t = std::max(t, static_cast<float>(std::max(h, 0.0)));
    }
  }
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      float t = top[static_cast<std::size_t>(r) * n + c];
      if (t < 0.0f) {  // the highest neighbour that got a point
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const int rr = r + dr, cc = c + dc;
            if (rr < 0 || rr >= n || cc < 0 || cc >= n) continue;
            t = std::max(t, top[static_cast<std::size_t>(rr) * n + cc]);
          }
        }
      }
      map.at(r, c) = std::max(t, 0.0f);
    }
  }
  return map;
}

}  // namespace irl::agent::perception
