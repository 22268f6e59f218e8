// Proto-objects found by the agent in a rendered wrist frame match the simulator's ground
// truth; the tracker keeps ids across frames. (A test may link the simulator; the agent code
// under test sees only the frame, its own kinematics and the intrinsics.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "agent/agent.h"
#include "agent/geometry/kinematics.h"
#include "agent/perception/proto_object_detector.h"
#include "agent/perception/proto_object_tracker.h"
#include "runner/input/object_library.h"
#include "sim/ground_truth.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::agent::perception {
namespace {

struct Scene {
  std::unique_ptr<const sim::World> world;
  std::unique_ptr<sim::SimState> state;
  io::RgbdFrame frame;
  Eigen::Isometry3d X_BC;
};

Scene RenderScene(const std::vector<std::tuple<std::string, double, double, double>>& objects) {
  const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  sim::WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  for (const auto& [model, x, y, yaw] : objects) {
    sim::ObjectInstance o;
    o.id = model;
    o.model = lib.Load(model);
    o.x = x;
    o.y = y;
    o.yaw_deg = yaw;
    spec.objects.push_back(o);
  }
  AgentConfig config;
  config.urdf_path = irl::test_support::AssetsDir() + "/robot/ur10e.urdf";
  const geometry::RobotModel robot(config.urdf_path);
  spec.initial_joints = ObservationPose(robot, config);
  Scene s;
  s.world = sim::World::Create(spec);
  s.state = std::make_unique<sim::SimState>(*s.world);
  for (int i = 0; i < 25; ++i) sim::StepTick(*s.world, *s.state);  // let the objects settle
  sim::RefreshKinematics(*s.world, *s.state);
  sim::Renderer renderer(*s.world);
  s.frame = renderer.Render(*s.state, s.world->wrist_camera(), "wrist");
  s.X_BC = geometry::ForwardKinematics(robot, sim::ReadJoints(*s.world, *s.state).position, geometry::Frame::kWristCamera);
  return s;
}

TEST(ProtoObjects, ThreeObjectsFoundWhereTheyAre) {
  const Scene s = RenderScene({{"screwdriver", 0.07, 0.06, 30.0}, {"cup", -0.09, 0.08, 0.0},
                               {"pliers", -0.02, -0.09, -60.0}});
  ProtoObjectOptions opt;
  const std::vector<ProtoObject> found = DetectProtoObjects(s.frame, s.X_BC, opt);
  for (const ProtoObject& o : found) {
    RecordProperty("found", std::to_string(o.centroid_B.x()) + "," + std::to_string(o.centroid_B.y()));
  }
  ASSERT_EQ(found.size(), 3u);
  const Eigen::Isometry3d X_BW = sim::BaseInWorld(*s.world, *s.state).inverse();
  for (const sim::ObjectIds& ids : s.world->objects()) {
    // Ground truth: the segment joining the object's two part centres (a proto-object's
    // centroid is that of its visible pixels, so it lies between its parts, nearer the
    // larger one).
    const Eigen::Vector2d p0 = (X_BW * sim::GeomPose(*s.world, *s.state, ids.part_geoms[0]).translation()).head<2>();
    const Eigen::Vector2d p1 = (X_BW * sim::GeomPose(*s.world, *s.state, ids.part_geoms[1]).translation()).head<2>();
    const auto distance = [&](const ProtoObject& o) {
      const Eigen::Vector2d q = o.centroid_B.head<2>();
      const double t = std::clamp((q - p0).dot(p1 - p0) / (p1 - p0).squaredNorm(), 0.0, 1.0);
      return (q - (p0 + t * (p1 - p0))).norm();
    };
    const auto best = std::min_element(found.begin(), found.end(), [&](const ProtoObject& a, const ProtoObject& b) {
      return distance(a) < distance(b);
    });
    EXPECT_LT(distance(*best), 0.01) << ids.id;
    if (ids.id == "cup") {
      EXPECT_NEAR(best->height_m, 0.09, 0.006);
    }
    if (ids.id == "screwdriver") {
      EXPECT_NEAR(best->height_m, 0.028, 0.004);
      EXPECT_GT(best->elongation, 3.0);
      // Its long axis is along the object's x axis, rotated by 30° (B and W are parallel).
      const double err = std::remainder(best->yaw_rad - 30.0 * M_PI / 180.0, M_PI);
      EXPECT_LT(std::abs(err), 5.0 * M_PI / 180.0) << best->yaw_rad;
      EXPECT_GT(best->mean_rgb[0], best->mean_rgb[2]) << "the red handle dominates";
    }
  }
}

TEST(ProtoObjects, BareTableHasNone) {
  const Scene s = RenderScene({});
  EXPECT_TRUE(DetectProtoObjects(s.frame, s.X_BC, ProtoObjectOptions{}).empty());
}

TEST(ProtoObjectTracker, KeepsIdsAndStartsNewOnes) {
  ProtoObjectTracker tracker(0.03, 1);
  ProtoObject a, b, c;
  a.centroid_B = {0.70, 0.00, 0.01};
  b.centroid_B = {0.80, 0.05, 0.01};
  const auto first = tracker.Update({a, b});
  EXPECT_EQ(first, (std::vector<int>{1, 2}));
  a.centroid_B.x() += 0.01;  // moved a little
  c.centroid_B = {0.65, -0.1, 0.01};
  const auto second = tracker.Update({c, a});
  EXPECT_EQ(second, (std::vector<int>{3, 1}));
  tracker.Update({});  // b unseen twice: dropped (max_missed 1)
  const auto third = tracker.Update({b});
  EXPECT_EQ(third, (std::vector<int>{4}));
}

}  // namespace
}  // namespace irl::agent::perception
