#include "runner/suite/suite_runner.h"

#include "runner/exit_codes.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "reports/html/suite_report.h"
#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"
#include "runner/output_dir.h"
#include "runner/suite/child_pool.h"
#include "runner/suite/suite_output.h"
#include "runner/suite/suite_result.h"
#include "runner/wall_clock.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using Clock = irl::runner::WallClock;
using irl::runner::Seconds;
using OJson = nlohmann::ordered_json;

constexpr const char* kProgressPrefix = "irlbench-progress ";  // child stderr lines
constexpr std::size_t kStderrTailLines = 20;
constexpr std::size_t kStderrTailBytes = 4000;


std::string FormatSeconds(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%g", v);
  return b;
}

fs::path Absolute(const std::string& p) { return fs::absolute(p).lexically_normal(); }

bool SameBound(const nlohmann::json& t, const Bound& b) {
  const auto same = [](const nlohmann::json& v, const std::optional<double>& x) {
    return x ? v.is_number() && v.get<double>() == *x : v.is_null();
  };
  return t.is_object() && t.value("metric", "") == b.metric && same(t.value("min", nlohmann::json()), b.min) &&
         same(t.value("max", nlohmann::json()), b.max);
}

// A complete episode of this entry (for --resume): result.json parses as an episode result
// of the same scenario file, checked against the same thresholds.
bool CompleteEpisode(const fs::path& dir, const SuiteEntry& e) {
  const std::string text = Slurp(dir / "result.json");
  if (text.empty()) return false;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("kind", "") != "episode") return false;
  if (!j.contains("scenario") || !j["scenario"].is_object()) return false;
  if (j["scenario"].value("source_fnv1a64", "") != e.scenario_fnv1a64) return false;
  const nlohmann::json t = j.value("thresholds", nlohmann::json());
  if (!t.is_array() || t.size() != e.bounds.size()) return false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!SameBound(t[i], e.bounds[i])) return false;
  }
  return true;
}

// Removes the temporary folders a killed child `run` left (OutputDir's ".<name>.partial-PID").
void RemovePartials(const fs::path& episodes, const std::string& name, pid_t pid) {
  std::error_code ec;
  const std::string base = "." + name + ".partial-" + std::to_string(pid);
  fs::remove_all(episodes / base, ec);
  fs::remove_all(episodes / (base + ".old"), ec);
}

// What the child reported on stderr: progress lines and the rest (its messages).
struct ChildReport {
  long long tick = -1;
  long long event_tick = -1;
  std::string event;
  std::string tail;  // last lines that are not progress lines
};

ChildReport ParseChildStderr(const std::string& text) {
  ChildReport r;
  std::vector<std::string> other;
  std::istringstream in(text);
  std::string line;
  const std::string prefix = kProgressPrefix;
  while (std::getline(in, line)) {
    if (line.compare(0, prefix.size(), prefix) != 0) {
      other.push_back(line);
      continue;
    }
    std::istringstream l(line.substr(prefix.size()));
    std::string what;
    long long tick = -1;
    l >> what >> tick;
    if (tick < 0) continue;
    r.tick = std::max(r.tick, tick);
    if (what == "event") {
      std::string rest;
      std::getline(l, rest);
      if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
      r.event_tick = tick;
      r.event = rest;
    }
  }
  const std::size_t first = other.size() > kStderrTailLines ? other.size() - kStderrTailLines : 0;
  for (std::size_t i = first; i < other.size(); ++i) r.tail += other[i] + "\n";
  if (r.tail.size() > kStderrTailBytes) r.tail = "..." + r.tail.substr(r.tail.size() - kStderrTailBytes);
  return r;
}

std::string LastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// The work of one suite run.
struct Work {
  const SuiteEntry* entry = nullptr;
  bool skipped = false;     // complete from an earlier run (--resume)
  double wall_s = 0.0;      // parent-measured
  double started_s = 0.0;   // when it started, s after the scheduling began
  std::string outcome;      // passed / failed / error (for the progress line)
};

class Scheduler {
 public:
  Scheduler(const Suite& suite, const SuiteRunOptions& opt, std::vector<Work>* work)
      : suite_(suite), opt_(opt), work_(*work) {
    out_ = Absolute(opt.out_dir);
    episodes_ = out_ / "episodes";
    logs_ = out_ / "logs";
    tty_ = !opt.quiet && isatty(STDERR_FILENO);
    render_threads_ = opt.render_threads;
    if (render_threads_ <= 0) {
      const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
      render_threads_ = std::max(1, static_cast<int>(cores) / std::max(1, opt.jobs));
    }
  }

