// Replay of a recording: re-renders ticks from the recorded state, checks each wrist frame
// against the hash recorded while running, writes lossless frames as PNG files and,
// optionally, a self-contained replay page (a slider over WebP frames with the timeline and
// the recorded and re-rendered wrist hashes beside each frame).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace irl::runner {

struct ReplayOptions {
  std::string recording_path;
  std::string assets_dir;  // for the identity tags' textures (recordings of interaction scenarios)
  std::optional<std::int64_t> from;  // first tick (inclusive); default 0
  std::optional<std::int64_t> to;    // last tick (inclusive); default last
  std::string out_dir;               // where PNGs go; empty = verify only
  // false: read the timeline only (--events alone); nothing is re-rendered or checked.
  bool verify = true;
  // Write a replay page here: one self-contained HTML file, its frames (wrist RGB, wrist depth
  // as a colour map, scene RGB) embedded as lossy WebP. Empty = no page.
  std::string html_page;
  int html_quality = 80;  // WebP quality of the page's images, 1..100
  int html_shrink = 2;    // the page's images are the render's size divided by this (1 = full)
  // Frames on the page: every html_every-th tick of the range, plus every tick whose
  // timeline entry is not "{}", every mismatched tick and the range's last tick.
  int html_every = 5;
  std::vector<std::int64_t> html_extra_ticks;  // more ticks with frames (e.g. the failure's)
  // Pictures of the run's grasp decisions, shown with the frame of their tick (which gets a
  // frame): EpisodeOutput::decision_pictures' entries.
  struct TickPicture {
    std::int64_t tick = 0;
    std::string caption, src;
  };
  std::vector<TickPicture> html_pictures;
  std::string html_title;   // page title; empty = the scenario name from the recording
  std::string report_href;  // link from the page back to the report; empty = none
  std::string recording_label;  // the recording's name on the page; empty = recording_path
};

struct ReplayReport {
  std::int64_t ticks_in_recording = 0;
  std::int64_t ticks_checked = 0;
  std::vector<std::int64_t> mismatched_ticks;  // wrist hash differs from the recording
  // FNV-1a 64 of the wrist RGB of each checked tick (the order of timeline): recorded while
  // running (0 = not rendered then) and re-rendered here, of the raw frame.
  std::vector<std::uint64_t> recorded_hashes;
  std::vector<std::uint64_t> rerendered_hashes;
  std::vector<std::string> files_written;
  std::vector<std::string> timeline;           // timeline entries of the replayed ticks
  std::vector<double> times_s;                 // their simulated times
  std::int64_t first_tick = 0;                 // the tick of timeline[0]
  int html_frames = 0;                         // frames on the replay page
  std::uint64_t html_bytes = 0;                // size of the replay page
};

// The depth range of the replay page's colour map (metres along the optical axis).
inline constexpr double kReplayDepthNearM = 0.1;
inline constexpr double kReplayDepthFarM = 1.0;

// Throws InputError for a missing/corrupt recording or a tick out of range.
ReplayReport Replay(const ReplayOptions& options);

}  // namespace irl::runner
