// Running a protocol's cells in child processes (`irlbench protocol FILE --jobs N`), as a
// suite runs episodes (runner/suite/child_pool.h): each cell is `irlbench protocol FILE --cell K
// --out DIR/cells/K` in its own process group, with a wall-clock timeout and a memory limit,
// N at a time, longest first by the previous run's DIR/timing.json. A crashed or hung cell is
// reported as an errored cell (DIR/cells/K/error.json, the cell's "error" in result.json) and
// the others are kept. The parent assembles result.json / timing.json / report.html from the
// cells' parts in protocol order (AssembleProtocol), so result.json is byte-identical to the
// in-process run's, whatever N, and to merged shards (`--shard K/N`, then `irlbench merge`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runner/input/suite.h"  // ShardSpec
#include "runner/protocols/protocol.h"

namespace irl::runner {

struct ProtocolJobsOptions {
  std::string out_dir;
  std::string assets_dir;
  std::string self_exe;              // the irlbench binary to exec (/proc/self/exe)
  std::string protocol_arg;          // the protocol path as given (for the resume hint)
  int jobs = 1;                      // cells at once
  std::optional<ShardSpec> shard;    // run only cells k with k % N == K - 1
  bool resume = false;               // keep complete cells already in out_dir/cells
  double cell_timeout_s = 7200.0;    // wall clock per cell, s; SIGKILL after it
  long long cell_memory_mb = 8192;   // RLIMIT_AS of each child, MB; 0: unlimited
  int render_threads = 0;            // LP_NUM_THREADS per child; 0: cores / jobs
  int max_evaluations = 0;           // passed to every cell (0 = all poses)
  bool quiet = false;                // no progress lines
};

struct ProtocolJobsResult {
  int exit_code = 0;                      // 0 / 1 as `irlbench protocol`; 128 + signal if interrupted
  std::optional<ProtocolOutput> output;   // assembled and written (not for a shard or an interrupted run)
  int errored_cells = 0;
};

// Runs the protocol's cells (or a shard's) in child processes; writes out_dir/{cells/, logs/,
// timing.json} and, unsharded, result.json (last), report.html; a shard writes shard.json and
// no result.json. Throws InputError / std::runtime_error for what cannot be started.
ProtocolJobsResult RunProtocolJobs(const Protocol& protocol, const ProtocolJobsOptions& options);

// The child side (`irlbench protocol FILE --cell K --out CELLDIR`): runs cell k in this process
// and writes CELLDIR/{part.json, timing.json, pictures.json} atomically. Throws InputError if k is out of range.
// Test only: IRLBENCH_TEST_CELL_FAULT="K:abort|segfault|spin" makes cell K fail that way.
void RunProtocolCellChild(const Protocol& protocol, const ProtocolRunOptions& options, std::size_t k,
                          const std::string& cell_dir);

// Whether dir holds the output of `irlbench protocol --shard K/N` (its shard.json's kind).
bool IsProtocolShard(const std::string& dir);

// `irlbench merge` of protocol shards: checks that the shards are of one protocol file (hash),
// one max_evaluations and one N, each given once, every cell present, before writing anything
// (InputError otherwise); then copies the cells into out_dir/cells and assembles as an
// unsharded run does.
ProtocolJobsResult MergeProtocolShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                                       const std::string& assets_dir, bool quiet);

}  // namespace irl::runner