  // Runs the work not skipped in `order` (indices into the work list). Returns 0 when all
  // work is done, or the stop signal.
  int Run(const std::vector<std::size_t>& order) {
    start_ = Clock::now();
    total_ = work_.size();
    std::vector<ChildJob> jobs;
    std::vector<std::size_t> run_order;
    for (std::size_t i = 0; i < work_.size(); ++i) {
      const SuiteEntry& e = *work_[i].entry;
      if (work_[i].skipped) ++done_;
      jobs.push_back({ChildArgs(e), (logs_ / (e.name + ".stdout")).string(), (logs_ / (e.name + ".stderr")).string()});
    }
    for (std::size_t i : order) {
      if (!work_[i].skipped) run_order.push_back(i);
    }
    ChildPoolOptions pool;
    pool.jobs = opt_.jobs;
    pool.timeout_s = opt_.episode_timeout_s;
    pool.memory_mb = opt_.episode_memory_mb;
    pool.what = "irlbench suite";
    Draw(/*force=*/true);
    const int stop = RunChildren(
        jobs, run_order, pool, nullptr, [this](std::size_t i, const ChildExit& how) { Finish(i, how); },
        [this]() { Draw(); },
        [this](std::size_t i, pid_t pid) { RemovePartials(episodes_, work_[i].entry->name, pid); });
    if (tty_) std::cerr << "\r\033[K";
    return stop;
  }

  std::size_t done() const { return done_; }

 private:
  std::vector<std::string> ChildArgs(const SuiteEntry& e) const {
    std::vector<std::string> a{opt_.self_exe, "--assets", Absolute(opt_.assets_dir).string(), "run",
                               Absolute(e.scenario_path).string(), "--out",
                               (episodes_ / e.name).string(), "--render-threads",
                               std::to_string(render_threads_), "--progress-lines"};
    if (e.expect) {
      a.push_back("--expect-json");
      a.push_back(e.expect->dump());
    }
    return a;
  }

