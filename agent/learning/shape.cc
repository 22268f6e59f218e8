// The torch-free parts of affordance_learner.h: shape, label map, augmentation, loss on arrays,
// grasp from the map. Pinhole maths as in agent/geometry/camera_geometry.h (same conventions); it
// is re-stated here (three lines) so that irl_learning does not link irl_agent, which will link
// irl_learning.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "agent/learning/affordance_learner.h"

namespace irl::agent::learning {
namespace {

Eigen::Vector3d Deproject(double u, double v, double depth_m, const io::Intrinsics& k) {
  return Eigen::Vector3d((u - k.cx) / k.fx * depth_m, (v - k.cy) / k.fy * depth_m, depth_m);
}

double NormaliseHalfTurn(double a) {  // to (-pi/2, pi/2]
  a = std::remainder(a, M_PI);        // [-pi/2, pi/2]
  if (a <= -M_PI / 2.0) a += M_PI;
  return a;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

int ShapeImage::ObjectPixels() const {
  int n = 0;
  for (std::uint8_t p : pixels) n += p != 0;
  return n;
}

Eigen::Vector2d ShapeImage::CropToImage(double col, double row) const {
  const double half = (stride - 1) / 2.0;
  return {origin_u + col * stride + half, origin_v + row * stride + half};
}

Eigen::Vector2d ShapeImage::ImageToCrop(double u, double v) const {
  const double half = (stride - 1) / 2.0;
  return {(u - origin_u - half) / stride, (v - origin_v - half) / stride};
}

int LabelMap::Count(int label) const {
  int n = 0;
  for (std::int8_t l : labels) n += l == label;
  return n;
}

std::vector<int> ComponentIds(const std::vector<std::uint8_t>& pixels, int n, std::vector<int>* sizes_out) {
  if (n < 0 || pixels.size() != static_cast<std::size_t>(n) * n)
    throw std::invalid_argument("ComponentIds: mask is not n x n");
  std::vector<int> comp(static_cast<std::size_t>(n) * n, -1);  // component id per pixel, -1 = off the mask
  std::vector<int> sizes;
  std::vector<int> stack;
  for (int i = 0; i < n * n; ++i) {
    if (!pixels[i] || comp[i] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    int sz = 0;
    stack.push_back(i);
    comp[i] = id;
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      ++sz;
      const int r = j / n, c = j % n;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || rr >= n || cc < 0 || cc >= n) continue;
          const int q = rr * n + cc;
          if (pixels[q] && comp[q] < 0) {
            comp[q] = id;
            stack.push_back(q);
          }
        }
    }
    sizes.push_back(sz);
  }
  if (sizes_out) *sizes_out = std::move(sizes);
  return comp;
}

std::vector<int> OutsideLargestComponent(const std::vector<std::uint8_t>& pixels, int n) {
  if (n < 0 || pixels.size() != static_cast<std::size_t>(n) * n)
    throw std::invalid_argument("OutsideLargestComponent: mask is not n x n");
  std::vector<int> sizes;
  const std::vector<int> comp = ComponentIds(pixels, n, &sizes);
  std::vector<int> outside;
  if (sizes.size() <= 1) return outside;
  const int best = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (int i = 0; i < n * n; ++i)
    if (comp[i] != best) outside.push_back(i);
  return outside;
}

ShapeImage ShapeFromDepth(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                          const ShapeOptions& options, const std::optional<Eigen::Vector2d>& centre_px) {
  const io::Intrinsics& k = frame.intrinsics;
  const int w = k.width, h = k.height;
  if (w <= 0 || h <= 0 || frame.depth.size() != static_cast<std::size_t>(w) * h || k.fx <= 0 || k.fy <= 0)
    throw std::invalid_argument("ShapeFromDepth: invalid depth frame (size or intrinsics)");
  if (options.size <= 0 || options.stride <= 0)
    throw std::invalid_argument("ShapeFromDepth: size and stride must be positive");

  // Full-resolution object mask, and the table depth at the image centre for the pixel pitch.
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
  double sum_u = 0, sum_v = 0;
  long count = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float d = frame.depth[static_cast<std::size_t>(v) * w + u];
      if (!(d > 0.0f)) continue;
      const Eigen::Vector3d p_B = X_BC * Deproject(u, v, d, k);
      if (p_B.z() - options.table_z_B > options.table_margin_m) {
        mask[static_cast<std::size_t>(v) * w + u] = 1;
        sum_u += u;
        sum_v += v;
        ++count;
      }
    }
  }
  Eigen::Vector2d centre;
  if (centre_px) centre = *centre_px;
  else if (count > 0) centre = {sum_u / count, sum_v / count};
  else centre = {k.cx, k.cy};

  ShapeImage shape;
  shape.size = options.size;
  shape.stride = options.stride;
  const int window = options.size * options.stride;
  shape.origin_u = static_cast<int>(std::lround(centre.x() - (window - 1) / 2.0));
  shape.origin_v = static_cast<int>(std::lround(centre.y() - (window - 1) / 2.0));
  // Pixel pitch on the table plane: distance between the table points of two neighbouring
  // crop pixels at the crop centre (ray-plane intersection).
  {
    const Eigen::Vector2d c_img = shape.CropToImage((options.size - 1) / 2.0, (options.size - 1) / 2.0);
    auto table_point = [&](double u, double v) -> std::optional<Eigen::Vector3d> {
      const Eigen::Vector3d dir_B = X_BC.linear() * Deproject(u, v, 1.0, k);
      if (std::abs(dir_B.z()) < 1e-9) return std::nullopt;
      const double t = (options.table_z_B - X_BC.translation().z()) / dir_B.z();
      if (t <= 0) return std::nullopt;
      return X_BC.translation() + t * dir_B;
    };
    const auto a = table_point(c_img.x(), c_img.y());
    const auto b = table_point(c_img.x() + options.stride, c_img.y());
    shape.metres_per_px = (a && b) ? (*b - *a).norm() : 0.0025;
  }
  shape.pixels.assign(static_cast<std::size_t>(options.size) * options.size, 0);
  const int s = options.stride;
  for (int row = 0; row < options.size; ++row) {
    for (int col = 0; col < options.size; ++col) {
      int on = 0;
      for (int dv = 0; dv < s; ++dv) {
        const int v = shape.origin_v + row * s + dv;
        if (v < 0 || v >= h) continue;
        for (int du = 0; du < s; ++du) {
          const int u = shape.origin_u + col * s + du;
          if (u < 0 || u >= w) continue;
          on += mask[static_cast<std::size_t>(v) * w + u];
        }
      }
      shape.pixels[static_cast<std::size_t>(row) * options.size + col] = 2 * on >= s * s ? 1 : 0;
    }
  }
  if (options.keep_largest_component)
    for (int i : OutsideLargestComponent(shape.pixels, options.size)) shape.pixels[i] = 0;
  return shape;
}

