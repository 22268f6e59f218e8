#include "agent/learning/bin_rotation.h"

#include <cmath>
#include <stdexcept>

namespace irl::agent::learning {
namespace {

// Nearest cell index along one axis of a grid of `cells`, for an offset (cells) from its centre.
int NearestCell(double offset, int cells) { return static_cast<int>(std::floor(offset + 0.5 * cells)); }

}  // namespace

double BinRotationAngle(int k) { return k * M_PI / 4.0; }

std::vector<int> RotatedViewSource(int n, int m, int k) {
  if (n <= 0 || m < n) throw std::invalid_argument("RotatedViewSource: need a canvas at least as large as the grid");
  const double c = std::cos(BinRotationAngle(k)), s = std::sin(BinRotationAngle(k));
  std::vector<int> src(static_cast<std::size_t>(m) * m, -1);
  for (int r = 0; r < m; ++r) {
    for (int q = 0; q < m; ++q) {
      const double u = q + 0.5 - 0.5 * m, v = r + 0.5 - 0.5 * m;  // canvas offset, cells
      const int col = NearestCell(c * u - s * v, n), row = NearestCell(s * u + c * v, n);
      if (row >= 0 && row < n && col >= 0 && col < n) src[static_cast<std::size_t>(r) * m + q] = row * n + col;
    }
  }
  return src;
}

std::vector<int> RotatedViewCellOf(int n, int m, int k) {
  if (n <= 0 || m < n * std::sqrt(2.0) + 2)
    throw std::invalid_argument("RotatedViewCellOf: the canvas must hold the grid in every rotation");
  const double c = std::cos(BinRotationAngle(k)), s = std::sin(BinRotationAngle(k));
  std::vector<int> at(static_cast<std::size_t>(n) * n);
  for (int r = 0; r < n; ++r) {
    for (int q = 0; q < n; ++q) {
      const double u = q + 0.5 - 0.5 * n, v = r + 0.5 - 0.5 * n;  // grid offset, cells
      const int col = NearestCell(c * u + s * v, m), row = NearestCell(-s * u + c * v, m);  // R(-phi)
      at[static_cast<std::size_t>(r) * n + q] = row * m + col;
    }
  }
  return at;
}

}  // namespace irl::agent::learning
