// Rendered depth of the bare table top at the observation pose is within 1 mm of its true
// distance along the optical axis, at the image centre and at the four corners.
#include <gtest/gtest.h>

#include "agent/agent.h"
#include "agent/geometry/robot_model.h"
#include "sim/ground_truth.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

class DepthTest : public ::testing::Test {
 protected:
  void SetUp() override {
    WorldSpec spec;
    spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
    agent::AgentConfig config;
    config.urdf_path = irl::test_support::AssetsDir() + "/robot/ur10e.urdf";
    config.workspace_centre_B = Eigen::Vector3d(kWorkspaceCentreX, kWorkspaceCentreY, 0.0);
    const agent::geometry::RobotModel robot(config.urdf_path);
    spec.initial_joints = agent::ObservationPose(robot, config);
    world_ = World::Create(spec);
    state_ = std::make_unique<SimState>(*world_);
    RefreshKinematics(*world_, *state_);
  }
  std::unique_ptr<const World> world_;
  std::unique_ptr<SimState> state_;
};

TEST_F(DepthTest, BareTableDepthWithinOneMillimetre) {
  Renderer renderer(*world_);
  const io::RgbdFrame f = renderer.Render(*state_, world_->wrist_camera(), "wrist");
  ASSERT_TRUE(f.valid());
  const Eigen::Isometry3d X_WC = CameraPose(*world_, *state_, world_->wrist_camera());
  // MuJoCo camera frame: looks along -z. Distance along the optical axis to the plane
  // z = table top, for the ray through pixel (u, v).
  const Eigen::Vector3d axis = -X_WC.linear().col(2);
  const Eigen::Vector3d right = X_WC.linear().col(0), up = X_WC.linear().col(1);
  const io::Intrinsics& k = f.intrinsics;
  const int w = k.width, h = k.height;
  for (auto [u, v] : std::vector<std::pair<int, int>>{{w / 2, h / 2}, {0, 0}, {w - 1, 0}, {0, h - 1}, {w - 1, h - 1}}) {
    // Ray direction for pixel centre (u, v) with image y down.
    const Eigen::Vector3d ray = axis + right * ((u - k.cx) / k.fx) - up * ((v - k.cy) / k.fy);
    const double s = (kTableTopZ - X_WC.translation().z()) / ray.z();  // ray parameter
    const double true_depth = s;  // ray has unit component along the axis
    const double measured = f.depth[static_cast<std::size_t>(v) * w + u];
    EXPECT_NEAR(measured, true_depth, 1e-3) << "pixel (" << u << ", " << v << ")";
  }
}

TEST_F(DepthTest, ObservationPoseLooksStraightDownFromTheDocumentedHeight) {
  const Eigen::Isometry3d X_WC = CameraPose(*world_, *state_, world_->wrist_camera());
  const Eigen::Vector3d axis = -X_WC.linear().col(2);
  EXPECT_NEAR(axis.z(), -1.0, 1e-6);
  EXPECT_NEAR(X_WC.translation().z() - kTableTopZ, 0.55, 1e-6);
}

TEST_F(DepthTest, WholeWorkspaceIsInView) {
  // The four corners of the 30 cm x 30 cm workspace project inside the wrist image.
  const io::Intrinsics k = world_->CameraIntrinsics(world_->wrist_camera());
  const Eigen::Isometry3d X_CW = CameraPose(*world_, *state_, world_->wrist_camera()).inverse();
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d p_W(kWorkspaceCentreX + sx * kWorkspaceHalfSize,
                                kWorkspaceCentreY + sy * kWorkspaceHalfSize, kTableTopZ);
      const Eigen::Vector3d p = X_CW * p_W;  // MuJoCo camera frame
      const double u = k.cx + k.fx * (p.x() / -p.z());
      const double v = k.cy - k.fy * (p.y() / -p.z());
      EXPECT_GT(u, 0.0);
      EXPECT_LT(u, k.width - 1.0);
      EXPECT_GT(v, 0.0);
      EXPECT_LT(v, k.height - 1.0);
    }
  }
}

}  // namespace
}  // namespace irl::sim
