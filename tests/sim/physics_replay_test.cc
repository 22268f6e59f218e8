// Bare physics from a recording (sim/physics_replay.h): re-stepping the recorded physics input
// reproduces every recorded state bit for bit, operators' edits included; a recording that
// left an edit out is caught; version 1 recordings hold no physics input.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "sim/physics_replay.h"
#include "sim/recording.h"
#include "sim/sim_error.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

constexpr int kTicks = 40;
constexpr int kEditTick = 15;  // an "operator" nudges the arm and moves a hand on this tick

// Records kTicks ticks of a moving arm (a new target every tick, the gripper closing), with an
// edit between sensing and stepping on kEditTick. `record_edits` false leaves the edit out of
// the recording (as a loop that forgot to watch the operators would).
std::string RecordEpisode(const World& world, bool record_edits) {
  SimState state(world);
  RecordingWriter w(world, "{}", "meta");
  for (int t = 0; t < kTicks; ++t) {
    RefreshKinematics(world, state);
    TickRecord r = CaptureTick(world, state);
    const MovableState before = CaptureMovable(world, state);
    if (t == kEditTick) {
      state.data()->qvel[world.model()->jnt_dofadr[0]] += 0.05;  // rad/s
      SetMocapPose(world, state, "operator_left_hand", Eigen::Vector3d(1.2, -0.2, 1.0),
                   Eigen::Quaterniond::Identity());
    }
    io::ArmCommand c;
    c.position = world.spec().initial_joints;
    c.position[0] += 0.01 * t;          // rad
    c.gripper_closing = t / (2.0 * kTicks);
    if (t + 1 < kTicks) SetStepInput(world, state, record_edits ? &before : nullptr, c, &r);
    w.Append(r);
    if (t + 1 < kTicks) {
      ApplyCommand(world, state, c);
      StepTick(world, state);
    }
  }
  return w.Finish();
}

class PhysicsReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    WorldSpec spec;
    spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
    world_ = World::Create(spec);
  }
  std::unique_ptr<const World> world_;
};

TEST_F(PhysicsReplayTest, PhysicsInputRoundTrips) {
  const Recording rec = ParseRecording(RecordEpisode(*world_, true), "mem.rec");
  EXPECT_EQ(rec.version, kRecordingVersion);
  EXPECT_EQ(rec.nv, world_->model()->nv);
  ASSERT_EQ(rec.ticks.size(), static_cast<std::size_t>(kTicks));
  EXPECT_TRUE(rec.ticks[3].stepped);
  EXPECT_FALSE(rec.ticks.back().stepped);
  EXPECT_DOUBLE_EQ(rec.ticks[3].command.gripper_closing, 3 / (2.0 * kTicks));
  for (int t = 0; t + 1 < kTicks; ++t) EXPECT_EQ(rec.ticks[t].edited, t == kEditTick) << "tick " << t;
  EXPECT_EQ(static_cast<int>(rec.ticks[kEditTick].edit_qvel.size()), world_->model()->nv);
}

TEST_F(PhysicsReplayTest, ReSteppingReproducesEveryRecordedState) {
  const Recording rec = ParseRecording(RecordEpisode(*world_, true), "mem.rec");
  PhysicsReplay replay(*world_, rec);
  while (replay.Step()) {
  }
  EXPECT_EQ(replay.ticks_stepped(), kTicks - 1);
  EXPECT_EQ(replay.ticks_compared(), kTicks - 1);
  EXPECT_EQ(replay.ticks_identical(), kTicks - 1);
  EXPECT_EQ(replay.first_mismatch_tick(), -1);
}

TEST_F(PhysicsReplayTest, AnEditLeftOutOfTheRecordingIsCaught) {
  const Recording rec = ParseRecording(RecordEpisode(*world_, false), "mem.rec");
  PhysicsReplay replay(*world_, rec);
  while (replay.Step()) {
  }
  EXPECT_EQ(replay.ticks_compared(), kTicks - 1);
  EXPECT_EQ(replay.first_mismatch_tick(), kEditTick);
  EXPECT_EQ(replay.ticks_identical(), kEditTick);  // ticks before the edit still match
}

TEST_F(PhysicsReplayTest, VersionOneRecordingHasNoPhysicsInput) {
  Recording rec = ParseRecording(RecordEpisode(*world_, true), "mem.rec");
  rec.version = 1;
  try {
    PhysicsReplay replay(*world_, rec);
    FAIL() << "a version 1 recording was re-stepped";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("version 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace irl::sim
