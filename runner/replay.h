// Replay of a recording: re-renders ticks from the recorded state, checks each wrist frame
// against the hash recorded while running, and writes frames as PNG files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace irl::runner {

struct ReplayOptions {
  std::string recording_path;
  std::optional<std::int64_t> from;  // first tick (inclusive); default 0
  std::optional<std::int64_t> to;    // last tick (inclusive); default last
  std::string out_dir;               // where PNGs go; empty = verify only
};

struct ReplayReport {
  std::int64_t ticks_in_recording = 0;
  std::int64_t ticks_checked = 0;
  std::vector<std::int64_t> mismatched_ticks;  // wrist hash differs from the recording
  std::vector<std::string> files_written;
  std::vector<std::string> timeline;           // timeline entries of the checked ticks
};

// Throws InputError for a missing/corrupt recording or a tick out of range.
ReplayReport Replay(const ReplayOptions& options);

}  // namespace irl::runner
