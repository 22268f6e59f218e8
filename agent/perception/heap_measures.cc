#include "agent/perception/heap_measures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace irl::agent::perception {

std::vector<HeapBlob> HeapBlobs(const Heightmap& map, const HeapBlobOptions& options) {
  const int n = map.spec.cells;
  std::vector<int> label(static_cast<std::size_t>(n) * n, 0);  // 0 = not a part cell or not yet seen
  auto part = [&](int r, int c) {
    if (map.at(r, c) <= options.min_height_m) return false;
    const Eigen::Vector2d d = map.CellCentre(r, c) - map.spec.centre_B;
    return std::abs(d.x()) <= options.region_half_size_m && std::abs(d.y()) <= options.region_half_size_m;
  };
  std::vector<HeapBlob> out;
  std::vector<int> stack;
  int next = 0;
  for (int r0 = 0; r0 < n; ++r0) {
    for (int c0 = 0; c0 < n; ++c0) {
      if (label[static_cast<std::size_t>(r0) * n + c0] != 0 || !part(r0, c0)) continue;
      ++next;
      HeapBlob blob;
      Eigen::Vector2d sum(0, 0);
      stack.assign(1, r0 * n + c0);
      label[static_cast<std::size_t>(r0) * n + c0] = next;
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const int r = i / n, c = i % n;
        ++blob.cells;
        sum += map.CellCentre(r, c);
        blob.max_height_m = std::max(blob.max_height_m, static_cast<double>(map.at(r, c)));
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const int rr = r + dr, cc = c + dc;
            if (rr < 0 || rr >= n || cc < 0 || cc >= n) continue;
            int& l = label[static_cast<std::size_t>(rr) * n + cc];
            if (l != 0 || !part(rr, cc)) continue;
            l = next;
            stack.push_back(rr * n + cc);
          }
        }
      }
      if (blob.cells < options.min_cells) continue;
      blob.centroid_B = sum / blob.cells;
      out.push_back(blob);
    }
  }
  return out;
}

double Dispersion(const std::vector<HeapBlob>& blobs) {
  if (blobs.size() < 2) return 0.0;
  Eigen::Vector2d mean(0, 0);
  for (const HeapBlob& b : blobs) mean += b.centroid_B;
  mean /= static_cast<double>(blobs.size());
  double sum = 0.0;
  for (const HeapBlob& b : blobs) sum += (b.centroid_B - mean).norm();
  return sum / static_cast<double>(blobs.size());
}

double Dispersion(const Heightmap& map, const HeapBlobOptions& options) { return Dispersion(HeapBlobs(map, options)); }

int ChangedCells(const Heightmap& before, const Heightmap& after, const ImageChangeOptions& options) {
  if (before.spec.cells != after.spec.cells || before.spec.pixel_m != after.spec.pixel_m ||
      before.spec.centre_B != after.spec.centre_B || before.height_m.size() != after.height_m.size()) {
    throw std::invalid_argument("image change: the two heightmaps do not have the same grid");
  }
  int changed = 0;
  for (std::size_t i = 0; i < before.height_m.size(); ++i) {
    const double d = std::abs(static_cast<double>(after.height_m[i]) - before.height_m[i]);
    if (d > options.min_change_m && d < options.max_change_m) ++changed;
  }
  return changed;
}

bool ImageChanged(const Heightmap& before, const Heightmap& after, const ImageChangeOptions& options) {
  return ChangedCells(before, after, options) * before.spec.pixel_m * before.spec.pixel_m > options.min_changed_area_m2;
}

}  // namespace irl::agent::perception
