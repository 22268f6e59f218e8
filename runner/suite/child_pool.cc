#include "runner/suite/child_pool.h"

#include "runner/wall_clock.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <thread>

namespace irl::runner {
namespace {

using Clock = irl::runner::WallClock;
using irl::runner::Seconds;

constexpr double kUsr1GraceS = 0.5;  // after SIGUSR1 (report your progress), before SIGKILL
constexpr auto kPollPeriod = std::chrono::milliseconds(20);

volatile sig_atomic_t g_stop_signal = 0;

void OnStopSignal(int sig) { g_stop_signal = sig; }

// SIGINT / SIGTERM stop the run; restored on destruction.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = OnStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: sleeps wake up
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};


struct Running {
  std::size_t job = 0;
  pid_t pid = -1;
  Clock::time_point start;
  double started_s = 0.0;
  bool timed_out = false;
  Clock::time_point usr1_at;
};

pid_t Spawn(const ChildJob& job, const ChildPoolOptions& opt) {
  std::vector<char*> argv;
  for (const std::string& s : job.argv) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  const rlim_t mem = opt.memory_mb > 0 ? static_cast<rlim_t>(opt.memory_mb) * 1024 * 1024 : RLIM_INFINITY;
  const std::string exec_failed = opt.what + ": cannot exec " + job.argv.at(0) + "\n";
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    // The child: its own process group (killed as one), the memory limit, its logs.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // the parent killed: no orphan children
#if !defined(IRL_SANITIZE) && !defined(__SANITIZE_ADDRESS__)
    // (AddressSanitizer reserves terabytes of address space: no limit in that build.)
    struct rlimit rl {mem, mem};
    setrlimit(RLIMIT_AS, &rl);
#else
    (void)mem;
#endif
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(job.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(job.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in >= 0) dup2(in, STDIN_FILENO);
    if (out >= 0) dup2(out, STDOUT_FILENO);
    if (err >= 0) dup2(err, STDERR_FILENO);
    execv(argv[0], argv.data());
    (void)!write(STDERR_FILENO, exec_failed.data(), exec_failed.size());
    _exit(127);
  }
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  setpgid(pid, pid);  // also here: no race with the first kill()
  return pid;
}

}  // namespace

int RunChildren(const std::vector<ChildJob>& jobs, const std::vector<std::size_t>& order,
                const ChildPoolOptions& opt, const std::function<void(std::size_t)>& on_start,
                const std::function<void(std::size_t, const ChildExit&)>& on_exit,
                const std::function<void()>& on_idle,
                const std::function<void(std::size_t, pid_t)>& on_killed) {
  StopSignals signals;
  const Clock::time_point t0 = Clock::now();
  std::size_t next = 0;
  std::vector<Running> running;
  const std::size_t width = static_cast<std::size_t>(std::max(1, opt.jobs));
  while (true) {
    if (g_stop_signal) {
      for (const Running& r : running) kill(-r.pid, SIGKILL);
      for (const Running& r : running) {
        int status = 0;
        while (waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
        }
        if (on_killed) on_killed(r.job, r.pid);
      }
      return g_stop_signal;
    }
    while (running.size() < width && next < order.size()) {
      const std::size_t j = order[next++];
      if (on_start) on_start(j);
      Running r;
      r.job = j;
      r.start = Clock::now();
      r.started_s = Seconds(r.start - t0);
      r.pid = Spawn(jobs.at(j), opt);
      running.push_back(r);
    }
    if (running.empty()) break;
    for (std::size_t i = 0; i < running.size();) {
      Running& r = running[i];
      int status = 0;
      pid_t w = waitpid(r.pid, &status, WNOHANG);
      if (w == 0) {
        if (!r.timed_out && Seconds(Clock::now() - r.start) > opt.timeout_s) {
          r.timed_out = true;
          r.usr1_at = Clock::now();
          kill(r.pid, SIGUSR1);  // an episode child prints its tick (irlbench run --progress-lines)
        } else if (r.timed_out && Seconds(Clock::now() - r.usr1_at) > kUsr1GraceS) {
          kill(-r.pid, SIGKILL);
          while (waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
          }
          w = r.pid;
        }
      }
      if (w == 0 || (w < 0 && errno == EINTR)) {
        ++i;
        continue;
      }
      kill(-r.pid, SIGKILL);  // anything left in its group
      ChildExit how;
      how.pid = r.pid;
      how.status = status;
      how.timed_out = r.timed_out;
      how.wall_s = Seconds(Clock::now() - r.start);
      how.started_s = r.started_s;
      const std::size_t job = r.job;
      running.erase(running.begin() + static_cast<long>(i));
      if (on_exit) on_exit(job, how);
    }
    std::this_thread::sleep_for(kPollPeriod);
    if (on_idle) on_idle();
  }
  return 0;
}

std::vector<std::size_t> LongestFirst(const std::vector<std::string>& names,
                                      const std::map<std::string, double>& previous_s) {
  std::vector<std::size_t> order(names.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto key = [&](std::size_t i) {
    const auto it = previous_s.find(names[i]);
    return it == previous_s.end() ? -1.0 : it->second;  // -1: unknown
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ka = key(a), kb = key(b);
    if ((ka < 0) != (kb < 0)) return ka < 0;  // unknown first
    return ka > kb;
  });
  return order;
}

std::string SignalName(int sig) {
  static const std::map<int, const char*> kNames{
      {SIGHUP, "SIGHUP"},   {SIGINT, "SIGINT"},   {SIGQUIT, "SIGQUIT"}, {SIGILL, "SIGILL"},
      {SIGTRAP, "SIGTRAP"}, {SIGABRT, "SIGABRT"}, {SIGBUS, "SIGBUS"},   {SIGFPE, "SIGFPE"},
      {SIGKILL, "SIGKILL"}, {SIGUSR1, "SIGUSR1"}, {SIGSEGV, "SIGSEGV"}, {SIGUSR2, "SIGUSR2"},
      {SIGPIPE, "SIGPIPE"}, {SIGALRM, "SIGALRM"}, {SIGTERM, "SIGTERM"}, {SIGXCPU, "SIGXCPU"},
      {SIGXFSZ, "SIGXFSZ"}, {SIGSYS, "SIGSYS"}};
  const auto it = kNames.find(sig);
  return it != kNames.end() ? it->second : "signal " + std::to_string(sig);
}

}  // namespace irl::runner
