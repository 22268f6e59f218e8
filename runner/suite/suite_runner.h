// Running a suite: one child process per episode (fork + exec of this binary's `run`), with
// a wall-clock timeout and a memory limit per episode, N at a time; and merging the outputs
// of shards. A crashing, aborting or hanging episode is reported as an errored episode and
// the suite carries on.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runner/input/suite.h"
#include "runner/suite/child_pool.h"  // SignalName

namespace irl::runner {

struct SuiteRunOptions {
  std::string out_dir;
  std::string assets_dir;
  std::string self_exe;              // the irlbench binary to exec (/proc/self/exe)
  std::string suite_arg;             // the suite path as given (for the resume hint)
  int jobs = 1;                      // children at once
  std::optional<ShardSpec> shard;    // run only this slice
  bool resume = false;               // keep complete episodes already in out_dir
  double episode_timeout_s = 600.0;  // wall clock per episode; SIGKILL after it
  long long episode_memory_mb = 4096;  // RLIMIT_AS of each child; 0: unlimited
  int render_threads = 0;            // LP_NUM_THREADS per child; 0: cores / jobs
  bool quiet = false;                // no progress output
};

// Runs the suite (or its shard) and writes out_dir/{episodes/, result.json, junit.xml,
// timing.json[, shard.json]}. Episodes start longest first by the durations in the
// out_dir/timing.json of a previous run (suite order without one); results are in suite order. Returns the exit code: 0 all thresholds met, 1 a threshold
// failed or an episode errored, 130 / 143 interrupted by SIGINT / SIGTERM (no result.json).
int RunSuite(const Suite& suite, const SuiteRunOptions& options);

// Combines shard outputs (each with shard.json) into out_dir. Checks that the shards are of
// one suite and that every entry is present exactly once before writing anything; throws
// InputError naming what is missing or duplicated. Returns 0 or 1 as RunSuite.
int MergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool quiet);

}  // namespace irl::runner
