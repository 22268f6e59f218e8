// State edits (sim/state_edit.h): the arm teleported and commanded where it is put, the gripper
// opened, free bodies placed at rest and read back, the poisoned velocity MuJoCo rejects.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/ground_truth.h"
#include "sim/sim_error.h"
#include "sim/state_edit.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

WorldSpec BoxSpec() {
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  ObjectInstance o;
  o.id = "box";
  o.model.model = "box";
  PartModel p;
  p.name = "body";
  p.shape = PartShape::kBox;
  p.size = {0.02, 0.03, 0.02};
  p.pos = {0, 0, 0.02};
  p.mass_kg = 0.1;
  o.model.parts = {p};
  spec.objects = {o};
  return spec;
}

TEST(StateEdit, TeleportedArmIsAtRestAndCommandedThere) {
  auto world = World::Create(BoxSpec());
  SimState state(*world);
  io::JointVector q = world->spec().initial_joints;
  q[0] += 0.3;
  q[5] -= 0.2;
  TeleportArm(*world, state, q);
  const io::JointState js = ReadJoints(*world, state);
  for (int j = 0; j < io::kArmDof; ++j) {
    EXPECT_EQ(js.position[j], q[j]);
    EXPECT_EQ(js.velocity[j], 0.0);
  }
  EXPECT_EQ(CommandedArm(*world, state), q);
  Forward(*world, state);
  for (int i = 0; i < 50; ++i) StepTick(*world, state);  // 1 s: the arm holds the pose
  for (int j = 0; j < io::kArmDof; ++j) EXPECT_NEAR(ReadJoints(*world, state).position[j], q[j], 1e-3);
}

TEST(StateEdit, TeleportClipsTheCommandToTheControlRange) {
  auto world = World::Create(BoxSpec());
  SimState state(*world);
  io::JointVector q = world->spec().initial_joints;
  q[2] = 4.0;  // the elbow's ctrlrange is [-pi, pi]
  TeleportArm(*world, state, q);
  EXPECT_EQ(ReadJoints(*world, state).position[2], 4.0);
  EXPECT_NEAR(CommandedArm(*world, state)[2], M_PI, 1e-12);
}

TEST(StateEdit, OpenGripperOpensAClosedGripper) {
  auto world = World::Create(BoxSpec());
  SimState state(*world);
  io::ArmCommand close;
  close.position = world->spec().initial_joints;
  close.gripper_closing = 1.0;
  ApplyCommand(*world, state, close);
  for (int i = 0; i < 50; ++i) StepTick(*world, state);
  ASSERT_LT(ReadJoints(*world, state).gripper_width_m, 1e-3);
  OpenGripper(*world, state);
  EXPECT_EQ(ReadJoints(*world, state).gripper_width_m, 0.085);
  Forward(*world, state);
  for (int i = 0; i < 25; ++i) StepTick(*world, state);  // commanded open: it stays open
  EXPECT_NEAR(ReadJoints(*world, state).gripper_width_m, 0.085, 1e-4);
}

TEST(StateEdit, PlacedObjectIsAtRestWhereItWasPut) {
  auto world = World::Create(BoxSpec());
  SimState state(*world);
  for (int i = 0; i < 10; ++i) StepTick(*world, state);
  const FreePose pose = YawPose(Eigen::Vector3d(kWorkspaceCentreX + 0.05, kWorkspaceCentreY - 0.02, kTableTopZ + 0.001),
                                M_PI / 3);
  EXPECT_EQ(pose[3], std::cos(M_PI / 6));
  EXPECT_EQ(pose[4], 0.0);
  EXPECT_EQ(pose[5], 0.0);
  EXPECT_EQ(pose[6], std::sin(M_PI / 6));
  PlaceObject(*world, state, 0, pose);
  EXPECT_EQ(ObjectPose(*world, state, 0), pose);
  const int dof = world->model()->body_dofadr[world->objects()[0].body];
  for (int k = 0; k < 6; ++k) EXPECT_EQ(state.data()->qvel[dof + k], 0.0);
  Forward(*world, state);
  const Eigen::Isometry3d X = BodyPose(*world, state, world->objects()[0].body);
  EXPECT_NEAR(X.translation().x(), pose[0], 1e-12);
  EXPECT_NEAR(X.translation().z(), pose[2], 1e-12);
  for (int i = 0; i < 50; ++i) StepTick(*world, state);  // it settles on the table
  EXPECT_NEAR(ObjectPose(*world, state, 0)[0], pose[0], 2e-3);
  EXPECT_NEAR(ObjectPose(*world, state, 0)[2], kTableTopZ, 2e-3);
}

TEST(StateEdit, BadObjectIndexIsRejected) {
  auto world = World::Create(BoxSpec());
  SimState state(*world);
  EXPECT_THROW(PlaceObject(*world, state, 1, FreePose{0, 0, 0, 1, 0, 0, 0}), SimError);
  EXPECT_THROW(ObjectPose(*world, state, -1), SimError);
}

TEST(StateEdit, PoisonedVelocityDivergesAtTheNextStep) {
  auto world = World::Create(BoxSpec());
  SimState state(*world);
  StepTick(*world, state);
  EXPECT_FALSE(state.diverged);
  PoisonObjectVelocity(*world, state, 0);
  StepTick(*world, state);
  EXPECT_TRUE(state.diverged);
}

}  // namespace
}  // namespace irl::sim
