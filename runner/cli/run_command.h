// `irlbench run SCENARIO --out DIR`: one episode; result.json, timing.json, episode.rec,
// report.html and, on request, the replay page and the agent state.
#pragma once

#include <string>

namespace irl::runner {

// llvmpipe reads LP_NUM_THREADS when the first GL context is created (0: leave it).
void SetRenderThreads(int n);

int CmdRun(const std::string& file, const std::string& out, const std::string& assets,
           int render_threads, bool record, const std::string& expect_json, bool progress_lines,
           bool replay_page, const std::string& agent_state);

}  // namespace irl::runner
