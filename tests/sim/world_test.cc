#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sim/ground_truth.h"
#include "sim/sim_error.h"
#include "sim/world.h"
#include "sim/world_builder.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

WorldSpec BaseSpec() {
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  return spec;
}

ObjectInstance Box(const std::string& id, double x, double y) {
  ObjectInstance o;
  o.id = id;
  o.model.model = "box";
  PartModel p;
  p.name = "body";
  p.shape = PartShape::kBox;
  p.size = {0.02, 0.03, 0.02};
  p.pos = {0, 0, 0.02};
  p.mass_kg = 0.1;
  o.model.parts = {p};
  o.x = x;
  o.y = y;
  return o;
}

TEST(World, ArmHoldsItsPoseUnderGravity) {
  auto world = World::Create(BaseSpec());
  SimState state(*world);
  for (int i = 0; i < 100; ++i) StepTick(*world, state);  // 2 s
  const io::JointState js = ReadJoints(*world, state);
  for (int j = 0; j < io::kArmDof; ++j) EXPECT_NEAR(js.position[j], world->spec().initial_joints[j], 1e-3);
  EXPECT_NEAR(js.gripper_width_m, 0.085, 1e-4);
  EXPECT_EQ(state.physics_warnings, 0);
}

TEST(World, GripperClosesToZeroWidthWhenEmpty) {
  auto world = World::Create(BaseSpec());
  SimState state(*world);
  io::ArmCommand cmd;
  cmd.position = world->spec().initial_joints;
  cmd.gripper_closing = 1.0;
  ApplyCommand(*world, state, cmd);
  for (int i = 0; i < 50; ++i) StepTick(*world, state);
  EXPECT_LT(ReadJoints(*world, state).gripper_width_m, 1e-3);
}

TEST(World, ObjectsRestOnTheTable) {
  WorldSpec spec = BaseSpec();
  spec.objects = {Box("a", 0.05, 0.0), Box("b", -0.05, 0.1)};
  auto world = World::Create(spec);
  SimState state(*world);
  for (int i = 0; i < 50; ++i) StepTick(*world, state);
  RefreshKinematics(*world, state);
  for (const ObjectIds& o : world->objects()) {
    const Eigen::Vector3d p = BodyPose(*world, state, o.body).translation();
    EXPECT_NEAR(p.z(), kTableTopZ, 2e-3) << o.id;
  }
  const Eigen::Vector3d a = BodyPose(*world, state, world->objects()[0].body).translation();
  EXPECT_NEAR(a.x(), kWorkspaceCentreX + 0.05, 1e-3);
}

TEST(World, MissingRobotFileThrows) {
  WorldSpec spec = BaseSpec();
  spec.robot_mjcf_path = "/nonexistent/robot.xml";
  EXPECT_THROW(World::Create(spec), SimError);
}

TEST(World, MujocoCompileErrorBecomesSimError) {
  try {
    World::FromXml("<mujoco><worldbody><geom type=\"box\" size=\"0.1 0.1 0.1\"/></worldbody></mujoco>", WorldSpec{});
    FAIL() << "a model without the robot was accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("shoulder_pan_joint"), std::string::npos) << e.what();
  }
  EXPECT_THROW(World::FromXml("<mujoco><bad", WorldSpec{}), SimError);
}

TEST(World, GraspForPartPicksTheNarrowDirection) {
  WorldSpec spec = BaseSpec();
  spec.objects = {Box("a", 0.0, 0.0)};
  spec.objects[0].yaw_deg = 90.0;  // the box is 40 mm along its x, 60 mm along its y
  auto world = World::Create(spec);
  SimState state(*world);
  RefreshKinematics(*world, state);
  io::Grasp g;
  double width = 0.0;
  ASSERT_TRUE(GraspForPart(*world, state, 0, "body", &g, &width));
  EXPECT_NEAR(width, 0.04, 1e-6);
  // Rotated by 90°, the box's narrow (x) axis lies along W y: jaws close along ±y.
  EXPECT_NEAR(std::abs(std::sin(g.theta)), 1.0, 1e-6);
  EXPECT_FALSE(GraspForPart(*world, state, 0, "no_such_part", &g, &width));
}

}  // namespace
}  // namespace irl::sim

namespace irl::sim {
namespace {

TEST(World, BrokenRobotFileIsNamedInTheError) {
  const std::string path = ::testing::TempDir() + "/irlbench_broken_robot.xml";
  {
    std::ofstream f(path);
    f << "<mujoco><worldbody><body name=\"base_link\"><geom type=\"box\" size=\"1 1\"/></body>"
         "<!-- CELL --></worldbody></mujoco>";
  }
  WorldSpec spec = BaseSpec();
  spec.robot_mjcf_path = path;
  try {
    World::Create(spec);
    FAIL() << "a broken robot file was accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace irl::sim
