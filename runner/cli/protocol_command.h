#pragma once

#include <string>

#include "runner/protocols/protocol.h"
#include "runner/protocols/protocol_runner.h"

namespace irl::runner {

// The options of `irlbench protocol` beyond the in-process ones.
struct ProtocolCli {
  irl::runner::ProtocolJobsOptions jobs;  // jobs.jobs == 0: in this process
  std::string shard;
  int cell = -1;   // hidden: run this one cell (a child of --jobs)
  bool list = false;
};

// A protocol's outcome on stdout (the cell tables beside the thesis, the trust table, the
// thresholds); returns its exit code.
int PrintProtocol(const irl::runner::ProtocolOutput& po, const std::string& out);

// `irlbench protocol FILE --out DIR`: the thesis's grasping experiments (tables 4.2-4.6);
// result.json ("kind": "protocol"), timing.json, report.html. In this process by default; with
// --jobs N (or --shard / --resume) each cell runs in a child process (runner/protocols/protocol_runner.h).
int CmdProtocol(const std::string& file, const std::string& out, const std::string& assets, int render_threads,
                int max_evaluations, bool quiet, ProtocolCli cli);

}  // namespace irl::runner
