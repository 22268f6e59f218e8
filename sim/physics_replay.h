// Bare physics of a recorded episode: the same compiled world stepped through the recorded
// physics input of every tick (recording version 2: the command applied, and the state the
// operators left when they moved something), with no rendering, no agent and no operators.
//
// Starting from the recorded first tick (qpos, mocap; qvel at rest, as every episode starts),
// tick t applies its edit if it has one, applies its command and steps
// spec().physics_steps_per_tick physics steps, as the episode loop did. Step() compares the
// re-stepped state of tick t + 1 with the recorded one bit for bit and counts the matches. On
// a bare world (tests/sim/physics_replay_test.cc) every tick matches; in a full episode the
// re-stepped states differ from the recorded ones in the last bits from the first tick on
// (something of mjData beyond qpos/qvel/mocap/ctrl that the sensing pass or the operators
// leave is not re-created; not found yet), so the re-stepping runs the same ticks with the
// same commands and edits but is not a bit-exact reproduction; the count says how far. Scripted debug faults (test scenarios
// only) are not part of the recording and are not re-applied.
//
// No clock here (DESIGN.md §3): the caller times Step().
#pragma once

#include <cstdint>
#include <memory>

#include "sim/recording.h"
#include "sim/world.h"

namespace irl::sim {

class PhysicsReplay {
 public:
  // Throws SimError when the recording has no physics input (version 1) or does not match
  // the world's sizes. `world` and `recording` must outlive the replay.
  PhysicsReplay(const World& world, const Recording& recording);

  // Steps the next recorded tick that stepped. False when none is left.
  bool Step();

  std::int64_t ticks_stepped() const { return stepped_; }
  // Stepped ticks whose resulting qpos was compared with the next recorded tick, and how
  // many of them matched bit for bit (qpos and mocap). The first mismatch, -1 if none.
  std::int64_t ticks_compared() const { return compared_; }
  std::int64_t ticks_identical() const { return identical_; }
  std::int64_t first_mismatch_tick() const { return first_mismatch_; }
  const SimState& state() const { return *state_; }

 private:
  const World& world_;
  const Recording& rec_;
  std::unique_ptr<SimState> state_;
  std::size_t next_ = 0;
  std::int64_t stepped_ = 0, compared_ = 0, identical_ = 0, first_mismatch_ = -1;
};

}  // namespace irl::sim
