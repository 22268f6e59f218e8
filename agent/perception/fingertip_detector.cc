#include "agent/perception/fingertip_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "agent/geometry/camera_geometry.h"

namespace irl::agent::perception {
namespace {

cv::Mat HueMask(const cv::Mat& hsv, const HueBand& band) {
  cv::Mat mask;
  if (band.hue_lo <= band.hue_hi) {
    cv::inRange(hsv, cv::Scalar(band.hue_lo, band.min_saturation, band.min_value),
                cv::Scalar(band.hue_hi, 255, 255), mask);
  } else {  // wraps through 0 (reds)
    cv::Mat a, b;
    cv::inRange(hsv, cv::Scalar(band.hue_lo, band.min_saturation, band.min_value), cv::Scalar(179, 255, 255), a);
    cv::inRange(hsv, cv::Scalar(0, band.min_saturation, band.min_value), cv::Scalar(band.hue_hi, 255, 255), b);
    mask = a | b;
  }
  return mask;
}

FingertipMarker Locate(const io::RgbdFrame& frame, const cv::Mat& hsv, const Eigen::Isometry3d& X_BC,
                       const HueBand& band, const FingertipDetectorOptions& options) {
  FingertipMarker m;
  const cv::Mat mask = HueMask(hsv, band);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = -1;
  for (int l = 1; l < n; ++l) {  // the largest blob; ties: the first label (row-major order)
    if (stats.at<int>(l, cv::CC_STAT_AREA) < options.min_pixels) continue;
    if (best < 0 || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = l;
  }
  if (best < 0) return m;
  const io::Intrinsics& k = frame.intrinsics;
  const int x0 = stats.at<int>(best, cv::CC_STAT_LEFT), y0 = stats.at<int>(best, cv::CC_STAT_TOP);
  const int x1 = x0 + stats.at<int>(best, cv::CC_STAT_WIDTH) - 1;
  const int y1 = y0 + stats.at<int>(best, cv::CC_STAT_HEIGHT) - 1;
  m.pixels = stats.at<int>(best, cv::CC_STAT_AREA);
  m.centroid_px = Eigen::Vector2d(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
  const int b = options.border_px;
  m.clipped = x0 < b || y0 < b || x1 > k.width - 1 - b || y1 > k.height - 1 - b;
  if (m.clipped) return m;
  std::vector<Eigen::Vector3d> points_C;
  for (int v = y0; v <= y1; ++v) {
    for (int u = x0; u <= x1; ++u) {
      if (labels.at<int>(v, u) != best) continue;
      const float z = frame.depth[static_cast<std::size_t>(v) * k.width + u];
      if (z > 0.0f && std::isfinite(z)) points_C.push_back(geometry::PixelToCamera(u, v, z, k));
    }
  }
  double rms = 0.0;
  const std::optional<Eigen::Vector3d> c = FitSphereKnownRadius(points_C, options.marker_radius_m, &rms);
  if (!c) return m;
  m.visible = true;
  m.fit_rms_m = rms;
  m.p_B = X_BC * *c;
  return m;
}

// Distance from q to the rectangle of half-sizes h centred at c with major axis at yaw.
double DistanceToFootprint(const Eigen::Vector2d& q, const Eigen::Vector2d& c, double yaw, const Eigen::Vector2d& h) {
  const Eigen::Vector2d a(std::cos(yaw), std::sin(yaw)), b(-std::sin(yaw), std::cos(yaw));
  const Eigen::Vector2d d = q - c;
  const double dx = std::max(0.0, std::abs(d.dot(a)) - h.x());
  const double dy = std::max(0.0, std::abs(d.dot(b)) - h.y());
  return std::hypot(dx, dy);
}

}  // namespace

std::optional<Eigen::Vector3d> FitSphereKnownRadius(const std::vector<Eigen::Vector3d>& points_C, double radius_m,
                                                    double* rms_m) {
  if (points_C.size() < 3) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points_C) mean += p;
  mean /= static_cast<double>(points_C.size());
  // The seen cap is on the camera's side: the centre lies behind it along the ray.
  Eigen::Vector3d c = mean + radius_m * mean.normalized();
  for (int it = 0; it < 20; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : points_C) {
      const Eigen::Vector3d d = c - p;
      const double dn = d.norm();
      if (dn < 1e-12) continue;
      const Eigen::Vector3d j = d / dn;  // d(|c - p|)/dc
      const double r = dn - radius_m;
      JtJ += j * j.transpose();
      Jtr += j * r;
    }
    // Levenberg damping: a small cap constrains the centre weakly across the ray.
    JtJ += 1e-9 * Eigen::Matrix3d::Identity() * static_cast<double>(points_C.size());
    const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) break;
    c += step;
    if (step.norm() < 1e-8) break;
  }
  // A fit that ran off (degenerate cap) falls back to the ray through the points' mean.
  if (!c.allFinite() || (c - mean).norm() > 3.0 * radius_m) c = mean + radius_m * mean.normalized();
  if (rms_m) {
    double s = 0.0;
    for (const Eigen::Vector3d& p : points_C) s += std::pow((c - p).norm() - radius_m, 2);
    *rms_m = std::sqrt(s / static_cast<double>(points_C.size()));
  }
  return c;
}

Fingertips DetectFingertips(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                            const FingertipDetectorOptions& options) {
  Fingertips out;
  if (!frame.valid()) return out;
  const io::Intrinsics& k = frame.intrinsics;
  const cv::Mat rgb(k.height, k.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  out.thumb = Locate(frame, hsv, X_BC, options.thumb, options);
  out.index = Locate(frame, hsv, X_BC, options.index, options);
  return out;
}

std::optional<int> PointingTarget(const FingertipMarker& index_tip, const std::vector<ProtoObject>& objects,
                                  const PointingOptions& options) {
  if (!index_tip.visible) return std::nullopt;
  std::optional<int> best;
  double best_d = options.max_distance_m;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ProtoObject& o = objects[i];
    const double top_z = options.table_z_B + o.height_m;
    if (index_tip.p_B.z() > top_z + options.max_height_m) continue;
    const double d = DistanceToFootprint(index_tip.p_B.head<2>(), o.centroid_B.head<2>(), o.yaw_rad, o.extent_m / 2.0);
    if (d <= best_d && (!best || d < best_d)) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

}  // namespace irl::agent::perception
