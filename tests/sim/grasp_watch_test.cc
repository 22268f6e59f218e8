// The grasp watch (sim/grasp_watch.h): the held threshold, the rise since the start, and the
// pad contacts per part of a ball squeezed between the pads of the arm's initial pose.
#include <gtest/gtest.h>

#include "sim/grasp_watch.h"
#include "sim/ground_truth.h"
#include "sim/state_edit.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

constexpr double kBallRadiusM = 0.03;

// A ball (one part, "ball") parked on the table, away from the gripper.
WorldSpec BallSpec() {
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  ObjectInstance o;
  o.id = "ball";
  o.model.model = "ball";
  PartModel p;
  p.name = "ball";
  p.shape = PartShape::kSphere;
  p.size = {kBallRadiusM, 0, 0};
  p.pos = {0, 0, kBallRadiusM};
  p.mass_kg = 0.05;
  o.model.parts = {p};
  o.x = 0.2;
  o.y = 0.2;
  spec.objects = {o};
  return spec;
}

// The arm holding its initial pose, the gripper commanded to `closing` (0 open .. 1 closed).
io::ArmCommand Command(const World& world, double closing) {
  io::ArmCommand c;
  c.position = world.spec().initial_joints;
  c.gripper_closing = closing;
  return c;
}

// The ball's origin so that its centre is midway between the pads, shifted by dz (m, +z_W).
FreePose BetweenPads(const World& world, SimState& state, double dz) {
  RefreshKinematics(world, state);
  const Eigen::Vector3d mid = 0.5 * (GeomPose(world, state, world.left_pad_geom()).translation() +
                                     GeomPose(world, state, world.right_pad_geom()).translation());
  return {mid.x(), mid.y(), mid.z() - kBallRadiusM + dz, 1, 0, 0, 0};
}

TEST(GraspWatch, HeldNeedsTheRiseAndAPad) {
  EXPECT_TRUE(IsHeld(kHeldMinRiseM, true));
  EXPECT_TRUE(IsHeld(0.05, true));
  EXPECT_FALSE(IsHeld(kHeldMinRiseM - 1e-9, true));
  EXPECT_FALSE(IsHeld(0.05, false));
}

TEST(GraspWatch, RiseIsTheHeightSinceTheStart) {
  auto world = World::Create(BallSpec());
  SimState state(*world);
  GraspWatch watch;
  RefreshKinematics(*world, state);
  const double z0 = BodyPose(*world, state, world->objects()[0].body).translation().z();
  EXPECT_EQ(watch.Rise(*world, state, 0), z0);  // never started: the height itself
  watch.Start(*world, state);
  EXPECT_EQ(watch.Rise(*world, state, 0), 0.0);
  FreePose p = ObjectPose(*world, state, 0);
  p[2] += 0.04;
  PlaceObject(*world, state, 0, p);
  Forward(*world, state);
  EXPECT_NEAR(watch.Rise(*world, state, 0), 0.04, 1e-12);
  EXPECT_FALSE(watch.Held(*world, state, 0));  // risen, but no pad touches it
}

TEST(GraspWatch, BallSqueezedBetweenThePadsIsTouchedByBothAndHeld) {
  auto world = World::Create(BallSpec());
  SimState state(*world);
  GraspWatch watch;
  // The reference height 4 cm below where the ball is squeezed: a grasp that lifted it 4 cm.
  PlaceObject(*world, state, 0, BetweenPads(*world, state, -0.04));
  Forward(*world, state);
  watch.Start(*world, state);
  EXPECT_TRUE(watch.active());
  PlaceObject(*world, state, 0, BetweenPads(*world, state, 0.0));
  Forward(*world, state);
  ApplyCommand(*world, state, Command(*world, 1.0));
  for (int i = 0; i < 25; ++i) {  // 0.5 s
    StepTick(*world, state);
    watch.RecordContacts(*world, state);
  }
  RefreshKinematics(*world, state);
  EXPECT_EQ(watch.PartsTouched(0), std::set<std::string>{"ball"});
  bool left = false, right = false;
  for (const PadContact& c : watch.contacts()) {
    EXPECT_EQ(c.object, 0);
    left = left || c.pad == "left";
    right = right || c.pad == "right";
  }
  EXPECT_TRUE(left && right);
  EXPECT_EQ(watch.PartsByObject().size(), 1u);
  EXPECT_GT(watch.Rise(*world, state, 0), kHeldMinRiseM);
  EXPECT_TRUE(watch.Held(*world, state, 0));

  // Stopped: no more contacts are recorded; a new start forgets them.
  const std::size_t seen = watch.contacts().size();
  watch.Stop();
  EXPECT_FALSE(watch.active());
  StepTick(*world, state);
  watch.RecordContacts(*world, state);  // ignored: stopped
  EXPECT_EQ(watch.contacts().size(), seen);
  EXPECT_EQ(watch.PartsTouched(0), std::set<std::string>{"ball"});  // still readable
  watch.Start(*world, state);
  EXPECT_TRUE(watch.contacts().empty());
  EXPECT_FALSE(watch.Held(*world, state, 0));  // touched, but it has not risen since this start
}

}  // namespace
}  // namespace irl::sim
