#include "runner/cli/run_command.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <optional>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/html/episode_report.h"
#include "reports/html/replay_page.h"
#include "reports/timeline_description.h"
#include "runner/episode/episode.h"
#include "runner/episode/replay.h"
#include "runner/exit_codes.h"
#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"
#include "runner/input/scenario.h"
#include "runner/output_dir.h"
#include "sim/sim_error.h"

namespace irl::runner {

namespace fs = std::filesystem;

namespace {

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
                               const nlohmann::json& decision_pictures, const std::string& assets) {
  irl::runner::ReplayOptions opt;
  for (const nlohmann::json& p : decision_pictures) {
    opt.html_pictures.push_back({p.at("tick").get<std::int64_t>(), p.at("caption").get<std::string>(), p.at("src").get<std::string>()});
  }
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

}  // namespace

void SetRenderThreads(int n) {
  if (n > 0) setenv("LP_NUM_THREADS", std::to_string(n).c_str(), 1);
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
  // What the script that saved the state taught (the question oracle's ground truth), if there.
  std::optional<irl::runner::ScriptKnowledge> taught;
  if (!agent_state.empty()) {
    const std::string taught_file = irl::runner::TaughtFileFor(agent_state);
    if (fs::is_regular_file(taught_file)) {
      taught = irl::runner::ParseScriptKnowledge(irl::runner::ReadTextFile(taught_file), taught_file);
    }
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
  opt.taught = taught;
  if (progress_lines) InstallProgressReporting(&opt);
  const irl::runner::EpisodeOutput ep = irl::runner::RunEpisode(sc, opt);
  irl::runner::OutputDir dir(out);
  dir.Write("result.json", ep.result.dump(2) + "\n");
  dir.Write("timing.json", ep.timing.dump(2) + "\n");
  if (record) dir.Write("episode.rec", ep.recording);
  if (!ep.agent_state.is_null()) dir.Write("agent_state.json", ep.agent_state.dump(2) + "\n");
  if (ep.taught) dir.Write(irl::runner::TaughtFileFor("agent_state.json"), irl::runner::ScriptKnowledgeText(*ep.taught));
  // A failed episode (or any, with --replay-html) gets its replay page; report.html links it.
  std::string replay_href;
  if (record && (!ep.thresholds_met || replay_page)) replay_href = WriteRunReplayPage(dir.temp_dir(), sc.name, ep.result, ep.decision_pictures, assets);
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

}  // namespace irl::runner
