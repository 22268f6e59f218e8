#include "sim/state_edit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/sim_error.h"

namespace irl::sim {
namespace {

// The first velocity index of the joint whose first qpos index is qpos_adr, or -1.
int DofOfQposAdr(const mjModel* m, int qpos_adr) {
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_qposadr[j] == qpos_adr) return m->jnt_dofadr[j];
  }
  return -1;
}

const ObjectIds& Object(const World& world, int object) {
  if (object < 0 || object >= static_cast<int>(world.objects().size())) {
    throw SimError("state edit: no object with index " + std::to_string(object));
  }
  return world.objects()[object];
}

}  // namespace

FreePose YawPose(const Eigen::Vector3d& p_W, double yaw_rad) {
  return {p_W.x(), p_W.y(), p_W.z(), std::cos(yaw_rad / 2), 0.0, 0.0, std::sin(yaw_rad / 2)};
}

void TeleportArm(const World& world, SimState& state, const io::JointVector& q) {
  const mjModel* m = world.model();
  mjData* d = state.data();
  for (int j = 0; j < io::kArmDof; ++j) {
    const int a = world.arm_actuators()[j];
    d->qpos[world.arm_qpos_adr()[j]] = q[j];
    d->qvel[world.arm_dof_adr()[j]] = 0.0;
    d->ctrl[a] = std::clamp(q[j], m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
  }
}

void OpenGripper(const World& world, SimState& state) {
  const mjModel* m = world.model();
  mjData* d = state.data();
  d->ctrl[world.gripper_actuator()] = 0.0;
  for (const int adr : {world.left_finger_qpos_adr(), world.right_finger_qpos_adr()}) {
    d->qpos[adr] = 0.0;  // fully open
    const int dof = DofOfQposAdr(m, adr);
    if (dof >= 0) d->qvel[dof] = 0.0;
  }
}

void PlaceObject(const World& world, SimState& state, int object, const FreePose& pose) {
  const ObjectIds& ids = Object(world, object);
  const mjModel* m = world.model();
  mjData* d = state.data();
  for (int k = 0; k < 7; ++k) d->qpos[ids.qpos_adr + k] = pose[k];
  const int dof = m->jnt_dofadr[m->body_jntadr[ids.body]];
  for (int k = 0; k < 6; ++k) d->qvel[dof + k] = 0.0;
}

FreePose ObjectPose(const World& world, const SimState& state, int object) {
  const ObjectIds& ids = Object(world, object);
  FreePose pose;
  for (int k = 0; k < 7; ++k) pose[k] = state.data()->qpos[ids.qpos_adr + k];
  return pose;
}

io::JointVector CommandedArm(const World& world, const SimState& state) {
  io::JointVector q;
  for (int j = 0; j < io::kArmDof; ++j) q[j] = state.data()->ctrl[world.arm_actuators()[j]];
  return q;
}

void PoisonObjectVelocity(const World& world, SimState& state, int object) {
  const ObjectIds& ids = Object(world, object);
  state.data()->qvel[world.model()->body_dofadr[ids.body]] = std::numeric_limits<double>::quiet_NaN();
}

void Forward(const World& world, SimState& state) { mj_forward(world.model(), state.data()); }

}  // namespace irl::sim
