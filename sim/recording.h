// The episode recording (episode.rec): enough per control tick to re-render any frame
// exactly (qpos and mocap poses) plus the hashes of the frames rendered while running, the
// tick's timeline entry (a JSON text written by the runner) and, from version 2, the physics
// input of the tick (the command applied and what the operators moved before the step), so
// that the physics can be re-stepped without the agent or the operators
// (sim/physics_replay.h).
//
// Binary layout, little-endian (the only byte order irlbench runs on):
//   "IRLREC\0\n" | u32 version | str world_xml | str scenario_text | str meta
//   | i32 nq | i32 nmocap | i32 width | i32 height | (v2) i32 nv
//   then per tick: u8 'T' | i64 tick | f64 time | f64 qpos[nq] | f64 mocap_pos[3 nmocap]
//   | f64 mocap_quat[4 nmocap] | u64 wrist_hash | u64 scene_hash
//   | (v2) u8 stepped [ f64 command[7] | u8 edited [ f64 qpos[nq] | f64 qvel[nv]
//   | f64 mocap_pos[3 nmocap] | f64 mocap_quat[4 nmocap] ] ] | str timeline
//   then: u8 'E' | i64 tick count | u64 FNV-1a of every byte before it.
//   str = u32 length + bytes. A hash of 0 means that camera was not rendered (or not read).
//   command = the 6 arm joint targets (rad) and the gripper closing (0..1) as the agent gave
//   them; edited = the operators changed qpos, qvel or a mocap pose between sensing and
//   stepping, and the state they left follows. Version 1 files (no physics input) still read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::sim {

inline constexpr std::uint32_t kRecordingVersion = 2;
inline constexpr std::uint32_t kOldestRecordingVersion = 1;  // still read; no physics input

struct TickRecord {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::vector<double> qpos;
  std::vector<double> mocap_pos;
  std::vector<double> mocap_quat;
  std::uint64_t wrist_hash = 0;
  std::uint64_t scene_hash = 0;
  std::string timeline;  // JSON object text, "{}" when nothing happened
  // The physics input of this tick (version 2; false/empty in version 1 files).
  bool stepped = false;    // the physics stepped after this tick was sensed
  io::ArmCommand command;  // applied (sim::ApplyCommand) before that step
  bool edited = false;     // the operators moved things between sensing and stepping:
  std::vector<double> edit_qpos, edit_qvel, edit_mocap_pos, edit_mocap_quat;  // the state they left
};

struct Recording {
  std::string world_xml;
  std::string scenario_text;
  std::string meta;
  std::uint32_t version = kRecordingVersion;
  int nq = 0, nmocap = 0, width = 0, height = 0;
  int nv = 0;  // version 2; 0 in version 1 files
  std::vector<TickRecord> ticks;
};

class RecordingWriter {
 public:
  RecordingWriter(const World& world, const std::string& scenario_text, const std::string& meta);
  void Append(const TickRecord& record);
  // The complete file contents (with trailer); the runner writes them atomically.
  std::string Finish();
  std::int64_t ticks() const { return count_; }

 private:
  std::string buf_;
  int nq_, nv_, nmocap_;
  std::int64_t count_ = 0;
};

// Reads and checks a recording. Throws SimError naming the file and what is wrong
// (not a recording, unsupported version, truncated, checksum mismatch).
Recording ReadRecording(const std::string& path);
Recording ParseRecording(const std::string& bytes, const std::string& path);

// The state's recordable part at this tick.
TickRecord CaptureTick(const World& world, const SimState& state);

// The part of a state the operators may move (qpos, qvel, mocap poses), taken before they act.
struct MovableState {
  std::vector<double> qpos, qvel, mocap_pos, mocap_quat;
};
MovableState CaptureMovable(const World& world, const SimState& state);

// Fills the record's physics input: the physics steps after this tick with `command`;
// `before_operators` (null: nobody could move anything) is compared bit for bit with the
// state now, and a difference is recorded as an edit with the state as it is now.
void SetStepInput(const World& world, const SimState& state, const MovableState* before_operators,
                  const io::ArmCommand& command, TickRecord* record);

// Puts a recorded tick back into a state (qpos, mocap) and refreshes its kinematics.
void RestoreTick(const World& world, SimState& state, const TickRecord& record);

}  // namespace irl::sim
