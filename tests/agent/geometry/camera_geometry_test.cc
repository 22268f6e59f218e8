#include "agent/geometry/camera_geometry.h"

#include <gtest/gtest.h>

#include <random>

#include "agent/geometry/kinematics.h"
#include "tests/support/build_paths.h"

namespace irl::agent::geometry {
namespace {

io::Intrinsics TestIntrinsics() {
  io::Intrinsics k;
  k.width = 640;
  k.height = 360;
  k.fx = 469.0;
  k.fy = 469.0;
  k.cx = 320.0;
  k.cy = 180.0;
  return k;
}

TEST(CameraGeometryTest, PrincipalPointIsOnTheOpticalAxis) {
  const Eigen::Vector3d p = PixelToCamera(320.0, 180.0, 0.55, TestIntrinsics());
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0, 0, 0.55), 1e-15));
  // +u is +x (right), +v is +y (down).
  const Eigen::Vector3d q = PixelToCamera(320.0 + 469.0, 180.0 + 469.0, 2.0, TestIntrinsics());
  EXPECT_TRUE(q.isApprox(Eigen::Vector3d(2.0, 2.0, 2.0), 1e-15));
}

TEST(CameraGeometryTest, PixelCameraPixelRoundTrip) {
  const io::Intrinsics k = TestIntrinsics();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 640.0), v(0.0, 360.0), z(0.05, 3.0);
  for (int i = 0; i < 200; ++i) {
    const double uu = u(rng), vv = v(rng), zz = z(rng);
    const Eigen::Vector3d p = PixelToCamera(uu, vv, zz, k);
    EXPECT_DOUBLE_EQ(p.z(), zz);
    const auto px = ProjectToPixel(p, k);
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->x(), uu, 1e-9);
    EXPECT_NEAR(px->y(), vv, 1e-9);
    EXPECT_NEAR(PixelRay(uu, vv, k).dot(p.normalized()), 1.0, 1e-12);
  }
  EXPECT_FALSE(ProjectToPixel(Eigen::Vector3d(0.1, 0.1, -0.5), k).has_value());
  EXPECT_FALSE(ProjectToPixel(Eigen::Vector3d(0.1, 0.1, 0.0), k).has_value());
}

TEST(CameraGeometryTest, PixelToBaseUsesTheHandEyeFrame) {
  const RobotModel model(std::string(irl::test_support::AssetsDir()) + "/robot/ur10e.urdf");
  const io::JointVector q = {0.1, -1.4, 1.5, -1.7, -1.5708, 0.3};
  const Eigen::Isometry3d X_BC = ForwardKinematics(model, q, Frame::kWristCamera);
  const io::Intrinsics k = TestIntrinsics();
  const Eigen::Vector3d p_B = PixelToBase(100.0, 250.0, 0.4, k, X_BC);
  const Eigen::Vector3d p_C = X_BC.inverse() * p_B;
  EXPECT_NEAR(p_C.z(), 0.4, 1e-12);
  const auto px = ProjectToPixel(p_C, k);
  ASSERT_TRUE(px.has_value());
  EXPECT_NEAR(px->x(), 100.0, 1e-9);
  EXPECT_NEAR(px->y(), 250.0, 1e-9);
  // Camera centre = flange + R_BF (0, 0.085, 0.06).
  const Eigen::Isometry3d X_BF = ForwardKinematics(model, q, Frame::kFlange);
  EXPECT_TRUE(PixelToBase(320.0, 180.0, 0.0, k, X_BC)
                  .isApprox(X_BF * Eigen::Vector3d(0, 0.085, 0.06), 1e-12));
}

}  // namespace
}  // namespace irl::agent::geometry
