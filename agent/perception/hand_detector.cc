#include "agent/perception/hand_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "agent/geometry/camera_geometry.h"

namespace irl::agent::perception {

Hands DetectHands(const io::RgbdFrame& scene, const Eigen::Isometry3d& X_BS, const HandDetectorOptions& options) {
  Hands out;
  if (!scene.valid()) return out;
  const io::Intrinsics& k = scene.intrinsics;
  const int w = k.width, h = k.height;
  const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(scene.rgb.data()));
  cv::Mat hsv, mask;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::inRange(hsv, cv::Scalar(options.skin.hue_lo, options.skin.min_saturation, options.skin.min_value),
              cv::Scalar(options.skin.hue_hi, options.max_saturation, 255), mask);
  // Drop the table plane and everything below it (and pixels without depth).
  std::vector<Eigen::Vector3d> points_C(static_cast<std::size_t>(w) * h, Eigen::Vector3d::Zero());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      std::uint8_t& m = mask.at<std::uint8_t>(v, u);
      if (!m) continue;
      const float z = scene.depth[static_cast<std::size_t>(v) * w + u];
      if (!(z > 0.0f) || !std::isfinite(z)) {
        m = 0;
        continue;
      }
      const Eigen::Vector3d p_C = geometry::PixelToCamera(u, v, z, k);
      if ((X_BS * p_C).z() < options.table_z_B + options.table_margin_m) {
        m = 0;
        continue;
      }
      points_C[static_cast<std::size_t>(v) * w + u] = p_C;
    }
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  for (int l = 1; l < n; ++l) {
    const int area = stats.at<int>(l, cv::CC_STAT_AREA);
    if (area < options.min_pixels) continue;
    const int x0 = stats.at<int>(l, cv::CC_STAT_LEFT), y0 = stats.at<int>(l, cv::CC_STAT_TOP);
    const int x1 = x0 + stats.at<int>(l, cv::CC_STAT_WIDTH), y1 = y0 + stats.at<int>(l, cv::CC_STAT_HEIGHT);
    std::vector<Eigen::Vector3d> pts;
    double sum_z = 0.0;
    for (int v = y0; v < y1; ++v) {
      for (int u = x0; u < x1; ++u) {
        if (labels.at<int>(v, u) != l) continue;
        pts.push_back(points_C[static_cast<std::size_t>(v) * w + u]);
        sum_z += pts.back().z();
      }
    }
    // Apparent radius: the blob's area as a disc at its mean depth.
    const double radius = std::sqrt(area / M_PI) * (sum_z / pts.size()) / std::sqrt(k.fx * k.fy);
    if (radius < options.min_radius_m || radius > options.max_radius_m) continue;
    const std::optional<Eigen::Vector3d> c = FitSphereKnownRadius(pts, options.hand_radius_m);
    if (!c) continue;
    HandBlob b;
    b.pixels = area;
    b.centroid_px = Eigen::Vector2d(centroids.at<double>(l, 0), centroids.at<double>(l, 1));
    b.p_B = X_BS * *c;
    b.radius_m = radius;
    out.blobs.push_back(b);
  }
  std::sort(out.blobs.begin(), out.blobs.end(), [](const HandBlob& a, const HandBlob& b) {
    if (a.p_B.y() != b.p_B.y()) return a.p_B.y() < b.p_B.y();
    return a.pixels > b.pixels;
  });
  if (out.blobs.size() >= 2) {
    // The two largest blobs are the hands; the one with the larger y is the right hand.
    std::vector<HandBlob> by_size = out.blobs;
    std::stable_sort(by_size.begin(), by_size.end(), [](const HandBlob& a, const HandBlob& b) { return a.pixels > b.pixels; });
    const HandBlob& a = by_size[0];
    const HandBlob& b = by_size[1];
    out.left_B = a.p_B.y() < b.p_B.y() ? a.p_B : b.p_B;
    out.right_B = a.p_B.y() < b.p_B.y() ? b.p_B : a.p_B;
  } else if (out.blobs.size() == 1) {
    if (out.blobs[0].p_B.y() > options.midline_y_B) out.right_B = out.blobs[0].p_B;
    else out.left_B = out.blobs[0].p_B;
  }
  return out;
}

}  // namespace irl::agent::perception