  void Finish(std::size_t index, const ChildExit& c) {
    const int status = c.status;
    Work& w = work_[index];
    const SuiteEntry& e = *w.entry;
    w.wall_s = c.wall_s;
    w.started_s = c.started_s;
    RemovePartials(episodes_, e.name, c.pid);
    const ChildReport rep = ParseChildStderr(Slurp(logs_ / (e.name + ".stderr")));
    const fs::path dir = episodes_ / e.name;

    EpisodeError err;
    err.tick = rep.tick;
    err.last_timeline_tick = rep.event_tick;
    err.last_timeline = rep.event;
    err.stderr_tail = rep.tail;
    const auto where = [&rep]() {
      std::string s;
      if (rep.tick >= 0) s += " at tick " + std::to_string(rep.tick);
      if (rep.event_tick >= 0) {
        std::string ev = rep.event.size() > 200 ? rep.event.substr(0, 200) + "..." : rep.event;
        s += "; last timeline entry at tick " + std::to_string(rep.event_tick) + ": " + ev;
      }
      return s;
    };
    bool errored = true;
    if (c.timed_out) {
      err.type = "timeout";
      err.reason = "timeout after " + FormatSeconds(opt_.episode_timeout_s) + " s" + where();
    } else if (WIFSIGNALED(status)) {
      const int sig = WTERMSIG(status);
      err.type = "crash";
      err.signal = SignalName(sig);
      err.reason = "killed by signal " + err.signal + " (" + strsignal(sig) + ")" + where();
    } else if (WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 1)) {
      errored = !fs::exists(dir / "result.json");
      if (errored) {
        err.type = "no_result";
        err.tick = -1;
        err.exit_code = WEXITSTATUS(status);
        err.reason = "exited with status " + std::to_string(err.exit_code) + " but wrote no result.json";
      }
    } else {
      // The last heartbeat is not where it stopped; the child's own message says more.
      err.type = "exit_status";
      err.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      err.tick = -1;
      const std::string last = LastLine(rep.tail);
      err.reason = "exited with status " + std::to_string(err.exit_code) +
                   (last.empty() ? "" : ": " + last);
    }
    if (errored) {
      OutputDir d(dir.string());
      d.Write("error.json", EpisodeErrorJson(e.name, err));
      d.Commit();
      w.outcome = "error (" + err.reason + ")";
    } else {
      const nlohmann::json j = nlohmann::json::parse(Slurp(dir / "result.json"), nullptr, false);
      w.outcome = !j.is_discarded() && j.is_object() ? j.value("outcome", "?") : "?";
    }
    ++done_;
    Report(w);
  }

  void Report(const Work& w) {
    if (opt_.quiet) return;
    if (tty_) {
      if (w.outcome != "passed") {  // failures stay visible above the bar
        std::cerr << "\r\033[K" << w.entry->name << " " << w.outcome << " in " << OneDecimal(w.wall_s)
                  << " s\n";
      }
      Draw(/*force=*/true);
      return;
    }
    std::cerr << "[" << done_ << "/" << total_ << "] " << w.entry->name << " " << w.outcome
              << " in " << OneDecimal(w.wall_s) << " s\n";
  }

  // The progress bar (TTY only): done / total and an ETA.
  void Draw(bool force = false) {
    if (!tty_) return;
    const auto now = Clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(250)) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const double elapsed = Seconds(Clock::now() - start_);
    const std::size_t ran = done_ - skipped_at_start();
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::string eta = "--";
    if (ran > 0 && done_ < total_) eta = OneDecimal(elapsed / ran * (total_ - done_)) + " s";
    if (done_ == total_) eta = "0 s";
    std::cerr << "\r\033[K[" << bar << "] " << done_ << "/" << total_ << " episodes, "
              << OneDecimal(elapsed) << " s, ETA " << eta << std::flush;
  }

  std::size_t skipped_at_start() const {
    std::size_t n = 0;
    for (const Work& w : work_) n += w.skipped ? 1 : 0;
    return n;
  }

  const Suite& suite_;
  const SuiteRunOptions& opt_;
  std::vector<Work>& work_;
  fs::path out_, episodes_, logs_;
  bool tty_ = false;
  int render_threads_ = 1;
  Clock::time_point start_, last_draw_;
  std::size_t total_ = 0, done_ = 0;
};

// Wall seconds per episode of the run that wrote `timing_json` (suite, shard or merge; an
// episode skipped by --resume counts with its own timing), empty when there is none.
std::map<std::string, double> PreviousDurations(const fs::path& timing_json) {
  std::map<std::string, double> out;
  const nlohmann::json t = nlohmann::json::parse(Slurp(timing_json), nullptr, false);
  if (t.is_discarded() || !t.is_object() || !t.contains("episodes") || !t["episodes"].is_array()) return out;
  for (const auto& e : t["episodes"]) {
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) continue;
    const auto number = [&e](const char* k) { return e.contains(k) && e[k].is_number() ? e[k].get<double>() : 0.0; };
    double s = e.contains("skipped") && e["skipped"] == true ? 0.0 : number("wall_s");
    if (s <= 0.0) s = number("episode_wall_s");
    if (s > 0.0) out[e["name"].get<std::string>()] = s;
  }
  return out;
}

SuiteListing Listing(const std::string& name, const std::string& description,
                     const std::vector<const SuiteEntry*>& entries) {
  SuiteListing l;
  l.name = name;
  l.description = description;
  for (const SuiteEntry* e : entries) l.entries.push_back({e->name, e->scenario});
  return l;
}

}  // namespace

