#include "agent/perception/tag_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "agent/geometry/camera_geometry.h"

namespace irl::agent::perception {
namespace {

// Median of the valid (> 0) depths in a square window around (u, v); 0 if none.
double MedianDepth(const io::RgbdFrame& f, double u, double v, int half) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  const int uc = static_cast<int>(std::lround(u)), vc = static_cast<int>(std::lround(v));
  std::vector<float> d;
  for (int y = std::max(0, vc - half); y <= std::min(h - 1, vc + half); ++y) {
    for (int x = std::max(0, uc - half); x <= std::min(w - 1, uc + half); ++x) {
      const float z = f.depth[static_cast<std::size_t>(y) * w + x];
      if (z > 0.0f && std::isfinite(z)) d.push_back(z);
    }
  }
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

// Intersection of the lines a0-a1 and b0-b1 (the diagonals); the mean of the points if parallel.
Eigen::Vector2d Intersect(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                          const Eigen::Vector2d& b1) {
  const Eigen::Vector2d r = a1 - a0, s = b1 - b0;
  const double den = r.x() * s.y() - r.y() * s.x();
  if (std::abs(den) < 1e-9) return (a0 + a1 + b0 + b1) / 4.0;
  const Eigen::Vector2d q = b0 - a0;
  const double t = (q.x() * s.y() - q.y() * s.x()) / den;
  return a0 + t * r;
}

}  // namespace

TagDetector::TagDetector(const TagDetectorOptions& options) : options_(options) {}

std::vector<TagDetection> TagDetector::Detect(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC) const {
  std::vector<TagDetection> out;
  if (!frame.valid()) return out;
  const io::Intrinsics& k = frame.intrinsics;
  const cv::Mat rgb(k.height, k.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dict, corners, ids, params);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    TagDetection t;
    t.id = ids[i];
    for (int c = 0; c < 4; ++c) t.corners_px[c] = Eigen::Vector2d(corners[i][c].x, corners[i][c].y);
    double min_side = 1e9;
    for (int c = 0; c < 4; ++c) min_side = std::min(min_side, (t.corners_px[c] - t.corners_px[(c + 1) % 4]).norm());
    if (min_side < options_.min_side_px) continue;
    t.centre_px = Intersect(t.corners_px[0], t.corners_px[2], t.corners_px[1], t.corners_px[3]);
    const double z = MedianDepth(frame, t.centre_px.x(), t.centre_px.y(), options_.depth_window_px);
    if (z > 0.0) {
      t.has_position = true;
      t.centre_B = geometry::PixelToBase(t.centre_px.x(), t.centre_px.y(), z, k, X_BC);
      // Corners: the marker's black square lies inside the white border, so depth at the
      // corner pixels is the tag's face; fall back to the centre depth if it is missing.
      std::array<Eigen::Vector3d, 4> c_B;
      for (int c = 0; c < 4; ++c) {
        double zc = MedianDepth(frame, t.corners_px[c].x(), t.corners_px[c].y(), 1);
        if (zc <= 0.0 || std::abs(zc - z) > 0.05) zc = z;
        c_B[c] = geometry::PixelToBase(t.corners_px[c].x(), t.corners_px[c].y(), zc, k, X_BC);
      }
      const Eigen::Vector3d x = (c_B[1] + c_B[2]) - (c_B[0] + c_B[3]);
      const Eigen::Vector3d up = (c_B[0] + c_B[1]) - (c_B[3] + c_B[2]);
      if (x.norm() > 1e-9) t.x_axis_B = x.normalized();
      if (up.norm() > 1e-9) t.up_axis_B = up.normalized();
    }
    out.push_back(t);
  }
  std::sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) {
    if (a.id != b.id) return a.id < b.id;
    if (a.centre_px.y() != b.centre_px.y()) return a.centre_px.y() < b.centre_px.y();
    return a.centre_px.x() < b.centre_px.x();
  });
  return out;
}

}  // namespace irl::agent::perception