// ---------------------------------------------------------------------------------------------

FingertipGesture GestureFromBase(const Eigen::Vector3d& thumb_B, const Eigen::Vector3d& index_B,
                                 bool authorised, const io::Intrinsics& k, const Eigen::Isometry3d& X_BC) {
  const Eigen::Isometry3d X_CB = X_BC.inverse();
  auto project = [&](const Eigen::Vector3d& p_B) {
    const Eigen::Vector3d p_C = X_CB * p_B;
    if (!(p_C.z() > 0)) throw std::invalid_argument("GestureFromBase: fingertip behind the camera");
    return Eigen::Vector2d(k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy);
  };
  FingertipGesture g;
  g.thumb_px = project(thumb_B);
  g.index_px = project(index_B);
  g.authorised = authorised;
  return g;
}

LabelMap MakeLabelMap(const ShapeImage& shape, const std::vector<FingertipGesture>& gestures,
                      const LabelOptions& options) {
  if (shape.size <= 0 || shape.pixels.size() != static_cast<std::size_t>(shape.size) * shape.size)
    throw std::invalid_argument("MakeLabelMap: invalid shape");
  if (!(shape.metres_per_px > 0)) throw std::invalid_argument("MakeLabelMap: shape.metres_per_px must be > 0");
  LabelMap map;
  map.size = shape.size;
  map.labels.assign(shape.pixels.size(), 0);
  const double r = options.radius_m / shape.metres_per_px;  // crop pixels
  for (const FingertipGesture& g : gestures) {
    const Eigen::Vector2d a = shape.ImageToCrop(g.thumb_px.x(), g.thumb_px.y());
    const Eigen::Vector2d b = shape.ImageToCrop(g.index_px.x(), g.index_px.y());
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    for (int row = 0; row < shape.size; ++row) {
      for (int col = 0; col < shape.size; ++col) {
        const std::size_t i = static_cast<std::size_t>(row) * shape.size + col;
        if (!shape.pixels[i]) continue;
        const Eigen::Vector2d p(col, row);
        const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        if ((p - (a + t * ab)).norm() > r) continue;
        if (g.authorised) {
          if (map.labels[i] == 0) map.labels[i] = 1;
        } else {
          map.labels[i] = -1;  // prohibited wins
        }
      }
    }
  }
  return map;
}

