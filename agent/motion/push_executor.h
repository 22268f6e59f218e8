// The push primitive of bin picking (thesis 4.2, after Zeng et al.'s VPG), driven by simulated
// time: the gripper closed into a blunt pusher moves in a straight line in the bin floor's
// plane, at a safe height above the floor, in one of 8 directions.
//
//   settle -> close (gripper_closing ramps to 1) -> approach (joint trajectory to the TCP above
//   the push start, clear of the walls) -> settle -> descend (TCP line down to the push height)
//   -> push (TCP line along the direction) -> rise (TCP line back up) -> done
//
// Any IK failure ends in "failed". Frames: B = robot base; TCP pose X_BT, top-down (tool z =
// -z_B) with the jaw-closing axis across the push, so the two closed fingers push side by side.
// Direction k in 0..7 points at angle k * 45 deg from +x_B towards +y_B. Metres, radians.
//
// The push is planned inside the bin: the TCP line stays wall_clearance_m inside the walls'
// inner faces (the closed fingers reach 16 mm from the TCP across the floor plane, so the
// default 25 mm keeps 9 mm of air to the wall); a push whose end would leave that square is
// shortened to where it meets its border, and a start outside it is refused.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "agent/motion/bin_layout.h"
#include "agent/motion/trajectory.h"
#include "sim/io/types.h"

namespace irl::agent {

inline constexpr int kPushDirections = 8;

// Angle of direction k (0..7) from +x_B towards +y_B, rad.
double PushDirectionAngle(int direction);

// A push as chosen on a heightmap: where the pusher starts (x, y in B) and its direction.
struct Push {
  double x = 0.0, y = 0.0;  // m, B
  int direction = 0;        // 0..7
};

struct PushOptions {
  double length_m = 0.10;                 // the commanded straight line
  double fingertip_above_floor_m = 0.005;  // the closed fingertips' height above the floor while pushing
  double fingertip_below_tcp_m = 0.010;    // the fingers reach this far below the TCP
  double wall_clearance_m = 0.025;         // the TCP line stays this far inside the walls' inner faces
  double approach_above_wall_m = 0.08;     // TCP height above the wall tops before the descent and after the rise
  double close_ramp_s = 0.5;
  double settle_position_tol_rad = 2e-3;
  double settle_velocity_tol_rad_s = 0.02;
  double settle_timeout_s = 3.0;
  double max_ik_step_rad = 0.5;  // larger joint jump between line samples = failure
  JointTrajectoryOptions approach;
  CartesianLineOptions vertical{0.10, 0.5, 0.0};  // descend and rise
  CartesianLineOptions line;                      // the push itself: 0.05 m/s peak
  geometry::IkOptions ik;
};

// The TCP path of a push in B, clipped to the bin.
struct PushPlan {
  Push push;
  Eigen::Vector3d start_B{0, 0, 0};  // TCP at the push height
  Eigen::Vector3d end_B{0, 0, 0};
  double length_m = 0.0;  // after clipping, <= options.length_m
  bool shortened = false;
};

// nullopt if the start lies outside the bin's square shrunk by wall_clearance_m, or the
// direction is not 0..7.
std::optional<PushPlan> PlanPush(const Push& push, const BinLayout& bin, const PushOptions& options = PushOptions());

class PushExecutor {
 public:
  PushExecutor(const geometry::RobotModel& model, BinLayout bin, PushOptions options = {});

  // Plans and starts a push from the current state; `current_target` is the joint target being
  // commanded now (defaults to the measured joints). A push refused by PlanPush or an IK failure
  // leaves the executor failed at once.
  void Start(const Push& push, const io::Observation& obs,
             const std::optional<io::JointVector>& current_target = std::nullopt);
  io::ArmCommand Tick(const io::Observation& obs);

  bool Active() const;
  bool Done() const;    // finished or failed
  bool Failed() const;
  // "idle", "settle_close", "close", "approach", "settle_descend", "descend", "push", "rise",
  // "done" or "failed: <reason>".
  std::string Phase() const;
  const std::optional<PushPlan>& plan() const { return plan_; }
  io::ArmCommand HoldCommand() const;

 private:
  enum class Stage { kIdle, kSettleClose, kClose, kApproach, kSettleDescend, kDescend, kPush, kRise, kDone, kFailed };
  bool Plan(const io::JointVector& q_start);
  bool Settled(const io::Observation& obs) const;
  bool FollowLine(const CartesianLine& line, double t_s, const char* what);
  void Enter(Stage stage, double time_s);
  void Fail(const std::string& reason);

  const geometry::RobotModel& model_;
  BinLayout bin_;
  PushOptions options_;
  Stage stage_ = Stage::kIdle;
  double stage_start_s_ = 0.0;
  io::JointVector q_cmd_{};
  double closing_ = 0.0;
  double closing_from_ = 0.0;
  std::optional<PushPlan> plan_;
  JointTrajectory approach_;
  CartesianLine descend_, line_, rise_;
  std::string failure_reason_;
};

}  // namespace irl::agent
