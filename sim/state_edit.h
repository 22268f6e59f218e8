// State edits: the one place outside world.cc that knows the qpos / qvel / ctrl layout of
// mjData. Teleporting the arm, opening the gripper, placing and reading free bodies: what the
// grasp trials, the protocol cells and the operators do to a state between steps. No edit
// steps the physics; derived quantities (poses, contacts, bias forces) follow at the next
// step or after Forward.
// Frames: W = MuJoCo world. Metres, radians; a free body's pose is x y z qw qx qy qz in W.
#pragma once

#include <array>

#include <Eigen/Geometry>

#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::sim {

// x y z qw qx qy qz of a free body in W (MuJoCo's qpos order of a free joint).
using FreePose = std::array<double, 7>;

// A pose on the table plane: origin at p_W, rotated by yaw (rad) about +z_W; the quaternion is
// (cos(yaw/2), 0, 0, sin(yaw/2)) written exactly so.
FreePose YawPose(const Eigen::Vector3d& p_W, double yaw_rad);

// Arm joints at q (rad) with zero velocity, and q commanded (clipped to each actuator's
// ctrlrange): the arm holds where it was put.
void TeleportArm(const World& world, SimState& state, const io::JointVector& q);

// Gripper fully open: both finger joints at 0 with zero velocity, and commanded open (0).
void OpenGripper(const World& world, SimState& state);

// Free body of object `object` (index into World::objects()) at `pose` at rest (its six
// velocities zero). The quaternion is written as given; MuJoCo normalises it when it steps.
void PlaceObject(const World& world, SimState& state, int object, const FreePose& pose);

// The object's pose as its free joint holds it (qpos; valid without RefreshKinematics).
FreePose ObjectPose(const World& world, const SimState& state, int object);

// The joint targets being commanded now (the arm actuators' ctrl), rad.
io::JointVector CommandedArm(const World& world, const SimState& state);

// Test-only fault: a NaN first velocity of the object's free joint. MuJoCo's own check
// (mj_checkVel) fires at the next step, warns mjWARN_BADQVEL and resets the state.
void PoisonObjectVelocity(const World& world, SimState& state, int object);

// Every derived quantity from qpos, qvel and ctrl (mj_forward): poses, contacts, bias forces
// (the gravity feed-forward of the next step reads them).
void Forward(const World& world, SimState& state);

}  // namespace irl::sim
