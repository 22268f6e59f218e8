// The replay page of an episode (irlbench replay --html PAGE) and the one-line descriptions
// of timeline entries (irlbench replay --events).
//
// The page is static HTML that works from file:// with no network: the frames are PNG files
// in a folder next to it (relative links), a small inline script turns the list of frames
// into a slider (prev/next, play, jump to the next event; keys ←/→). Without the script
// every frame is listed one after the other, so the page is still fully readable.
//
// Element ids: #hash-check (class ok|mismatch), table#events, svg#phase-strip,
// input#slider, section.frame (one per frame, id "f-<tick>", data-tick).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::reports {

// Short descriptions of one timeline entry (a JSON object written by the runner), one per
// thing that happened: phase change, speech heard/said, instruction, grasp outcome,
// failure, and any other key (later issues add questions, impasses, trust decisions) as
// "key: compact JSON". Empty for "{}".
std::vector<std::string> DescribeTimelineEntry(const nlohmann::json& entry);

// The descriptions joined with "; " (for one line per tick).
std::string DescribeTimelineEntryLine(const std::string& entry_json_text);

struct ReplayTickInfo {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::string timeline;  // JSON text, "{}" when nothing happened
};

struct ReplayFrameFiles {
  std::int64_t tick = 0;
  std::string wrist_rgb;    // href relative to the page; empty = not written
  std::string wrist_depth;  // colour-mapped depth PNG
  std::string scene_rgb;
  bool hash_recorded = false;  // the run rendered the wrist camera at this tick
  bool hash_matches = false;
};

struct ReplayPageData {
  std::string title;            // scenario name
  std::string recording_path;   // as given to replay
  std::string report_href;      // link back to report.html; empty = none
  std::string depth_colorbar;   // href of the colour bar PNG; empty = none
  double depth_near_m = 0.0;    // the colour map's range
  double depth_far_m = 0.0;
  std::int64_t ticks_in_recording = 0;
  std::int64_t ticks_checked = 0;
  std::vector<std::int64_t> mismatched_ticks;
  std::string initial_phase;             // the agent's phase before the range's first tick
  std::vector<ReplayTickInfo> ticks;     // every tick of the replayed range, in order
  std::vector<ReplayFrameFiles> frames;  // the ticks with frames, in order
};

std::string ReplayPageHtml(const ReplayPageData& data);

}  // namespace irl::reports
