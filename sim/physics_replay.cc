#include "sim/physics_replay.h"

#include <algorithm>
#include <cstring>

#include "sim/sim_error.h"

namespace irl::sim {
namespace {

bool SameBits(const double* a, const std::vector<double>& b) {
  return b.empty() || std::memcmp(a, b.data(), b.size() * sizeof(double)) == 0;
}

}  // namespace

PhysicsReplay::PhysicsReplay(const World& world, const Recording& recording) : world_(world), rec_(recording) {
  const mjModel* m = world.model();
  if (recording.version < 2) {
    throw SimError("recording version " + std::to_string(recording.version) +
                   " holds no physics input (commands); re-run the episode to record version 2");
  }
  if (recording.nq != m->nq || recording.nv != m->nv || recording.nmocap != m->nmocap) {
    throw SimError("recording sizes (nq, nv, nmocap) do not match the world");
  }
  state_ = std::make_unique<SimState>(world);
  if (!recording.ticks.empty()) RestoreTick(world, *state_, recording.ticks.front());
}

bool PhysicsReplay::Step() {
  while (next_ < rec_.ticks.size() && !rec_.ticks[next_].stepped) ++next_;
  if (next_ >= rec_.ticks.size()) return false;
  const TickRecord& r = rec_.ticks[next_];
  mjData* d = state_->data();
  if (r.edited) {
    std::copy(r.edit_qpos.begin(), r.edit_qpos.end(), d->qpos);
    std::copy(r.edit_qvel.begin(), r.edit_qvel.end(), d->qvel);
    std::copy(r.edit_mocap_pos.begin(), r.edit_mocap_pos.end(), d->mocap_pos);
    std::copy(r.edit_mocap_quat.begin(), r.edit_mocap_quat.end(), d->mocap_quat);
  }
  ApplyCommand(world_, *state_, r.command);
  StepTick(world_, *state_);
  ++stepped_;
  ++next_;
  if (next_ < rec_.ticks.size()) {
    const TickRecord& after = rec_.ticks[next_];
    ++compared_;
    if (SameBits(d->qpos, after.qpos) && SameBits(d->mocap_pos, after.mocap_pos) &&
        SameBits(d->mocap_quat, after.mocap_quat)) {
      ++identical_;
    } else if (first_mismatch_ < 0) {
      first_mismatch_ = r.tick;
    }
  }
  return true;
}

}  // namespace irl::sim
