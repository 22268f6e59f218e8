// The replay page of an episode (irlbench replay --html PAGE).
//
// The page is one self-contained static HTML file that works from file:// with no network:
// every frame is embedded as a data: URI (lossy WebP; lossless PNGs come from `irlbench replay
// REC --frame N --out DIR`), a small inline script turns the list of frames into a slider
// (prev/next, play, jump to the next event; keys ←/→). Without the script every frame is
// listed one after the other, so the page is still fully readable.
//
// Element ids: #hash-check (class ok|mismatch), table#events, svg#phase-strip,
// input#slider, section.frame (one per frame, id "f-<tick>", data-tick), table.hashes in
// each frame (recorded and re-rendered wrist hash, class ok|mismatch|none), div.decision-pictures
// in a frame with grasp decisions (their pictures, decision_figures.h) and p#decision-legend.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace irl::reports::html {

struct ReplayTickInfo {
  std::int64_t tick = 0;
  double time_s = 0.0;
  std::string timeline;  // JSON text, "{}" when nothing happened
};

// The picture of a grasp decision made at a frame's tick (decision_figures.h).
struct ReplayPicture {
  std::string caption;  // plain text
  std::string src;      // image source (a data: URI)
};

struct ReplayFrame {
  std::int64_t tick = 0;
  std::string wrist_rgb;    // image source (a data: URI or an href); empty = none
  std::string wrist_depth;  // colour-mapped depth
  std::string scene_rgb;
  // FNV-1a 64 of the wrist camera's raw RGB bytes: as recorded while running (0 = the run
  // did not render the wrist camera at this tick) and as re-rendered by this replay, both
  // before any image compression.
  std::uint64_t recorded_hash = 0;
  std::uint64_t rerendered_hash = 0;
  bool hash_recorded() const { return recorded_hash != 0; }
  bool hash_matches() const { return recorded_hash == rerendered_hash; }
};

struct ReplayPageData {
  std::string title;            // scenario name
  std::string recording_path;   // as given to replay
  std::string report_href;      // link back to report.html; empty = none
  std::string depth_colorbar;   // image source of the colour bar; empty = none
  int image_width = 640;        // size of the frames' images on the page (px)
  int image_height = 360;
  std::string image_note;       // how the images were encoded (shown on the page)
  double depth_near_m = 0.0;    // the colour map's range
  double depth_far_m = 0.0;
  std::int64_t ticks_in_recording = 0;
  std::int64_t ticks_checked = 0;
  std::vector<std::int64_t> mismatched_ticks;
  std::string initial_phase;             // the agent's phase before the range's first tick
  std::vector<ReplayTickInfo> ticks;     // every tick of the replayed range, in order
  std::vector<ReplayFrame> frames;       // the ticks with frames, in order
  // The pictures of the act-or-ask decisions by tick, shown with the frame of that tick.
  std::map<std::int64_t, std::vector<ReplayPicture>> decision_pictures;
};

std::string ReplayPageHtml(const ReplayPageData& data);

// A data: URI of the bytes (base64), e.g. DataUri("image/webp", webp_bytes).
std::string DataUri(const std::string& mime, const std::string& bytes);

// The hash as the page and the CLI print it: 16 lower-case hex digits.
std::string HashHex(std::uint64_t hash);

}  // namespace irl::reports::html