int RunSuite(const Suite& suite, const SuiteRunOptions& opt) {
  const auto wall_start = Clock::now();
  const fs::path out = Absolute(opt.out_dir);
  const fs::path episodes = out / "episodes";
  std::error_code ec;
  fs::create_directories(episodes, ec);
  if (ec) throw std::runtime_error(episodes.string() + ": cannot create: " + ec.message());
  fs::create_directories(out / "logs", ec);
  const std::map<std::string, double> previous = PreviousDurations(out / "timing.json");
  // No stale suite-level result may survive into this run: it would look complete.
  for (const char* f : {"result.json", "junit.xml", "timing.json", "shard.json", "report.html"}) fs::remove(out / f, ec);

  std::vector<const SuiteEntry*> slice;
  for (std::size_t i = 0; i < suite.entries.size(); ++i) {
    if (!opt.shard || InShard(i, *opt.shard)) slice.push_back(&suite.entries[i]);
  }
  std::vector<Work> work;
  std::size_t skipped = 0;
  for (const SuiteEntry* e : slice) {
    Work w;
    w.entry = e;
    w.skipped = opt.resume && CompleteEpisode(episodes / e->name, *e);
    skipped += w.skipped ? 1 : 0;
    work.push_back(w);
  }
  if (!opt.quiet) {
    std::cerr << "suite " << suite.name << ": " << slice.size() << " episode(s)";
    if (opt.shard) {
      std::cerr << " (shard " << opt.shard->index << "/" << opt.shard->count << " of "
                << suite.entries.size() << ")";
    }
    if (skipped) std::cerr << ", " << skipped << " already complete (--resume)";
    std::cerr << ", " << opt.jobs << " at a time -> " << out.string() << "\n";
  }
  std::vector<std::string> names;
  for (const SuiteEntry* e : slice) names.push_back(e->name);
  const std::vector<std::size_t> order = LongestFirst(names, previous);
  if (!opt.quiet && !previous.empty()) {
    std::cerr << "longest first (durations of the previous run in " << (out / "timing.json").string() << "):";
    for (std::size_t i : order) {
      if (!work[i].skipped) std::cerr << " " << names[i];
    }
    std::cerr << "\n";
  }

  int stop = 0;
  std::size_t done = 0;
  {
    Scheduler scheduler(suite, opt, &work);
    stop = scheduler.Run(order);
    done = scheduler.done();
  }
  if (stop) {
    std::cerr << "\ninterrupted by " << SignalName(stop) << ": " << done << " of " << work.size()
              << " episode(s) complete in " << episodes.string()
              << " (only complete episode folders are kept); no result.json was written.\n"
              << "resume with: irlbench suite " << opt.suite_arg << " --out " << opt.out_dir
              << " --resume";
    if (opt.shard) std::cerr << " --shard " << opt.shard->index << "/" << opt.shard->count;
    std::cerr << "\n";
    return 128 + stop;
  }

  const SuiteResult r = BuildSuiteResult(Listing(suite.name, suite.description, slice),
                                         episodes.string());
  const double wall = Seconds(Clock::now() - wall_start);
  OJson timing = {{"wall_s", wall}, {"jobs", opt.jobs}, {"episodes", OJson::array()}};
  for (const Work& w : work) {
    OJson t = {{"name", w.entry->name}, {"skipped", w.skipped}, {"wall_s", w.wall_s}, {"started_s", w.started_s}};
    const nlohmann::json child =
        nlohmann::json::parse(Slurp(episodes / w.entry->name / "timing.json"), nullptr, false);
    t["episode_wall_s"] = !child.is_discarded() && child.is_object() ? child.value("wall_s", 0.0) : 0.0;
    timing["episodes"].push_back(t);
  }
  timing["schedule"] = OJson::array();
  for (std::size_t i : order) {
    if (!work[i].skipped) timing["schedule"].push_back(names[i]);
  }
  if (opt.shard) {
    OJson listing = OJson::array();
    for (const SuiteEntry& e : suite.entries) listing.push_back({{"name", e.name}, {"scenario", e.scenario}});
    OJson in_shard = OJson::array();
    for (const SuiteEntry* e : slice) in_shard.push_back(e->name);
    const OJson shard = {
        {"schema_version", 1},
        {"kind", "shard"},
        {"shard", {{"index", opt.shard->index}, {"count", opt.shard->count}}},
        {"suite", {{"file", Absolute(suite.file).string()}, {"fnv1a64", suite.content_fnv1a64},
                   {"name", suite.name}, {"description", suite.description}, {"entries", listing}}},
        {"entries_in_shard", in_shard},
    };
    WriteFileAtomic((out / "shard.json").string(), shard.dump(2) + "\n");
  }
  WriteFileAtomic((out / "junit.xml").string(), r.junit_xml);
  WriteFileAtomic((out / "timing.json").string(), timing.dump(2) + "\n");
  WriteSuiteReport(out, r.result_json);
  WriteFileAtomic((out / "result.json").string(), r.result_json);  // last: it marks completion
  PrintSummary(r, out, wall, opt.shard ? "suite shard" : "suite");
  return r.all_passed() ? kExitOk : kExitFailed;
}

}  // namespace irl::runner
