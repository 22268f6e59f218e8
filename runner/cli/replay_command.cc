#include "runner/cli/replay_command.h"

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/html/replay_page.h"
#include "reports/timeline_description.h"
#include "runner/cli/run_command.h"
#include "runner/episode/replay.h"
#include "runner/exit_codes.h"
#include "runner/input/input_error.h"
#include "runner/output_dir.h"

namespace irl::runner {

int CmdReplay(const std::string& rec, const std::string& out, int64_t frame, int64_t from,
              int64_t to, int render_threads, bool print_timeline, bool events,
              const std::string& html, int html_every, int html_quality, int html_shrink,
              const std::string& assets) {
  SetRenderThreads(render_threads);
  irl::runner::ReplayOptions opt;
  opt.recording_path = rec;
  opt.assets_dir = assets;
  opt.out_dir = out;
  opt.html_page = html;
  opt.html_every = html_every;
  opt.html_quality = html_quality;
  opt.html_shrink = html_shrink;
  // --events alone lists the timeline without re-rendering (fast); anything else renders.
  opt.verify = !(events && !print_timeline && frame < 0 && out.empty() && html.empty());
  if (frame >= 0) {
    opt.from = frame;
    opt.to = frame;
  } else {
    if (from >= 0) opt.from = from;
    if (to >= 0) opt.to = to;
  }
  const irl::runner::ReplayReport r = irl::runner::Replay(opt);
  const int64_t first = r.first_tick;
  if (frame >= 0 && !r.timeline.empty()) {
    char t[32];
    std::snprintf(t, sizeof(t), "%.2f", r.times_s.front());
    std::cout << "tick " << frame << " (t = " << t << " s): " << r.timeline.front() << "\n";
    const auto what = irl::reports::DescribeTimelineEntry(nlohmann::json::parse(r.timeline.front(), nullptr, false));
    if (what.empty()) std::cout << "  nothing happened at this tick\n";
    for (const std::string& w : what) std::cout << "  " << w << "\n";
    if (!r.rerendered_hashes.empty()) {
      const std::uint64_t rec_h = r.recorded_hashes.front(), now_h = r.rerendered_hashes.front();
      std::cout << "  wrist hash: recorded " << (rec_h ? irl::reports::html::HashHex(rec_h) : "(none)") << ", re-rendered "
                << irl::reports::html::HashHex(now_h) << (!rec_h ? "" : rec_h == now_h ? " (match)" : " (MISMATCH)") << "\n";
    }
  }
  if (print_timeline) {
    for (std::size_t i = 0; i < r.timeline.size(); ++i) {
      if (r.timeline[i] != "{}") std::cout << "tick " << first + static_cast<int64_t>(i) << " " << r.timeline[i] << "\n";
    }
  }
  if (events) {
    int n = 0;
    for (std::size_t i = 0; i < r.timeline.size(); ++i) {
      if (r.timeline[i] == "{}") continue;
      char head[64];
      std::snprintf(head, sizeof(head), "tick %6lld  t = %7.2f s  ", static_cast<long long>(first + static_cast<int64_t>(i)),
                    r.times_s[i]);
      std::cout << head << irl::reports::DescribeTimelineEntryLine(r.timeline[i]) << "\n";
      ++n;
    }
    std::cout << n << " event tick(s) in ticks " << first << ".." << first + static_cast<int64_t>(r.timeline.size()) - 1
              << " of " << r.ticks_in_recording << "\n";
  }
  if (!opt.verify) {
    std::cout << "frames were not re-rendered (--events alone); replay without --events, or with --html or --out,"
                 " to check the wrist hashes\n";
    return kExitOk;
  }
  std::cout << "replayed " << r.ticks_checked << " of " << r.ticks_in_recording << " ticks";
  if (!out.empty()) std::cout << ", " << r.files_written.size() - (html.empty() ? 0 : 1) << " files in " << out;
  std::cout << "\n";
  if (!html.empty()) {
    std::cout << "replay page: " << html << " (" << r.html_frames << " frames embedded, " << r.html_bytes
              << " bytes)\n";
  }
  if (!r.mismatched_ticks.empty()) {
    std::cout << "MISMATCH: the re-rendered wrist frame differs from the recording at "
              << r.mismatched_ticks.size() << " tick(s), first at tick " << r.mismatched_ticks.front()
              << "\n";
    for (std::size_t i = 0; i < r.mismatched_ticks.size() && i < 5; ++i) {
      const std::size_t k = static_cast<std::size_t>(r.mismatched_ticks[i] - first);
      std::cout << "  tick " << r.mismatched_ticks[i] << ": wrist hash recorded " << irl::reports::html::HashHex(r.recorded_hashes[k])
                << ", re-rendered " << irl::reports::html::HashHex(r.rerendered_hashes[k]) << "\n";
    }
    return kExitFailed;
  }
  std::cout << "all wrist frames match the recorded hashes\n";
  return kExitOk;
}


}  // namespace irl::runner
