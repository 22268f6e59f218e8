// sim::GeomSurfaceDistance (sim/ground_truth.h) on one object of four parts, one of each shape
// the library uses (box, cylinder, capsule, sphere), each turned: points given in the geom's
// frame at known distances outside, on and inside its surface.
#include <gtest/gtest.h>

#include <memory>

#include <Eigen/Geometry>

#include "sim/ground_truth.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

PartModel Part(const std::string& name, PartShape shape, std::array<double, 3> size, std::array<double, 3> pos,
               std::array<double, 3> euler_deg) {
  PartModel p;
  p.name = name;
  p.shape = shape;
  p.size = size;
  p.pos = pos;
  p.euler_deg = euler_deg;
  p.mass_kg = 0.05;
  return p;
}

class SurfaceDistance : public ::testing::Test {
 protected:
  void SetUp() override {
    WorldSpec spec;
    spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
    ObjectInstance o;
    o.id = "shapes_1";
    o.model.model = "shapes";
    o.model.parts = {Part("box", PartShape::kBox, {0.02, 0.01, 0.005}, {0.0, 0.0, 0.03}, {10, 20, 30}),
                     Part("cylinder", PartShape::kCylinder, {0.01, 0.02, 0}, {0.1, 0.0, 0.03}, {0, 90, 40}),
                     Part("capsule", PartShape::kCapsule, {0.008, 0.015, 0}, {0.0, 0.1, 0.03}, {30, 0, 0}),
                     Part("sphere", PartShape::kSphere, {0.012, 0, 0}, {0.1, 0.1, 0.03}, {0, 0, 0})};
    o.x = 0.0;
    o.y = 0.0;
    o.yaw_deg = 25.0;
    spec.objects.push_back(o);
    world_ = World::Create(spec);
    state_ = std::make_unique<SimState>(*world_);
    RefreshKinematics(*world_, *state_);
  }
  // Distance of a point given in part p's geom frame.
  double At(int p, const Eigen::Vector3d& local) const {
    const int g = world_->objects()[0].part_geoms[p];
    return GeomSurfaceDistance(*world_, *state_, g, GeomPose(*world_, *state_, g) * local);
  }
  std::unique_ptr<const World> world_;
  std::unique_ptr<SimState> state_;
};

TEST_F(SurfaceDistance, Box) {
  EXPECT_NEAR(At(0, {0.03, 0.0, 0.0}), 0.01, 1e-9);                // off a face
  EXPECT_NEAR(At(0, {0.023, 0.014, 0.0}), 0.005, 1e-9);            // off an edge: 3-4-5
  EXPECT_NEAR(At(0, {0.0, 0.0, 0.0}), -0.005, 1e-9);               // the centre: the nearest face
  EXPECT_NEAR(At(0, {0.02, 0.0, 0.0}), 0.0, 1e-9);                 // on a face
}

TEST_F(SurfaceDistance, Cylinder) {
  EXPECT_NEAR(At(1, {0.0, 0.015, 0.0}), 0.005, 1e-9);              // off the side
  EXPECT_NEAR(At(1, {0.0, 0.0, 0.022}), 0.002, 1e-9);              // off a cap
  EXPECT_NEAR(At(1, {0.013, 0.0, 0.024}), 0.005, 1e-9);            // off the rim: 3-4-5
  EXPECT_NEAR(At(1, {0.0, 0.0, 0.0}), -0.01, 1e-9);                // the centre: the side
}

TEST_F(SurfaceDistance, CapsuleAndSphere) {
  EXPECT_NEAR(At(2, {0.0, 0.012, 0.0}), 0.004, 1e-9);              // off the side
  EXPECT_NEAR(At(2, {0.0, 0.0, 0.025}), 0.002, 1e-9);              // off an end cap
  EXPECT_NEAR(At(3, {0.0, 0.02, 0.0}), 0.008, 1e-9);
  EXPECT_NEAR(At(3, {0.0, 0.0, 0.0}), -0.012, 1e-9);
}

}  // namespace
}  // namespace irl::sim
