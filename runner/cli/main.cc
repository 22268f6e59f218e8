// irlbench: the command line. Exit codes: 0 ran and met its thresholds; 1 ran and a
// threshold failed (or a replay found a mismatch); 2 bad input or usage.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "reports/trust_metrics.h"
#include "runner/assets_location.h"
#include "runner/cli/compare_command.h"
#include "runner/cli/metrics_command.h"
#include "runner/cli/protocol_command.h"
#include "runner/cli/replay_command.h"
#include "runner/cli/run_command.h"
#include "runner/cli/suite_command.h"
#include "runner/cli/validate_command.h"
#include "runner/exit_codes.h"
#include "runner/input/input_error.h"
#include "runner/protocols/protocol_runner.h"
#include "runner/suite/suite_runner.h"
#include "sim/sim_error.h"

namespace {

using irl::runner::kExitBadInput;
using irl::runner::kExitFailed;
using irl::runner::kExitInternal;
using irl::runner::kExitOk;

// --assets default: $IRLBENCH_ASSETS, else next to the binary or the checkout.
std::string DefaultAssets() {
  const char* env = std::getenv("IRLBENCH_ASSETS");
  return env && *env ? env : irl::runner::DefaultAssetsDir();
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
  irl::runner::ProtocolCli protocol_cli;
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
      return irl::runner::CmdRun(run_file, run_out, assets, render_threads, !no_record, expect_json, progress_lines,
                    replay_page, agent_state);
    }
    if (*suite) {
      suite_opt.assets_dir = assets;
      return irl::runner::CmdSuite(suite_file, suite_opt, shard, suite_list);
    }
    if (*merge) {
      if (irl::runner::IsProtocolShard(merge_dirs.front())) {
        const irl::runner::ProtocolJobsResult r =
            irl::runner::MergeProtocolShards(merge_dirs, merge_out, assets, merge_quiet);
        return r.output ? irl::runner::PrintProtocol(*r.output, merge_out) : r.exit_code;
      }
      return irl::runner::MergeShards(merge_dirs, merge_out, merge_quiet);
    }
    if (*validate) return irl::runner::RunValidateCommand(validate_files, assets);
    if (*metrics) return irl::runner::CmdMetrics(metrics_file, metrics_opt);
    if (*protocol) {
      return irl::runner::CmdProtocol(protocol_file, protocol_out, assets, render_threads, protocol_max_eval, protocol_quiet,
                         protocol_cli);
    }
    if (*replay) {
      return irl::runner::CmdReplay(rec_file, rec_out, frame, from, to, render_threads, timeline, events, replay_html, html_every,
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
