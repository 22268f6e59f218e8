// Supervised child processes, N at a time: each child is this binary (or any program) exec'd
// in its own process group with an address-space limit and a wall-clock timeout (SIGUSR1, then
// SIGKILL of the group), stdout / stderr to log files, SIGINT / SIGTERM of the parent killing
// every running child. Used by `irlbench suite` (one child per episode) and `irlbench protocol
// --jobs N` (one child per cell); what a child's exit means is the caller's business.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace irl::runner {

struct ChildJob {
  std::vector<std::string> argv;  // argv[0] is the program to exec
  std::string stdout_path;        // the child's stdout (created / truncated)
  std::string stderr_path;        // the child's stderr (created / truncated)
};

// How a child ended.
struct ChildExit {
  pid_t pid = -1;
  int status = 0;          // waitpid status
  bool timed_out = false;  // killed after the wall-clock limit
  double wall_s = 0.0;     // from fork to reaped, s
  double started_s = 0.0;  // fork time after RunChildren started, s
};

struct ChildPoolOptions {
  int jobs = 1;                 // children at once
  double timeout_s = 600.0;     // wall clock per child; SIGUSR1, then SIGKILL 0.5 s later
  long long memory_mb = 4096;   // RLIMIT_AS of each child, MB; 0: unlimited
  std::string what = "irlbench";  // named in the child's message when exec fails
};

// Runs jobs[order[0]], jobs[order[1]], ... at most options.jobs at a time (a job not in
// `order` is not run). on_start(i) is called just before job i is forked, on_exit(i, how) when
// it has ended and been reaped, on_idle() every poll period (~20 ms; e.g. a progress bar).
// Returns 0 when every job has ended, or the signal (SIGINT / SIGTERM) that stopped the run:
// then every running child has been killed and reaped, with on_killed(i, pid) called for each.
int RunChildren(const std::vector<ChildJob>& jobs, const std::vector<std::size_t>& order,
                const ChildPoolOptions& options, const std::function<void(std::size_t)>& on_start,
                const std::function<void(std::size_t, const ChildExit&)>& on_exit,
                const std::function<void()>& on_idle,
                const std::function<void(std::size_t, pid_t)>& on_killed);

// The order to start work in: longest first by the durations of a previous run (s, by name);
// names without a known duration come first, in their given order (a new entry may be long),
// ties keep the given order. Returns indices into `names`.
std::vector<std::size_t> LongestFirst(const std::vector<std::string>& names,
                                      const std::map<std::string, double>& previous_s);

// The signal's name, e.g. "SIGSEGV" ("signal 42" if unknown).
std::string SignalName(int sig);

}  // namespace irl::runner
