// "stop" on the simulated arm (agent/motion/motor_controller.h, MotorController::Stop): stopped
// as a free-space joint move gets going, the arm is at rest (every joint slower than 0.02 rad/s,
// the testbench's criterion of runner/episode/repair_grading.h) within 0.1 s of simulated time,
// stays at rest, and the commanded target no longer moves; stopped at full speed it takes longer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agent/geometry/robot_model.h"
#include "agent/motion/motor_controller.h"
#include "sim/world.h"
#include "tests/sim/bin_cell.h"

namespace irl::agent {
namespace {

constexpr double kHaltedRadS = 0.02;  // every joint slower than this: at rest
constexpr double kMaxHaltS = 0.1;     // simulated s

double Fastest(const io::JointVector& v) {
  double f = 0.0;
  for (double x : v) f = std::max(f, std::abs(x));
  return f;
}

struct StopRun {
  double peak_rad_s = 0.0;  // the fastest joint when Stop was called
  double at_rest_s = -1.0;  // from Stop to every joint below kHaltedRadS (-1: not within 1 s)
  double rebound_rad_s = 0.0;  // the fastest joint after that
  bool held_still = true;   // the commanded target did not move after Stop
  bool busy_before = false, busy_after = true;
};

// A free-space joint move stopped once its fastest joint exceeds stop_at_rad_s, or at the move's
// fastest point (the speed stops growing) if it never does.
StopRun RunStop(double stop_at_rad_s) {
  sim::WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  spec.initial_joints = sim::testing::ObservationJoints();
  const std::unique_ptr<const sim::World> world = sim::World::Create(spec);
  sim::SimState state(*world);
  sim::RefreshKinematics(*world, state);
  const auto observe = [&] {
    io::Observation obs;
    obs.time_s = state.data()->time;
    obs.tick = state.tick;
    obs.joints = sim::ReadJoints(*world, state);
    return obs;
  };
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  MotorController motor(robot, GraspExecutorOptions{});
  motor.Hold(observe());
  io::JointVector target = spec.initial_joints;
  target[0] += 0.6;  // shoulder pan, shoulder lift, wrist 3 (rad)
  target[1] += 0.3;
  target[5] += 0.8;
  motor.MoveJoints(target, observe(), "test_move");
  StopRun run;
  for (int tick = 0; tick < 500; ++tick) {
    sim::ApplyCommand(*world, state, motor.Tick(observe()));
    sim::StepTick(*world, state);
    const double f = Fastest(sim::ReadJoints(*world, state).velocity);
    if (f < run.peak_rad_s && run.peak_rad_s > 0.2) break;
    run.peak_rad_s = std::max(run.peak_rad_s, f);
    if (f > stop_at_rad_s) break;
  }
  run.busy_before = motor.Busy();
  const io::Observation at_stop = observe();
  motor.Stop(at_stop);
  run.busy_after = motor.Busy();
  const io::JointVector held = motor.command().position;
  for (int tick = 0; tick < 50; ++tick) {  // 1 s
    sim::ApplyCommand(*world, state, motor.Tick(observe()));
    sim::StepTick(*world, state);
    const double f = Fastest(sim::ReadJoints(*world, state).velocity);
    const double t = state.data()->time - at_stop.time_s;
    if (run.at_rest_s < 0 && f < kHaltedRadS) run.at_rest_s = t;
    else if (run.at_rest_s >= 0) run.rebound_rad_s = std::max(run.rebound_rad_s, f);
  }
  run.held_still = motor.command().position == held;
  return run;
}

// Stopped as a person's "stop" comes in the scenarios: as the arm gets going (the virtual people
// say it once a joint moves faster than 0.1 rad/s; the agent hears it a 20 ms tick later).
TEST(MotorStop, TheArmIsAtRestWithinATenthOfASecondOfStop) {
  const StopRun run = RunStop(0.3);
  ASSERT_GT(run.peak_rad_s, 0.3) << "the move never got going";
  EXPECT_TRUE(run.busy_before);
  EXPECT_FALSE(run.busy_after);
  EXPECT_TRUE(run.held_still);
  ASSERT_GE(run.at_rest_s, 0.0) << "never at rest";
  EXPECT_LE(run.at_rest_s, kMaxHaltS) << "stopped at " << run.peak_rad_s << " rad/s";
  EXPECT_LT(run.rebound_rad_s, 2 * kHaltedRadS);  // no swing back
  std::printf("stopped at %.3f rad/s: at rest after %.3f s\n", run.peak_rad_s, run.at_rest_s);
}

// At the fastest point of the move (1.16 rad/s) the arm's position loop needs longer than the
// 0.1 s target: 0.18 s measured (2026-12-22). A bound on what it does, not the target.
TEST(MotorStop, FromFullSpeedTheArmIsAtRestWithinAQuarterSecond) {
  const StopRun run = RunStop(1e9);
  ASSERT_GT(run.peak_rad_s, 1.0);
  ASSERT_GE(run.at_rest_s, 0.0) << "never at rest";
  EXPECT_LE(run.at_rest_s, 0.25);
  EXPECT_LT(run.rebound_rad_s, 2 * kHaltedRadS);
  std::printf("stopped at %.3f rad/s: at rest after %.3f s\n", run.peak_rad_s, run.at_rest_s);
}

}  // namespace
}  // namespace irl::agent
