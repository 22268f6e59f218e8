// The episode recording (episode.rec): enough per control tick to re-render any frame
// exactly (qpos and mocap poses) plus the hashes of the frames rendered while running, and
// the tick's timeline entry (a JSON text written by the runner).
//
// Binary layout, little-endian (the only byte order irlbench runs on):
//   "IRLREC\0\n" | u32 version | str world_xml | str scenario_text | str meta
//   | i32 nq | i32 nmocap | i32 width | i32 height
//   then per tick: u8 'T' | i64 tick | f64 time | f64 qpos[nq] | f64 mocap_pos[3 nmocap]
//   | f64 mocap_quat[4 nmocap] | u64 wrist_hash | u64 scene_hash | str timeline
//   then: u8 'E' | i64 tick count | u64 FNV-1a of every byte before it.
//   str = u32 length + bytes. A hash of 0 means that camera was not rendered.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/world.h"

namespace irl::sim {

inline constexpr std::uint32_t kRecordingVersion = 1;

struct TickRecord {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::vector<double> qpos;
  std::vector<double> mocap_pos;
  std::vector<double> mocap_quat;
  std::uint64_t wrist_hash = 0;
  std::uint64_t scene_hash = 0;
  std::string timeline;  // JSON object text, "{}" when nothing happened
};

struct Recording {
  std::string world_xml;
  std::string scenario_text;
  std::string meta;
  int nq = 0, nmocap = 0, width = 0, height = 0;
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
  int nq_, nmocap_;
  std::int64_t count_ = 0;
};

// Reads and checks a recording. Throws SimError naming the file and what is wrong
// (not a recording, unsupported version, truncated, checksum mismatch).
Recording ReadRecording(const std::string& path);
Recording ParseRecording(const std::string& bytes, const std::string& path);

// The state's recordable part at this tick.
TickRecord CaptureTick(const World& world, const SimState& state);

// Puts a recorded tick back into a state (qpos, mocap) and refreshes its kinematics.
void RestoreTick(const World& world, SimState& state, const TickRecord& record);

}  // namespace irl::sim
