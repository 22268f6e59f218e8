#include "agent/learning/gripper_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace irl::agent::learning {
namespace {

Eigen::Vector3d Deproject(double u, double v, double depth_m, const io::Intrinsics& k) {
  return Eigen::Vector3d((u - k.cx) / k.fx * depth_m, (v - k.cy) / k.fy * depth_m, depth_m);
}

void CheckShape(const ShapeImage& shape, const char* what) {
  if (shape.size <= 0 || shape.pixels.size() != static_cast<std::size_t>(shape.size) * shape.size ||
      !(shape.metres_per_px > 0.0) || shape.stride < 1)
    throw std::invalid_argument(std::string(what) + ": invalid shape");
}

void CheckSensed(const SensedHeights& s, const ShapeImage& shape, const char* what) {
  if (s.height_m.size() != shape.pixels.size() || s.missing.size() != shape.pixels.size())
    throw std::invalid_argument(std::string(what) + ": sensed heights and shape sizes differ");
}

}  // namespace

SensedHeights SenseHeights(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC, const ShapeImage& shape,
                           double table_z_B, double table_margin_m) {
  CheckShape(shape, "SenseHeights");
  const io::Intrinsics& k = frame.intrinsics;
  const int w = k.width, h = k.height;
  if (w <= 0 || h <= 0 || frame.depth.size() != static_cast<std::size_t>(w) * h)
    throw std::invalid_argument("SenseHeights: invalid depth frame");
  const int n = shape.size, s = shape.stride;
  SensedHeights out;
  out.height_m.assign(shape.pixels.size(), 0.0f);
  out.missing.assign(shape.pixels.size(), 0.0f);
  std::vector<double> heights;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      heights.clear();
      int seen = 0, missing = 0;
      for (int dv = 0; dv < s; ++dv)
        for (int du = 0; du < s; ++du) {
          const int u = shape.origin_u + col * s + du, v = shape.origin_v + row * s + dv;
          if (u < 0 || u >= w || v < 0 || v >= h) continue;
          ++seen;
          const float d = frame.depth[static_cast<std::size_t>(v) * w + u];
          if (!(d > 0.0f)) {
            ++missing;
            continue;
          }
          const double z = (X_BC * Deproject(u, v, d, k)).z() - table_z_B;
          heights.push_back(z > table_margin_m ? z : 0.0);
        }
      const std::size_t i = static_cast<std::size_t>(row) * n + col;
      if (seen > 0) out.missing[i] = static_cast<float>(static_cast<double>(missing) / seen);
      if (heights.empty()) continue;
      const std::size_t mid = heights.size() / 2;
      std::nth_element(heights.begin(), heights.begin() + mid, heights.end());
      out.height_m[i] = static_cast<float>(heights[mid]);
    }
  return out;
}

double GraspHeightAboveTable(const SensedHeights& sensed, const ShapeImage& shape, const GraspPixel& decision,
                             const GraspHeightOptions& height) {
  CheckShape(shape, "GraspHeightAboveTable");
  CheckSensed(sensed, shape, "GraspHeightAboveTable");
  double top = 0.0;
  if (decision.valid) {
    const int n = shape.size;
    const int r = static_cast<int>(std::lround(static_cast<double>(height.window_px) / shape.stride));
    for (int row = std::max(0, decision.row - r); row <= std::min(n - 1, decision.row + r); ++row)
      for (int col = std::max(0, decision.col - r); col <= std::min(n - 1, decision.col + r); ++col) {
        const std::size_t i = static_cast<std::size_t>(row) * n + col;
        if (shape.pixels[i]) top = std::max(top, static_cast<double>(sensed.height_m[i]));
      }
  }
  return std::max(top / 2.0, height.min_above_table_m);
}

