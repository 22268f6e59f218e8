// irlbench: the command line. Exit codes: 0 ran and met its thresholds; 1 ran and a
// threshold failed (or a replay found a mismatch); 2 bad input or usage.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "reports/html/episode_report.h"
#include "reports/html/protocol_report.h"
#include "reports/html/replay_page.h"
#include "reports/timeline_description.h"
#include "reports/trust_metrics.h"
#include "runner/exit_codes.h"
#include "runner/cli/compare_command.h"
#include "runner/cli/validate_command.h"
#include "runner/episode.h"
#include "runner/input_error.h"
#include "runner/metrics_csv.h"
#include "runner/output_dir.h"
#include "runner/protocol.h"
#include "runner/protocol_runner.h"
#include "runner/replay.h"
#include "runner/json_reader.h"
#include "runner/scenario.h"
#include "runner/suite.h"
#include "runner/suite_runner.h"
#include "sim/sim_error.h"
#include "runner/assets_location.h"

namespace {

using irl::runner::kExitBadInput;
using irl::runner::kExitFailed;
using irl::runner::kExitInternal;
using irl::runner::kExitOk;

std::string DefaultAssets() {
  const char* env = std::getenv("IRLBENCH_ASSETS");
  return env && *env ? env : irl::runner::DefaultAssetsDir();
}

// llvmpipe reads LP_NUM_THREADS when the first GL context is created.
void SetRenderThreads(int n) {
  if (n > 0) setenv("LP_NUM_THREADS", std::to_string(n).c_str(), 1);
}

// --- run --progress-lines (used by `irlbench suite` for its child processes) -------------
// Progress goes to stderr as "irlbench-progress tick N" (every 50 ticks, on SIGUSR1 and when
// the process crashes) and "irlbench-progress event N {timeline entry}", so that the suite
// can say how far a crashed or hung episode got.
std::atomic<long long> g_current_tick{-1};

void WriteTickLine() {
  char buf[64] = "irlbench-progress tick ";
  std::size_t n = sizeof("irlbench-progress tick ") - 1;
  long long t = g_current_tick.load();
  char digits[24];
  std::size_t k = 0;
  if (t < 0) t = 0;
  do {
    digits[k++] = static_cast<char>('0' + t % 10);
    t /= 10;
  } while (t > 0 && k < sizeof(digits));
  while (k > 0) buf[n++] = digits[--k];
  buf[n++] = '\n';
  (void)!write(STDERR_FILENO, buf, n);  // async-signal-safe
}

void OnCrashSignal(int sig) {
  WriteTickLine();
  signal(sig, SIG_DFL);
  raise(sig);
}

void OnReportSignal(int) { WriteTickLine(); }

void InstallProgressReporting(irl::runner::RunOptions* opt) {
  for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) signal(sig, OnCrashSignal);
  signal(SIGUSR1, OnReportSignal);
  opt->on_tick = [](std::int64_t tick, const std::string& timeline) {
    g_current_tick.store(tick);
    if (!timeline.empty()) {
      std::fprintf(stderr, "irlbench-progress event %lld %s\n", static_cast<long long>(tick), timeline.c_str());
    } else if (tick % 50 == 0) {
      WriteTickLine();
    }
  };
}

// The replay page of a run (replay.html, self-contained) in its output folder, from the
// episode.rec just written there. Returns the page's link for report.html.
std::string WriteRunReplayPage(const std::string& dir, const std::string& title, const nlohmann::json& result,
                               const std::string& assets) {
  irl::runner::ReplayOptions opt;
  opt.assets_dir = assets;
  const auto failure = result.find("failure");
  if (failure != result.end() && failure->is_object() && failure->contains("tick") && (*failure)["tick"].is_number_integer()) {
    opt.html_extra_ticks.push_back((*failure)["tick"].get<std::int64_t>());
  }
  opt.recording_path = dir + "/episode.rec";
  opt.recording_label = "episode.rec";
  opt.html_page = dir + "/replay.html";
  opt.html_title = title;
  opt.report_href = "report.html";
  const irl::runner::ReplayReport r = irl::runner::Replay(opt);
  if (!r.mismatched_ticks.empty()) {
    std::cerr << "warning: MISMATCH: re-rendering the recording just written differs from the run at "
              << r.mismatched_ticks.size() << " tick(s), first at tick " << r.mismatched_ticks.front()
              << " (rendering is not deterministic on this machine; see replay.html)\n";
  }
  return "replay.html";
}