// ---------------------------------------------------------------------------------------------

TrainingExample Transform(const TrainingExample& ex, double angle_rad, double dx_px, double dy_px) {
  const int n = ex.shape.size;
  TrainingExample out = ex;
  std::fill(out.shape.pixels.begin(), out.shape.pixels.end(), 0);
  std::fill(out.labels.labels.begin(), out.labels.labels.end(), 0);
  const double c = (n - 1) / 2.0;
  const double ca = std::cos(angle_rad), sa = std::sin(angle_rad);
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      // Source = R(-angle) (p - c - t) + c (nearest neighbour).
      const double x = col - c - dx_px, y = row - c - dy_px;
      const double sx = ca * x + sa * y + c, sy = -sa * x + ca * y + c;
      const int icol = static_cast<int>(std::lround(sx)), irow = static_cast<int>(std::lround(sy));
      if (icol < 0 || icol >= n || irow < 0 || irow >= n) continue;
      const std::size_t src = static_cast<std::size_t>(irow) * n + icol;
      const std::size_t dst = static_cast<std::size_t>(row) * n + col;
      out.shape.pixels[dst] = ex.shape.pixels[src];
      out.labels.labels[dst] = ex.labels.labels[src];
    }
  }
  return out;
}

TrainingExample Augment(const TrainingExample& ex, const AugmentOptions& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double angle = o.rotate ? 2.0 * M_PI * unit(rng) : 0.0;
  const double dx = o.max_translation_px * (2.0 * unit(rng) - 1.0);
  const double dy = o.max_translation_px * (2.0 * unit(rng) - 1.0);
  TrainingExample out = Transform(ex, angle, dx, dy);
  const int n = out.shape.size;
  const int erasures = o.max_erasures > 0 ? static_cast<int>(unit(rng) * (o.max_erasures + 1)) : 0;
  for (int e = 0; e < erasures; ++e) {
    // Centred on a random object pixel, so that erasing changes the shape.
    std::vector<int> on;
    for (int i = 0; i < n * n; ++i)
      if (out.shape.pixels[i]) on.push_back(i);
    if (on.empty()) break;
    const int centre = on[std::min<std::size_t>(on.size() - 1, static_cast<std::size_t>(unit(rng) * on.size()))];
    const int span = o.erase_max_px - o.erase_min_px + 1;
    const int ew = o.erase_min_px + std::min(span - 1, static_cast<int>(unit(rng) * span));
    const int eh = o.erase_min_px + std::min(span - 1, static_cast<int>(unit(rng) * span));
    const int r0 = centre / n - eh / 2, c0 = centre % n - ew / 2;
    for (int r = std::max(0, r0); r < std::min(n, r0 + eh); ++r)
      for (int c = std::max(0, c0); c < std::min(n, c0 + ew); ++c) {
        out.shape.pixels[static_cast<std::size_t>(r) * n + c] = 0;
        out.labels.labels[static_cast<std::size_t>(r) * n + c] = 0;
      }
  }
  return out;
}