GripperFrame MakeGripperFrame(const ShapeImage& shape, const GraspMap& map, const GraspPixel& decision,
                              const SensedHeights* sensed, const GripperFrameOptions& o) {
  CheckShape(shape, "MakeGripperFrame");
  if (map.size != shape.size || map.values.size() != shape.pixels.size())
    throw std::invalid_argument("MakeGripperFrame: map and shape sizes differ");
  if (sensed) CheckSensed(*sensed, shape, "MakeGripperFrame");
  if (o.size < 2 || !(o.pitch_m > 0.0) || !(o.height_scale_m > 0.0))
    throw std::invalid_argument("MakeGripperFrame: size must be >= 2, pitch_m and height_scale_m > 0");
  const int n = shape.size, S = o.size;
  const double mpp = shape.metres_per_px;
  const Eigen::Vector2d centre = decision.valid ? shape.ImageToCrop(decision.image_px.x(), decision.image_px.y())
                                                : Eigen::Vector2d((n - 1) / 2.0, (n - 1) / 2.0);
  const double angle = decision.valid ? decision.closing_angle_rad : 0.0;
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle)), across(-d.y(), d.x());

  GripperFrame f;
  f.size = S;
  const std::size_t plane = static_cast<std::size_t>(S) * S;
  f.channels.assign(kGripperFrameChannels * plane, 0.0f);
  PadClosing closing;
  if (decision.valid) {
    closing = ClosePads(shape, centre, angle, o.gripper);
    if (closing.feasible) f.pads = closing.pads;
  }
  const double step = o.pitch_m / mpp;  // crop px per frame cell
  const double half = (S - 1) / 2.0;
  for (int j = 0; j < S; ++j)
    for (int i = 0; i < S; ++i) {
      const Eigen::Vector2d q = centre + ((i - half) * d + (j - half) * across) * step;
      const std::size_t cell = static_cast<std::size_t>(j) * S + i;
      if (f.pads) {
        for (const PadPatch& p : *f.pads) {
          const Eigen::Vector2d r = q - p.centre_crop;
          if (std::abs(r.dot(p.closing_dir_crop)) <= p.half_thickness_px &&
              std::abs(r.dot(Eigen::Vector2d(-p.closing_dir_crop.y(), p.closing_dir_crop.x()))) <= p.half_width_px)
            f.channels[3 * plane + cell] = 1.0f;
        }
      }
      const int col = static_cast<int>(std::lround(q.x())), row = static_cast<int>(std::lround(q.y()));
      if (col < 0 || col >= n || row < 0 || row >= n) continue;
      const std::size_t px = static_cast<std::size_t>(row) * n + col;
      if (!shape.pixels[px]) continue;
      f.channels[cell] = 1.0f;
      f.channels[plane + cell] = map.values[px];
      if (sensed)
        f.channels[2 * plane + cell] =
            static_cast<float>(std::clamp(sensed->height_m[px] / o.height_scale_m, 0.0, 1.0));
    }

  // The scalars: the sweep and the chord in crop pixels along d (a) and across it (b).
  const double half_width = 0.5 * o.gripper.pad_width_m / mpp, open = 0.5 * o.gripper.stroke_m / mpp,
               finger = o.gripper.finger_thickness_m / mpp;
  const double extent = 0.5 * (std::abs(d.x()) + std::abs(d.y()));
  if (sensed) {
    f.scalars[0] = 1.0f;
    double top = 0.0, missing = 0.0;
    int under = 0;
    const double lo = closing.feasible ? closing.contact_minus : -open;
    const double hi = closing.feasible ? closing.contact_plus : open;
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col) {
        const Eigen::Vector2d q = Eigen::Vector2d(col, row) - centre;
        const double a = q.dot(d), b = q.dot(across);
        if (std::abs(b) >= half_width + extent || std::abs(a) > open + finger) continue;
        const std::size_t px = static_cast<std::size_t>(row) * n + col;
        missing += sensed->missing[px];
        ++under;
        if (shape.pixels[px] && a + extent >= lo && a - extent <= hi)
          top = std::max(top, static_cast<double>(sensed->height_m[px]));
      }
    const double z = sensed->grasp_z_above_table_m ? *sensed->grasp_z_above_table_m
                                                   : GraspHeightAboveTable(*sensed, shape, decision);
    f.scalars[1] = static_cast<float>(std::clamp((z - top) / o.height_scale_m, -1.0, 1.0));
    f.scalars[2] = under ? static_cast<float>(missing / under) : 0.0f;
  }
  if (closing.feasible)
    f.scalars[3] = static_cast<float>(
        std::clamp((closing.contact_plus - closing.contact_minus) * mpp / o.gripper.stroke_m, 0.0, 1.0));
  else if (closing.blocked)
    f.scalars[3] = 1.0f;
  return f;
}

}  // namespace irl::agent::learning