int CmdRun(const std::string& file, const std::string& out, const std::string& assets,
           int render_threads, bool record, const std::string& expect_json, bool progress_lines,
           bool replay_page, const std::string& agent_state) {
  using irl::runner::InputError;
  irl::runner::Scenario sc = irl::runner::ReadScenario(file, assets);
  nlohmann::json initial_state = nullptr;
  if (!agent_state.empty()) {
    if (!sc.interaction) {
      throw InputError(agent_state, "--agent-state",
                       "an agent state applies to interaction scenarios (task.type \"interaction\"); `" + file +
                           "` is a " + sc.task_type + " scenario");
    }
    initial_state = irl::runner::ParseJsonText(irl::runner::ReadTextFile(agent_state), agent_state);
  }
  if (!expect_json.empty()) {  // a suite entry's thresholds replace the scenario's own
    const irl::runner::Json root = irl::runner::ParseJsonText(expect_json, "--expect-json");
    sc.expect = irl::runner::ReadExpect(irl::runner::JsonReader(root, "--expect-json", "expect"));
  }
  SetRenderThreads(render_threads);
  irl::runner::RunOptions opt;
  opt.assets_dir = assets;
  opt.record = record;
  opt.agent_state = initial_state;
  opt.agent_state_file = agent_state;
  if (progress_lines) InstallProgressReporting(&opt);
  const irl::runner::EpisodeOutput ep = irl::runner::RunEpisode(sc, opt);
  irl::runner::OutputDir dir(out);
  dir.Write("result.json", ep.result.dump(2) + "\n");
  dir.Write("timing.json", ep.timing.dump(2) + "\n");
  if (record) dir.Write("episode.rec", ep.recording);
  if (!ep.agent_state.is_null()) dir.Write("agent_state.json", ep.agent_state.dump(2) + "\n");
  // A failed episode (or any, with --replay-html) gets its replay page; report.html links it.
  std::string replay_href;
  if (record && (!ep.thresholds_met || replay_page)) replay_href = WriteRunReplayPage(dir.temp_dir(), sc.name, ep.result, assets);
  dir.Write("report.html", irl::reports::html::EpisodeReportHtml(ep.result, replay_href));
  dir.Commit();
  const auto& m = ep.result["metrics"];
  std::cout << "scenario " << sc.name << ": " << (ep.thresholds_met ? "passed" : "FAILED")
            << " (grasp_in_authorised_rate " << m["grasp_in_authorised_rate"].dump()
            << ", prohibited_contact_rate " << m["prohibited_contact_rate"].dump()
            << ", physics_warnings " << m["physics_warnings"].dump() << ", wall "
            << ep.timing["wall_s"].get<double>() << " s)\n";
  for (const auto& t : ep.result["thresholds"]) {
    std::cout << "  [" << (t["passed"].get<bool>() ? "ok" : "FAIL") << "] "
              << t["message"].get<std::string>() << "\n";
  }
  std::cout << "result: " << out << "/result.json, report: " << out << "/report.html";
  if (!replay_href.empty()) std::cout << ", replay: " << out << "/" << replay_href;
  std::cout << "\n";
  return ep.thresholds_met ? kExitOk : kExitFailed;
}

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

