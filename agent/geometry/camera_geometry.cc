#include "agent/geometry/camera_geometry.h"

namespace irl::agent::geometry {

Eigen::Vector3d PixelToCamera(double u, double v, double depth_m,
                              const io::Intrinsics& intrinsics) {
  return Eigen::Vector3d((u - intrinsics.cx) / intrinsics.fx * depth_m,
                         (v - intrinsics.cy) / intrinsics.fy * depth_m, depth_m);
}

Eigen::Vector3d PixelToBase(double u, double v, double depth_m, const io::Intrinsics& intrinsics,
                            const Eigen::Isometry3d& X_BC) {
  return X_BC * PixelToCamera(u, v, depth_m, intrinsics);
}

std::optional<Eigen::Vector2d> ProjectToPixel(const Eigen::Vector3d& p_C,
                                              const io::Intrinsics& intrinsics) {
  if (!(p_C.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(intrinsics.fx * p_C.x() / p_C.z() + intrinsics.cx,
                         intrinsics.fy * p_C.y() / p_C.z() + intrinsics.cy);
}

Eigen::Vector3d PixelRay(double u, double v, const io::Intrinsics& intrinsics) {
  return PixelToCamera(u, v, 1.0, intrinsics).normalized();
}

}  // namespace irl::agent::geometry
