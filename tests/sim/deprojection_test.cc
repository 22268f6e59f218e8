// The agent's pixel + depth -> base-frame conversion (its intrinsics, its URDF forward
// kinematics and its hand-eye transform) lands on the simulator's ground truth: the rendered
// top face of a box seen from the observation pose and from a tilted pose.
#include <gtest/gtest.h>

#include "agent/agent.h"
#include "agent/geometry/camera_geometry.h"
#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "sim/ground_truth.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

ObjectInstance Box(double x, double y) {
  ObjectInstance o;
  o.id = "box";
  o.model.model = "box";
  PartModel p;
  p.name = "body";
  p.shape = PartShape::kBox;
  p.size = {0.03, 0.03, 0.025};
  p.pos = {0, 0, 0.025};
  p.mass_kg = 0.2;
  p.rgba = {0.1, 0.2, 0.9, 1.0};
  o.model.parts = {p};
  o.x = x;
  o.y = y;
  return o;
}

void CheckBoxTopCentre(const io::JointVector& q, double box_x, double box_y) {
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  spec.initial_joints = q;
  spec.objects = {Box(box_x, box_y)};
  auto world = World::Create(spec);
  SimState state(*world);
  RefreshKinematics(*world, state);
  Renderer renderer(*world);
  const io::RgbdFrame f = renderer.Render(state, world->wrist_camera(), "wrist");
  ASSERT_TRUE(f.valid());
  // The box's pixels: strongly blue.
  double su = 0, sv = 0;
  int n = 0;
  for (int v = 0; v < f.intrinsics.height; ++v) {
    for (int u = 0; u < f.intrinsics.width; ++u) {
      const std::uint8_t* px = &f.rgb[3 * (static_cast<std::size_t>(v) * f.intrinsics.width + u)];
      if (px[2] > 120 && px[0] < 80 && px[1] < 100) {
        su += u;
        sv += v;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 100) << "box not in view";
  const double u = su / n, v = sv / n;
  const int ui = static_cast<int>(std::lround(u)), vi = static_cast<int>(std::lround(v));
  const double depth = f.depth[static_cast<std::size_t>(vi) * f.intrinsics.width + ui];
  const agent::geometry::RobotModel robot(irl::test_support::AssetsDir() + "/robot/ur10e.urdf");
  const Eigen::Isometry3d X_BC = agent::geometry::ForwardKinematics(robot, q, agent::geometry::Frame::kWristCamera);
  const Eigen::Vector3d p_B = agent::geometry::PixelToBase(ui, vi, depth, f.intrinsics, X_BC);
  // Ground truth: the box top centre, in B.
  const Eigen::Isometry3d X_BW = BaseInWorld(*world, state).inverse();
  const Eigen::Vector3d top_W = BodyPose(*world, state, world->objects()[0].body) * Eigen::Vector3d(0, 0, 0.05);
  const Eigen::Vector3d top_B = X_BW * top_W;
  // The top face is seen from above: the centroid of its pixels is its centre to ~1 px
  // (about 1.1 mm at 0.5 m); in height the depth is exact.
  EXPECT_NEAR(p_B.z(), top_B.z(), 1e-3);
  EXPECT_LT((p_B - top_B).head<2>().norm(), 4e-3) << "deprojected " << p_B.transpose() << " vs " << top_B.transpose();
}

TEST(Deprojection, BoxTopFromTheObservationPose) {
  agent::AgentConfig config;
  config.urdf_path = irl::test_support::AssetsDir() + "/robot/ur10e.urdf";
  config.workspace_centre_B = Eigen::Vector3d(kWorkspaceCentreX, kWorkspaceCentreY, 0.0);
  const agent::geometry::RobotModel robot(config.urdf_path);
  CheckBoxTopCentre(agent::ObservationPose(robot, config), 0.08, -0.05);
}

TEST(Deprojection, BoxTopFromATiltedCamera) {
  agent::AgentConfig config;
  config.urdf_path = irl::test_support::AssetsDir() + "/robot/ur10e.urdf";
  config.workspace_centre_B = Eigen::Vector3d(kWorkspaceCentreX, kWorkspaceCentreY, 0.0);
  const agent::geometry::RobotModel robot(config.urdf_path);
  io::JointVector q = agent::ObservationPose(robot, config);
  q[4] += 0.15;  // tilt the wrist: the optical axis is no longer vertical
  q[3] -= 0.1;
  CheckBoxTopCentre(q, 0.0, 0.0);
}

}  // namespace
}  // namespace irl::sim
