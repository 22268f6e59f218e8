// "stop" on the simulated arm (agent/motion/motor_controller.h, MotorController::Stop and its
// brake): stopped as a free-space joint move gets going, at the fastest point of that move, and
// during the grasp's approach and Cartesian descent, the arm is at rest (every joint slower than
// 0.02 rad/s, the testbench's criterion of runner/episode/repair_grading.h) within 0.1 s of
// simulated time, goes on only a braking distance past where it was stopped, does not swing
// back once at rest, and stays at rest under a commanded target that no longer moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "agent/geometry/kinematics.h"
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
  std::string phase;           // the motor's phase when Stop was called
  double peak_rad_s = 0.0;     // the fastest joint when Stop was called
  double at_rest_s = -1.0;     // from Stop to every joint below kHaltedRadS (-1: not within 1 s)
  double rebound_rad_s = 0.0;  // the fastest joint after that
  double travel_rad = 0.0;     // the largest joint travel from Stop to the end (braking distance)
  double drift_rad = 0.0;      // the largest joint motion once at rest (a swing back, a creep)
  bool target_still = true;    // the commanded target did not move once the brake released
  bool braking_released = false;
  bool busy_before = false, busy_after = true;
};

using Start = std::function<void(MotorController&, const io::Observation&)>;

// Starts a program and stops it in the phase that begins with `phase`: once its fastest joint
// exceeds stop_at_rad_s, or at the phase's fastest point (the speed falls after exceeding
// min_peak_rad_s) if it never does.
StopRun RunStop(const Start& start, const std::string& phase, double stop_at_rad_s, double min_peak_rad_s) {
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
  start(motor, observe());
  StopRun run;
  double last = 0.0;
  for (int tick = 0; tick < 1000; ++tick) {
    sim::ApplyCommand(*world, state, motor.Tick(observe()));
    sim::StepTick(*world, state);
    if (motor.Phase().rfind(phase, 0) != 0) continue;
    const double f = Fastest(sim::ReadJoints(*world, state).velocity);
    if (f < last && last > min_peak_rad_s) break;
    last = f;
    if (f > stop_at_rad_s) break;
  }
  const io::Observation at_stop = observe();
  run.phase = motor.Phase();
  run.peak_rad_s = Fastest(at_stop.joints.velocity);
  run.busy_before = motor.Busy();
  motor.Stop(at_stop);
  run.busy_after = motor.Busy();
  std::optional<io::JointVector> released;  // the target once the brake let go
  std::optional<io::JointVector> at_rest;   // the joints when first at rest
  for (int tick = 0; tick < 50; ++tick) {  // 1 s
    sim::ApplyCommand(*world, state, motor.Tick(observe()));
    sim::StepTick(*world, state);
    const io::JointState j = sim::ReadJoints(*world, state);
    const double f = Fastest(j.velocity);
    const double t = state.data()->time - at_stop.time_s;
    if (run.at_rest_s < 0 && f < kHaltedRadS) run.at_rest_s = t;
    else if (run.at_rest_s >= 0) run.rebound_rad_s = std::max(run.rebound_rad_s, f);
    if (released && motor.command().position != *released) run.target_still = false;
    if (!released && !motor.Braking()) released = motor.command().position;
    if (run.at_rest_s >= 0 && !at_rest) at_rest = j.position;
    for (int i = 0; i < io::kArmDof; ++i) {
      run.travel_rad = std::max(run.travel_rad, std::abs(j.position[i] - at_stop.joints.position[i]));
      if (at_rest) run.drift_rad = std::max(run.drift_rad, std::abs(j.position[i] - (*at_rest)[i]));
    }
  }
  run.braking_released = released.has_value();
  return run;
}

void ExpectHalted(const StopRun& run) {
  EXPECT_TRUE(run.busy_before);
  EXPECT_FALSE(run.busy_after);
  ASSERT_GE(run.at_rest_s, 0.0) << "never at rest";
  EXPECT_LE(run.at_rest_s, kMaxHaltS) << "stopped at " << run.peak_rad_s << " rad/s in " << run.phase;
  EXPECT_LT(run.rebound_rad_s, kHaltedRadS);  // stays at rest
  EXPECT_LT(run.drift_rad, 1e-3);             // no swing back once at rest
  EXPECT_LT(run.travel_rad, 0.02);            // braked, not coasting
  EXPECT_TRUE(run.braking_released);
  EXPECT_TRUE(run.target_still);
  std::printf("stopped in %s at %.3f rad/s: at rest after %.3f s, %.4f rad on, then %.5f rad\n", run.phase.c_str(),
              run.peak_rad_s, run.at_rest_s, run.travel_rad, run.drift_rad);
}

// A free-space move of the shoulder pan, shoulder lift and wrist 3 (rad).
void FreeSpaceMove(MotorController& motor, const io::Observation& obs) {
  io::JointVector target = obs.joints.position;
  target[0] += 0.6;
  target[1] += 0.3;
  target[5] += 0.8;
  motor.MoveJoints(target, obs, "test_move");
}

// A top-down grasp 0.25 m beside the TCP of the observation pose, above the empty table.
Start GraspBeside(const geometry::RobotModel& robot) {
  return [&robot](MotorController& motor, const io::Observation& obs) {
    const Eigen::Isometry3d X_BT = geometry::ForwardKinematics(robot, obs.joints.position, geometry::Frame::kTcp);
    io::Grasp g;
    g.x = X_BT.translation().x() + 0.1;
    g.y = X_BT.translation().y() + 0.25;
    g.z = 0.03;
    g.theta = 0.3;
    motor.Grasp(g, obs);
  };
}

// Stopped as a person's "stop" comes in the scenarios: as the arm gets going (the virtual people
// say it once a joint moves faster than 0.1 rad/s; the agent hears it a 20 ms tick later).
TEST(MotorStop, AsAMoveGetsGoingTheArmIsAtRestWithinATenthOfASecond) {
  const StopRun run = RunStop(FreeSpaceMove, "test_move", 0.3, 1e9);
  ASSERT_GT(run.peak_rad_s, 0.3) << "the move never got going";
  ExpectHalted(run);
}

// At the fastest point of the move (1.16 rad/s on wrist 3, 0.98 on the shoulder pan).
TEST(MotorStop, AtFullSpeedTheArmIsAtRestWithinATenthOfASecond) {
  const StopRun run = RunStop(FreeSpaceMove, "test_move", 1e9, 0.2);
  ASSERT_GT(run.peak_rad_s, 1.0);
  ExpectHalted(run);
}

// The grasp's approach (a joint trajectory to the pregrasp) at its fastest point.
TEST(MotorStop, DuringTheGraspApproachTheArmIsAtRestWithinATenthOfASecond) {
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  const StopRun run = RunStop(GraspBeside(robot), "grasp:approach", 1e9, 0.2);
  ASSERT_GT(run.peak_rad_s, 0.2);
  ExpectHalted(run);
}

// The grasp's Cartesian descent (a TCP line followed by IK each tick) at its fastest point.
TEST(MotorStop, DuringTheGraspDescentTheArmIsAtRestWithinATenthOfASecond) {
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  const StopRun run = RunStop(GraspBeside(robot), "grasp:descend", 1e9, 0.03);
  ASSERT_GT(run.peak_rad_s, 0.03);
  ExpectHalted(run);
}

}  // namespace
}  // namespace irl::agent
