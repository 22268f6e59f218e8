#include "agent/learning/shape_axis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace irl::agent::learning {
namespace {

double HalfTurn(double a) {  // to (-pi/2, pi/2]
  a = std::remainder(a, M_PI);
  return a <= -M_PI / 2.0 ? a + M_PI : a;
}

}  // namespace

ShapeAxis MajorAxis(const ShapeImage& shape) {
  const int n = shape.size;
  ShapeAxis axis;
  int seed = -1;
  double nearest = std::numeric_limits<double>::infinity();
  const double c = 0.5 * (n - 1);
  for (int i = 0; i < n * n; ++i) {
    if (!shape.pixels[i]) continue;
    const double d = std::hypot(i % n - c, i / n - c);
    if (d < nearest) {
      nearest = d;
      seed = i;
    }
  }
  if (seed < 0) return axis;
  std::vector<char> seen(static_cast<std::size_t>(n) * n, 0);
  std::vector<int> stack{seed};
  std::vector<int> component;
  seen[seed] = 1;
  double s = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    component.push_back(i);
    const double x = i % n, y = i / n;
    s += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
    const int col = i % n, row = i / n;
    const int next[4][2] = {{col - 1, row}, {col + 1, row}, {col, row - 1}, {col, row + 1}};
    for (const auto& q : next) {
      if (q[0] < 0 || q[1] < 0 || q[0] >= n || q[1] >= n) continue;
      const int j = q[1] * n + q[0];
      if (shape.pixels[j] && !seen[j]) {
        seen[j] = 1;
        stack.push_back(j);
      }
    }
  }
  const double mx = sx / s, my = sy / s;
  const double cxx = sxx / s - mx * mx, cyy = syy / s - my * my, cxy = sxy / s - mx * my;
  const double spread = std::hypot(cxx - cyy, 2.0 * cxy);  // l1 - l2
  axis.valid = true;
  axis.angle_rad = HalfTurn(0.5 * std::atan2(2.0 * cxy, cxx - cyy));
  axis.anisotropy = cxx + cyy > 0 ? spread / (cxx + cyy) : 0.0;
  // The extent along the axis (pixel squares: +-0.5 px beyond the centres), then the two end
  // quarters' pixel counts.
  const Eigen::Vector2d dir(std::cos(axis.angle_rad), std::sin(axis.angle_rad));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i : component) {
    const double t = dir.dot(Eigen::Vector2d(i % n - mx, i / n - my));
    lo = std::min(lo, t - 0.5);
    hi = std::max(hi, t + 0.5);
  }
  axis.half_length_px = 0.5 * (hi - lo);
  axis.middle_crop = Eigen::Vector2d(mx, my) + 0.5 * (lo + hi) * dir;
  double plus = 0, minus = 0;
  for (int i : component) {
    const double t = dir.dot(Eigen::Vector2d(i % n - mx, i / n - my));
    plus += t >= hi - 0.5 * axis.half_length_px;
    minus += t <= lo + 0.5 * axis.half_length_px;
  }
  axis.end_contrast = plus + minus > 0 ? (plus - minus) / (plus + minus) : 0.0;
  return axis;
}

double AxialPosition(const ShapeAxis& axis, const Eigen::Vector2d& crop_px) {
  if (!axis.valid || !(axis.half_length_px > 0)) return 0.0;
  const Eigen::Vector2d dir(std::cos(axis.angle_rad), std::sin(axis.angle_rad));
  const double u = dir.dot(crop_px - axis.middle_crop) / axis.half_length_px;
  return axis.end_contrast < 0 ? -u : u;
}

std::optional<PinchOnAxis> PinchOnShapeAxis(const ShapeImage& shape, const FingertipGesture& gesture) {
  const ShapeAxis axis = MajorAxis(shape);
  if (!axis.valid) return std::nullopt;
  PinchOnAxis p;
  const Eigen::Vector2d d = gesture.index_px - gesture.thumb_px;  // the crop is the image scaled
  if (d.norm() >= 1e-9) p.closing_rad = HalfTurn(std::atan2(d.y(), d.x()) - axis.angle_rad);
  const Eigen::Vector2d mid = 0.5 * (gesture.thumb_px + gesture.index_px);
  p.position = AxialPosition(axis, shape.ImageToCrop(mid.x(), mid.y()));
  return p;
}

}  // namespace irl::agent::learning