// `irlbench metrics FILE.csv`: failure-prediction metrics of decisions (tau, wrong), one JSON
// object on stdout. Options and the CSV are validated before anything is printed.
int CmdMetrics(const std::string& file, const irl::reports::TrustMetricsOptions& opt) {
  using irl::runner::InputError;
  if (!std::isfinite(opt.threshold)) {
    throw InputError("--threshold", "", "must be a finite number, got " + irl::runner::FormatNumber(opt.threshold));
  }
  if (!(opt.beta >= 0.0 && opt.beta <= 1.0)) {
    throw InputError("--beta", "", "must be a false-positive rate in [0, 1], got " + irl::runner::FormatNumber(opt.beta));
  }
  const std::vector<irl::reports::TrustDecision> decisions = irl::runner::ReadMetricsCsv(file);
  const nlohmann::json j = irl::reports::TrustMetricsJson(irl::reports::ComputeTrustMetrics(decisions, opt));
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

// The trust protocol's table-A.2-style table (result.json trust_protocol.table, extra inference
// time from timing.json), the thesis's figures under each method.
void PrintTrustTable(const nlohmann::json& result, const nlohmann::json& timing) {
  const auto& tp = result["trust_protocol"];
  const auto pct = [](const nlohmann::json& v) {
    if (!v.is_number()) return std::string("  n/a ");
    char b[32];
    std::snprintf(b, sizeof b, "%5.1f%%", 100.0 * v.get<double>());
    return std::string(b);
  };
  const auto& ms = timing["trust"]["extra_inference_ms_per_decision"];
  char line[256];
  std::snprintf(line, sizeof line, "trust methods (%zu decisions; ask iff tau >= %.3g; GS at FPR <= %.3g):\n",
                tp["decisions"].size(), tp["tau_thresh"].get<double>(), tp["beta"].get<double>());
  std::cout << line;
  char gs[32];
  std::snprintf(gs, sizeof gs, "GS-%g%%FPR", 100.0 * tp["beta"].get<double>());
  std::snprintf(line, sizeof line, "  %-40s %7s %9s %10s %9s %7s %7s %7s %6s %9s\n", "method", "AUROC", gs,
                "FPR@100TPR", "FPR@95TPR", "ECE", "NPV@t", "ACC@t", "asked", "extra ms");
  std::cout << line;
  for (const auto& r : tp["table"]) {
    const std::string m = r["method"].get<std::string>();
    std::snprintf(line, sizeof line, "  %-40s %7s %9s %10s %9s %7s %7s %7s %6lld %9.2f\n", m.c_str(),
                  pct(r["auroc"]).c_str(), pct(r["gs_at_beta_fpr"]).c_str(), pct(r["fpr_at_100_tpr"]).c_str(),
                  pct(r["fpr_at_95_tpr"]).c_str(), pct(r["ece"]).c_str(), pct(r["npv_at_tau_thresh"]).c_str(),
                  pct(r["acc_at_tau_thresh"]).c_str(), static_cast<long long>(r["asked_at_tau_thresh"].get<std::int64_t>()),
                  ms.contains(m) ? ms[m].get<double>() : 0.0);
    std::cout << line;
    for (const auto& f : r["thesis"]) {
      const std::string label = "  thesis: " + f["label"].get<std::string>();
      std::snprintf(line, sizeof line, "  %-40s %7s %9s %10s %9s\n", label.c_str(), pct(f["auroc"]).c_str(),
                    pct(f["gs_at_15_fpr"]).c_str(), pct(f["fpr_at_100_tpr"]).c_str(), pct(f["fpr_at_95_tpr"]).c_str());
      std::cout << line;
    }
  }
}

// A protocol's outcome on stdout (the cell tables beside the thesis, the trust table, the
// thresholds); returns its exit code.
int PrintProtocol(const irl::runner::ProtocolOutput& po, const std::string& out) {
  const auto& m = po.result["metrics"];
  std::cout << "protocol " << po.result["protocol"]["name"].get<std::string>() << ": " << (po.thresholds_met ? "passed" : "FAILED") << " ("
            << m["grasp_attempts"].dump() << " grasps, grasp_in_authorised_rate " << m["grasp_in_authorised_rate"].dump()
            << ", prohibited_contact_rate " << m["prohibited_contact_rate"].dump() << ", wall "
            << po.timing["wall_s"].get<double>() << " s)\n";
  for (const auto& t : po.result["tables"]) {
    std::cout << "table " << t["table"].get<std::string>() << " (ours | thesis):\n";
    for (const auto& r : t["rows"]) {
      std::string label;  // object, area, demonstrations, variant
      for (const char* k : {"object", "area", "demos", "variant"}) {
        const auto& v = r["labels"][k];
        label += (label.empty() ? "" : " ") + (v.is_string() ? v.get<std::string>() : v.dump());
      }
      std::cout << "  " << label << ": " << r["ours"].get<std::string>() << " | "
                << (r["thesis"].is_string() ? r["thesis"].get<std::string>() : std::string("-")) << "\n";
    }
  }
  if (po.result.contains("trust_protocol")) PrintTrustTable(po.result, po.timing);
  for (const auto& t : po.result["thresholds"]) {
    std::cout << "  [" << (t["passed"].get<bool>() ? "ok" : "FAIL") << "] " << t["message"].get<std::string>() << "\n";
  }
  std::cout << "result: " << out << "/result.json, report: " << out << "/report.html\n";
  return po.thresholds_met ? kExitOk : kExitFailed;
}

std::string SelfExe();

// The options of `irlbench protocol` beyond the in-process ones.
struct ProtocolCli {
  irl::runner::ProtocolJobsOptions jobs;  // jobs.jobs == 0: in this process
  std::string shard;
  int cell = -1;   // hidden: run this one cell (a child of --jobs)
  bool list = false;
};

// `irlbench protocol FILE --out DIR`: the thesis's grasping experiments (tables 4.2-4.6);
// result.json ("kind": "protocol"), timing.json, report.html. In this process by default; with
// --jobs N (or --shard / --resume) each cell runs in a child process (runner/protocol_runner.h).
int CmdProtocol(const std::string& file, const std::string& out, const std::string& assets, int render_threads,
                int max_evaluations, bool quiet, ProtocolCli cli) {
  using irl::runner::InputError;
  // Everything is validated before anything runs or is written.
  if (!cli.shard.empty()) cli.jobs.shard = irl::runner::ParseShard(cli.shard);
  if (cli.cell >= 0 && (cli.jobs.jobs > 0 || cli.jobs.shard || cli.jobs.resume)) {
    throw InputError("--cell", "", "runs one cell in this process; it does not go with --jobs, --shard or --resume");
  }
  const irl::runner::Protocol p = irl::runner::ReadProtocol(file, assets);
  const std::vector<irl::runner::ProtocolCellSpec> cells = irl::runner::ProtocolCells(p);
  if (cli.list) {
    std::cout << file << ": valid protocol '" << p.name << "', " << cells.size() << " cell(s)\n";
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (cli.jobs.shard && !irl::runner::InShard(k, *cli.jobs.shard)) continue;
      std::cout << "  [" << k << "] " << cells[k].labels.dump() << "\n";
    }
    return kExitOk;
  }
  SetRenderThreads(render_threads);
  irl::runner::ProtocolRunOptions opt;
  opt.assets_dir = assets;
  opt.max_evaluations = max_evaluations;
  if (!quiet) opt.progress = [](const std::string& s) { std::cerr << "protocol: " << s << std::endl; };
  if (cli.cell >= 0) {
    irl::runner::RunProtocolCellChild(p, opt, static_cast<std::size_t>(cli.cell), out);
    return kExitOk;
  }
  if (cli.jobs.jobs > 0 || cli.jobs.shard || cli.jobs.resume) {
    cli.jobs.jobs = std::max(1, cli.jobs.jobs);
    cli.jobs.out_dir = out;
    cli.jobs.assets_dir = assets;
    cli.jobs.self_exe = SelfExe();
    cli.jobs.protocol_arg = file;
    cli.jobs.render_threads = render_threads;
    cli.jobs.max_evaluations = max_evaluations;
    cli.jobs.quiet = quiet;
    const irl::runner::ProtocolJobsResult r = irl::runner::RunProtocolJobs(p, cli.jobs);
    if (r.output) PrintProtocol(*r.output, out);
    return r.exit_code;
  }
  const irl::runner::ProtocolOutput po = irl::runner::RunProtocol(p, opt);
  irl::runner::OutputDir dir(out);
  dir.Write("result.json", po.result.dump(2) + "\n");
  dir.Write("timing.json", po.timing.dump(2) + "\n");
  dir.Write("report.html", irl::reports::html::ProtocolReportHtml(po.result, po.timing));
  dir.Commit();
  return PrintProtocol(po, out);
}