std::vector<TrainingExample> AugmentEpoch(const std::vector<TrainingExample>& examples, int per_demonstration,
                                          const AugmentOptions& options, std::mt19937_64& rng) {
  if (examples.empty() || per_demonstration <= 0)
    throw std::invalid_argument("AugmentEpoch: needs a demonstration and a positive per_demonstration");
  const std::size_t count = examples.size() * static_cast<std::size_t>(per_demonstration);
  std::vector<TrainingExample> tuples;
  tuples.reserve(count);
  for (std::size_t k = 0; k < count; ++k) tuples.push_back(Augment(examples[k % examples.size()], options, rng));
  return tuples;
}

// ---------------------------------------------------------------------------------------------

GraspPixel GraspFromMap(const ShapeImage& shape, const GraspMap& map, const GraspFromMapOptions& options) {
  if (map.size != shape.size || map.values.size() != shape.pixels.size())
    throw std::invalid_argument("GraspFromMap: map and shape sizes differ");
  GraspPixel g;
  const int n = shape.size;
  float best = -std::numeric_limits<float>::infinity();
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      if (!shape.at(col, row)) continue;  // table pixels are 0 in G: never the argmax of the object
      const float value = map.at(col, row);
      if (value > best) {
        best = value;
        g.col = col;
        g.row = row;
        g.valid = true;
      }
    }
  if (!g.valid) return g;
  g.value = best;
  g.image_px = shape.CropToImage(g.col, g.row);
  // PCA of the object pixels in the disc around the argmax.
  const int r = options.pca_radius_px;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int m = 0;
  for (int dr = -r; dr <= r; ++dr)
    for (int dc = -r; dc <= r; ++dc) {
      if (dr * dr + dc * dc > r * r) continue;
      const int col = g.col + dc, row = g.row + dr;
      if (col < 0 || col >= n || row < 0 || row >= n || !shape.at(col, row)) continue;
      sx += dc;
      sy += dr;
      sxx += dc * dc;
      syy += dr * dr;
      sxy += dc * dr;
      ++m;
    }
  const double mx = sx / m, my = sy / m;
  const double cxx = sxx / m - mx * mx, cyy = syy / m - my * my, cxy = sxy / m - mx * my;
  g.axis_angle_rad = NormaliseHalfTurn(0.5 * std::atan2(2.0 * cxy, cxx - cyy));
  g.closing_angle_rad = NormaliseHalfTurn(g.axis_angle_rad + M_PI / 2.0);
  return g;
}

