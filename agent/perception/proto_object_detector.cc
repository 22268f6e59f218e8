#include "agent/perception/proto_object_detector.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "agent/geometry/camera_geometry.h"

namespace irl::agent::perception {

std::vector<ProtoObject> DetectProtoObjects(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                                            const ProtoObjectOptions& options) {
  std::vector<ProtoObject> out;
  if (!frame.valid()) return out;
  const io::Intrinsics& k = frame.intrinsics;
  const int w = k.width, h = k.height;
  // Back-project every pixel with a depth return; mark those above the table.
  cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(w) * h, Eigen::Vector3d::Zero());
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double z = frame.depth[i];
      if (!(z > 0.0)) continue;
      const Eigen::Vector3d p = X_BC * geometry::PixelToCamera(u, v, z, k);
      points[i] = p;
      const Eigen::Vector2d d = p.head<2>() - options.workspace_centre_B;
      if (std::abs(d.x()) > options.workspace_half_size_m || std::abs(d.y()) > options.workspace_half_size_m) continue;
      if (p.z() > options.table_z_B + options.table_margin_m) mask.at<std::uint8_t>(v, u) = 255;
    }
  }
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  // Accumulate per component (label 0 is the background).
  struct Acc {
    int count = 0;
    Eigen::Vector3d sum{0, 0, 0};
    Eigen::Vector2d sum_px{0, 0};
    double max_z = -1e9;
    std::array<double, 3> rgb{0, 0, 0};
    Eigen::Matrix2d sxx = Eigen::Matrix2d::Zero();
    int first = -1;  // first pixel index in row-major order
  };
  std::vector<Acc> acc(n);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int l = labels.at<int>(v, u);
      if (l == 0) continue;
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      Acc& a = acc[l];
      if (a.first < 0) a.first = static_cast<int>(i);
      ++a.count;
      a.sum += points[i];
      a.sum_px += Eigen::Vector2d(u, v);
      a.max_z = std::max(a.max_z, points[i].z());
      for (int c = 0; c < 3; ++c) a.rgb[c] += frame.rgb[3 * i + c];
      a.sxx += points[i].head<2>() * points[i].head<2>().transpose();
    }
  }
  std::vector<int> order;
  for (int l = 1; l < n; ++l) {
    if (acc[l].count >= options.min_pixels) order.push_back(l);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return acc[a].first < acc[b].first; });
  for (int l : order) {
    const Acc& a = acc[l];
    ProtoObject o;
    o.pixels = a.count;
    o.centroid_px = a.sum_px / a.count;
    o.centroid_B = a.sum / a.count;
    o.height_m = a.max_z - options.table_z_B;
    for (int c = 0; c < 3; ++c) o.mean_rgb[c] = a.rgb[c] / a.count;
    o.bbox_px = {stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                 stats.at<int>(l, cv::CC_STAT_LEFT) + stats.at<int>(l, cv::CC_STAT_WIDTH) - 1,
                 stats.at<int>(l, cv::CC_STAT_TOP) + stats.at<int>(l, cv::CC_STAT_HEIGHT) - 1};
    // Horizontal principal axes of the component's points (the top-down footprint as seen).
    const Eigen::Vector2d mean = o.centroid_B.head<2>();
    const Eigen::Matrix2d cov = a.sxx / a.count - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d major = eig.eigenvectors().col(1);
    double yaw = std::atan2(major.y(), major.x());
    if (yaw <= -M_PI / 2) yaw += M_PI;
    if (yaw > M_PI / 2) yaw -= M_PI;
    o.yaw_rad = yaw;
    const double l1 = std::max(eig.eigenvalues()(1), 0.0), l2 = std::max(eig.eigenvalues()(0), 1e-12);
    o.elongation = std::sqrt(l1 / l2);
    // Extent along the axes: the spread of the points projected on them.
    double lo1 = 1e9, hi1 = -1e9, lo2 = 1e9, hi2 = -1e9;
    double m2 = 0.0, m3 = 0.0;  // central moments along the major axis, m^2 and m^3 (sums)
    const Eigen::Vector2d minor(-major.y(), major.x());
    for (int v = o.bbox_px[1]; v <= o.bbox_px[3]; ++v) {
      for (int u = o.bbox_px[0]; u <= o.bbox_px[2]; ++u) {
        if (labels.at<int>(v, u) != l) continue;
        const Eigen::Vector2d q = points[static_cast<std::size_t>(v) * w + u].head<2>() - mean;
        lo1 = std::min(lo1, q.dot(major));
        hi1 = std::max(hi1, q.dot(major));
        lo2 = std::min(lo2, q.dot(minor));
        hi2 = std::max(hi2, q.dot(minor));
        const double s = q.dot(major);
        m2 += s * s;
        m3 += s * s * s;
      }
    }
    o.extent_m = Eigen::Vector2d(hi1 - lo1, hi2 - lo2);
    m2 /= a.count;
    m3 /= a.count;
    // Orient the axis towards the longer tail: the sign of the third moment along it.
    const double skew = m2 > 0 ? m3 / std::pow(m2, 1.5) : 0.0;
    const Eigen::Vector2d heading = skew >= 0 ? major : Eigen::Vector2d(-major);
    o.heading_rad = std::atan2(heading.y(), heading.x());
    o.axis_skew = std::abs(skew);
    out.push_back(o);
  }
  return out;
}

}  // namespace irl::agent::perception