std::string SelfExe() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe to start episode processes");
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

int CmdSuite(const std::string& file, irl::runner::SuiteRunOptions opt, const std::string& shard,
             bool list) {
  // Everything is validated before anything runs or is written.
  if (!shard.empty()) opt.shard = irl::runner::ParseShard(shard);
  const irl::runner::Suite suite = irl::runner::ReadSuite(file, opt.assets_dir);
  if (list) {
    std::cout << file << ": valid suite '" << suite.name << "', " << suite.entries.size()
              << " entries (content fnv1a64 " << suite.content_fnv1a64 << ")\n";
    for (std::size_t i = 0; i < suite.entries.size(); ++i) {
      if (opt.shard && !irl::runner::InShard(i, *opt.shard)) continue;
      const auto& e = suite.entries[i];
      std::cout << "  [" << i << "] " << e.name << "  " << e.scenario
                << (e.expect ? "  (expect replaced)" : "") << "\n";
    }
    return kExitOk;
  }
  opt.self_exe = SelfExe();
  opt.suite_arg = file;
  return irl::runner::RunSuite(suite, opt);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"irlbench: a deterministic simulation testbench for an interactive robot learning agent"};
  app.require_subcommand(1);
  std::string assets = DefaultAssets();
  app.add_option("--assets", assets, "assets folder (robot, objects)")->capture_default_str();

  auto* run = app.add_subcommand("run", "simulate a scenario; writes result.json, timing.json, episode.rec");
  std::string run_file, run_out;
  int render_threads = 0;
  bool no_record = false;
  run->add_option("scenario", run_file, "scenario file (JSON)")->required();
  run->add_option("--out", run_out, "output folder (replaced atomically)")->required();
  run->add_option("--render-threads", render_threads, "llvmpipe threads (LP_NUM_THREADS); results do not depend on it")
      ->check(CLI::Range(0, 256));
  run->add_flag("--no-record", no_record, "do not write episode.rec");
  std::string agent_state;
  run->add_option("--agent-state", agent_state,
                  "interaction scenarios: start from this agent state (an agent_state.json a run wrote)");
  bool replay_page = false;
  run->add_flag("--replay-html", replay_page,
                "also write replay.html for a passed episode (a failed one always gets it)");
  // Hidden, for `irlbench suite`'s child processes.
  std::string expect_json;
  bool progress_lines = false;
  run->add_option("--expect-json", expect_json, "thresholds replacing the scenario's expect (JSON)")->group("");
  run->add_flag("--progress-lines", progress_lines, "report ticks on stderr for the suite")->group("");

  auto* suite = app.add_subcommand(
      "suite", "run a suite: one child process per episode; writes episodes/, result.json, junit.xml, timing.json");
  suite->fallthrough();  // --assets after the subcommand too
  std::string suite_file, shard;
  irl::runner::SuiteRunOptions suite_opt;
  suite->add_option("suite", suite_file, "suite file (JSON)")->required();
  suite->add_option("--out", suite_opt.out_dir, "output folder")->required();
  suite->add_option("--jobs", suite_opt.jobs, "episodes at once (results do not depend on it)")
      ->check(CLI::Range(1, 256))->capture_default_str();
  suite->add_option("--shard", shard, "run the K-th of N slices (entries i with i % N == K-1), e.g. 1/2");
  suite->add_flag("--resume", suite_opt.resume, "keep complete episodes already in --out, run the others");
  suite->add_option("--episode-timeout", suite_opt.episode_timeout_s, "wall-clock limit per episode, s")
      ->check(CLI::PositiveNumber)->capture_default_str();
  suite->add_option("--episode-memory-mb", suite_opt.episode_memory_mb,
                    "address-space limit per episode process, MB (0: none)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  suite->add_option("--render-threads", suite_opt.render_threads,
                    "llvmpipe threads per episode (default: cores / jobs)");
  suite->add_flag("--quiet", suite_opt.quiet, "no progress output");
  bool suite_list = false;
  suite->add_flag("--list", suite_list, "validate the suite and its scenarios, list the entries (of the shard); run nothing");

  auto* merge = app.add_subcommand(
      "merge", "combine the outputs of `suite --shard K/N` (or `protocol --shard K/N`) runs into one result");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool merge_quiet = false;
  merge->add_option("shards", merge_dirs, "shard output folders")->required();
  merge->add_option("--out", merge_out, "output folder")->required();
  merge->add_flag("--quiet", merge_quiet, "less output");

  auto* validate = app.add_subcommand(
      "validate", "check input files without running anything: scenario, suite (with its scenarios), protocol, "
                  "agent state, decisions CSV (the kind is read from each file)");
  std::vector<std::string> validate_files;
  validate->add_option("files", validate_files, "the files to check")->required();

  auto* replay = app.add_subcommand("replay", "re-render recorded ticks, check their hashes, write frames as PNG");
  std::string rec_file, rec_out;
  int64_t frame = -1, from = -1, to = -1;
  bool timeline = false;
  replay->add_option("recording", rec_file, "episode.rec")->required();
  // Ticks are >= 0; -1 (the default) means "not given", so a negative value must not pass.
  // (Non-numbers are rejected by CLI11's conversion.)
  const CLI::Validator tick_check(
      [](std::string& v) -> std::string {
        return !v.empty() && v[0] == '-' ? "found " + v + "; expected a tick number >= 0" : "";
      },
      "TICK>=0");
  auto* frame_opt = replay->add_option("--frame", frame, "one control tick: prints its timeline entry and checks its wrist hash")->check(tick_check);
  replay->add_option("--from", from, "first tick of a range")->excludes(frame_opt)->check(tick_check);
  replay->add_option("--to", to, "last tick of a range (inclusive)")->excludes(frame_opt)->check(tick_check);
  replay->add_option("--out", rec_out, "folder for wrist_rgb / wrist_depth_mm (16-bit PNG, mm) / scene_rgb PNGs");
  replay->add_option("--render-threads", render_threads, "llvmpipe threads")->check(CLI::Range(0, 256));
  replay->add_flag("--timeline", timeline, "print the timeline entries of the replayed ticks");
  bool events = false;
  std::string replay_html;
  int html_every = 5;
  replay->add_flag("--events", events,
                   "list the ticks where something happened (one line each); alone, re-renders nothing");
  replay->add_option("--html", replay_html,
                     "write a replay page PAGE: one self-contained file, a slider over WebP frames with their hashes");
  replay->add_option("--html-every", html_every, "frames on the page: every K-th tick, plus every event tick")
      ->check(CLI::Range(1, 1000000))->capture_default_str();
  int html_quality = 80, html_shrink = 2;
  replay->add_option("--html-quality", html_quality, "WebP quality of the page's images")
      ->check(CLI::Range(1, 100))->capture_default_str();
  replay->add_option("--html-shrink", html_shrink, "the page's images are the render's size divided by K (1 = full size)")
      ->check(CLI::Range(1, 360))->capture_default_str();

  auto* metrics = app.add_subcommand(
      "metrics", "failure-prediction metrics (ROC, AUROC, AURC, NPV, ECE, ...) of a CSV of decisions tau,wrong; "
                 "prints one JSON object");
  std::string metrics_file;
  irl::reports::TrustMetricsOptions metrics_opt;
  metrics->add_option("csv", metrics_file, "CSV with a header and the columns tau (higher = riskier), wrong (0/1)")
      ->required();
  metrics->add_option("--threshold", metrics_opt.threshold, "t of the contingency table: ask iff tau >= t")
      ->capture_default_str();
  metrics->add_option("--beta", metrics_opt.beta, "false-positive-rate budget of TPR@beta-FPR and GS-beta, in [0, 1]")
      ->capture_default_str();
  metrics->add_option("--bins", metrics_opt.bins, "equal-width calibration bins over [0, 1] (ECE, MCE)")
      ->check(CLI::Range(1, 100000))->capture_default_str();

  auto* protocol = app.add_subcommand(
      "protocol", "run a protocol file (the thesis's grasping tables 4.2-4.6); writes result.json, timing.json, "
                  "report.html");
  std::string protocol_file, protocol_out;
  int protocol_max_eval = 0;
  bool protocol_quiet = false;
  protocol->add_option("file", protocol_file, "protocol file (JSON, \"kind\": \"protocol\")")->required();
  protocol->add_option("--out", protocol_out, "output folder (replaced atomically)")->required();
  protocol->add_option("--render-threads", render_threads, "llvmpipe threads (LP_NUM_THREADS); results do not depend on it")
      ->check(CLI::Range(0, 256));
  protocol->add_option("--max-evaluations", protocol_max_eval,
                       "evaluate only the first K evaluation poses (clutter: attempts) of each cell; 0 = all")
      ->check(CLI::Range(0, 100000));
  protocol->add_flag("--quiet", protocol_quiet, "no progress lines on stderr");
  ProtocolCli protocol_cli;
  protocol_cli.jobs.jobs = 0;
  protocol->add_option("--jobs", protocol_cli.jobs.jobs,
                       "cells at once, each in a child process (default: all in this process); results do not "
                       "depend on it")
      ->check(CLI::Range(1, 256));
  protocol->add_option("--shard", protocol_cli.shard, "run the K-th of N slices (cells i with i % N == K-1), e.g. 1/2");
  protocol->add_flag("--resume", protocol_cli.jobs.resume, "keep complete cells already in --out, run the others");
  protocol->add_option("--cell-timeout", protocol_cli.jobs.cell_timeout_s, "wall-clock limit per cell process, s")
      ->check(CLI::PositiveNumber)->capture_default_str();
  protocol->add_option("--cell-memory-mb", protocol_cli.jobs.cell_memory_mb,
                       "address-space limit per cell process, MB (0: none)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  protocol->add_flag("--list", protocol_cli.list, "validate the protocol, list its cells (of the shard); run nothing");
  protocol->add_option("--cell", protocol_cli.cell, "run one cell, write its part (for --jobs)")
      ->check(CLI::Range(0, 100000))->group("");

  irl::runner::CompareCliArgs compare_args;
  CLI::App* compare = irl::runner::AddCompareCommand(app, &compare_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  try {
    if (*compare) return irl::runner::RunCompareCommand(compare_args);
    if (*run) {
      return CmdRun(run_file, run_out, assets, render_threads, !no_record, expect_json, progress_lines,
                    replay_page, agent_state);
    }
    if (*suite) {
      suite_opt.assets_dir = assets;
      return CmdSuite(suite_file, suite_opt, shard, suite_list);
    }
    if (*merge) {
      if (irl::runner::IsProtocolShard(merge_dirs.front())) {
        const irl::runner::ProtocolJobsResult r =
            irl::runner::MergeProtocolShards(merge_dirs, merge_out, assets, merge_quiet);
        return r.output ? PrintProtocol(*r.output, merge_out) : r.exit_code;
      }
      return irl::runner::MergeShards(merge_dirs, merge_out, merge_quiet);
    }
    if (*validate) return irl::runner::RunValidateCommand(validate_files, assets);
    if (*metrics) return CmdMetrics(metrics_file, metrics_opt);
    if (*protocol) {
      return CmdProtocol(protocol_file, protocol_out, assets, render_threads, protocol_max_eval, protocol_quiet,
                         protocol_cli);
    }
    if (*replay) {
      return CmdReplay(rec_file, rec_out, frame, from, to, render_threads, timeline, events, replay_html, html_every,
                       html_quality, html_shrink, assets);
    }
  } catch (const irl::runner::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const irl::sim::SimError& e) {
    std::cerr << "simulator error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    // Anything else is not the user's input: a bug or a broken environment (exit 3).
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitBadInput;
}