io::Grasp ToBaseGrasp(const GraspPixel& pixel, const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                      const GraspHeightOptions& options) {
  if (!pixel.valid) throw std::invalid_argument("ToBaseGrasp: invalid grasp pixel");
  const io::Intrinsics& k = frame.intrinsics;
  const int w = k.width, h = k.height;
  if (w <= 0 || h <= 0 || frame.depth.size() != static_cast<std::size_t>(w) * h)
    throw std::invalid_argument("ToBaseGrasp: invalid depth frame");
  const int u0 = static_cast<int>(std::lround(pixel.image_px.x()));
  const int v0 = static_cast<int>(std::lround(pixel.image_px.y()));
  const int r = options.window_px;
  // Heights above the table plane (m) on the window grown by one pixel: 0 for no return, an
  // out-of-image pixel or a point within the table margin (table).
  const int side = 2 * r + 3;
  std::vector<double> height(static_cast<std::size_t>(side) * side, 0.0);
  std::vector<float> depth_at(height.size(), 0.0f);
  for (int dv = -r - 1; dv <= r + 1; ++dv)
    for (int du = -r - 1; du <= r + 1; ++du) {
      const int u = u0 + du, v = v0 + dv;
      if (u < 0 || u >= w || v < 0 || v >= h) continue;
      const float d = frame.depth[static_cast<std::size_t>(v) * w + u];
      if (!(d > 0.0f)) continue;
      const double z = (X_BC * Deproject(u, v, d, k)).z() - options.table_z_B;
      if (z <= options.table_margin_m) continue;
      const std::size_t i = static_cast<std::size_t>(dv + r + 1) * side + (du + r + 1);
      height[i] = z;
      depth_at[i] = d;
    }
  // Local object top and the depth of the object pixel nearest to the grasp pixel (the surface
  // point under the TCP). Robust (options.robust): a pixel's height is the median of its 3 x 3
  // neighbourhood (table = 0), so an isolated wrong return (speckle) neither raises the top nor
  // anchors (x, y); the anchor is the nearest object pixel whose own height is within
  // outlier_m of that median. Otherwise the raw maximum and the raw nearest object pixel.
  double top = 0.0, depth = 0.0;          // the result (robust, or raw when robust finds nothing)
  double raw_top = 0.0, raw_depth = 0.0;  // the raw rule
  int best_d2 = std::numeric_limits<int>::max(), raw_best_d2 = best_d2;
  double nine[9];
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      const std::size_t i = static_cast<std::size_t>(dv + r + 1) * side + (du + r + 1);
      if (!(depth_at[i] > 0.0f)) continue;  // not an object point
      const int d2 = du * du + dv * dv;
      raw_top = std::max(raw_top, height[i]);
      if (d2 < raw_best_d2) raw_best_d2 = d2, raw_depth = depth_at[i];
      if (!options.robust) continue;
      int m = 0;
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) nine[m++] = height[i + static_cast<std::ptrdiff_t>(a) * side + b];
      std::nth_element(nine, nine + 4, nine + 9);
      const double local = nine[4];
      if (local <= options.table_margin_m) continue;                  // an isolated return
      top = std::max(top, local);
      if (std::abs(height[i] - local) > options.outlier_m) continue;  // a wrong return on the object
      if (d2 < best_d2) best_d2 = d2, depth = depth_at[i];
    }
  if (!options.robust || !(top > 0.0)) top = raw_top;
  if (!options.robust || !(depth > 0.0)) depth = raw_depth;
  if (depth <= 0.0) {  // no object point near: intersect the pixel's ray with the table plane
    const Eigen::Vector3d dir_B = X_BC.linear() * Deproject(pixel.image_px.x(), pixel.image_px.y(), 1.0, k);
    depth = std::abs(dir_B.z()) > 1e-9 ? (options.table_z_B - X_BC.translation().z()) / dir_B.z() : 0.5;
  }
  const Eigen::Vector3d p_B = X_BC * Deproject(pixel.image_px.x(), pixel.image_px.y(), depth, k);
  const double step = 10.0;  // pixels along the closing direction, at the same depth
  const Eigen::Vector3d q_B = X_BC * Deproject(pixel.image_px.x() + step * std::cos(pixel.closing_angle_rad),
                                               pixel.image_px.y() + step * std::sin(pixel.closing_angle_rad),
                                               depth, k);
  io::Grasp g;
  g.x = p_B.x();
  g.y = p_B.y();
  g.z = options.table_z_B + std::max(top / 2.0, options.min_above_table_m);
  g.theta = NormaliseHalfTurn(std::atan2(q_B.y() - p_B.y(), q_B.x() - p_B.x()));
  return g;
}

}  // namespace irl::agent::learning
