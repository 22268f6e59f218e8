// irlbench: the command line. Exit codes: 0 ran and met its thresholds; 1 ran and a
// threshold failed (or a replay found a mismatch); 2 bad input or usage.
#include <cstdlib>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "runner/episode.h"
#include "runner/input_error.h"
#include "runner/output_dir.h"
#include "runner/replay.h"
#include "runner/scenario.h"
#include "sim/sim_error.h"

#ifndef IRL_ASSETS_DIR
#define IRL_ASSETS_DIR "assets"
#endif

namespace {

constexpr int kExitOk = 0;
constexpr int kExitThreshold = 1;
constexpr int kExitBadInput = 2;

std::string DefaultAssets() {
  const char* env = std::getenv("IRLBENCH_ASSETS");
  return env && *env ? env : IRL_ASSETS_DIR;
}

// llvmpipe reads LP_NUM_THREADS when the first GL context is created.
void SetRenderThreads(int n) {
  if (n > 0) setenv("LP_NUM_THREADS", std::to_string(n).c_str(), 1);
}

int CmdRun(const std::string& file, const std::string& out, const std::string& assets,
           int render_threads, bool record) {
  using irl::runner::InputError;
  irl::runner::Scenario sc = irl::runner::ReadScenario(file, assets);
  SetRenderThreads(render_threads);
  irl::runner::RunOptions opt;
  opt.assets_dir = assets;
  opt.record = record;
  const irl::runner::EpisodeOutput ep = irl::runner::RunEpisode(sc, opt);
  irl::runner::OutputDir dir(out);
  dir.Write("result.json", ep.result.dump(2) + "\n");
  dir.Write("timing.json", ep.timing.dump(2) + "\n");
  if (record) dir.Write("episode.rec", ep.recording);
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
  std::cout << "result: " << out << "/result.json\n";
  return ep.thresholds_met ? kExitOk : kExitThreshold;
}

int CmdValidate(const std::string& file, const std::string& assets) {
  const irl::runner::Scenario sc = irl::runner::ReadScenario(file, assets);
  std::cout << file << ": valid scenario '" << sc.name << "' (" << sc.world.objects.size()
            << " object(s), seed " << sc.seed << ")\n";
  return kExitOk;
}

int CmdReplay(const std::string& rec, const std::string& out, int64_t frame, int64_t from,
              int64_t to, int render_threads, bool print_timeline) {
  SetRenderThreads(render_threads);
  irl::runner::ReplayOptions opt;
  opt.recording_path = rec;
  opt.out_dir = out;
  if (frame >= 0) {
    opt.from = frame;
    opt.to = frame;
  } else {
    if (from >= 0) opt.from = from;
    if (to >= 0) opt.to = to;
  }
  const irl::runner::ReplayReport r = irl::runner::Replay(opt);
  const int64_t first = opt.from.value_or(0);
  if (print_timeline) {
    for (std::size_t i = 0; i < r.timeline.size(); ++i) {
      if (r.timeline[i] != "{}") std::cout << "tick " << first + static_cast<int64_t>(i) << " " << r.timeline[i] << "\n";
    }
  }
  std::cout << "replayed " << r.ticks_checked << " of " << r.ticks_in_recording << " ticks";
  if (!out.empty()) std::cout << ", " << r.files_written.size() << " files in " << out;
  std::cout << "\n";
  if (!r.mismatched_ticks.empty()) {
    std::cout << "MISMATCH: the re-rendered wrist frame differs from the recording at "
              << r.mismatched_ticks.size() << " tick(s), first at tick " << r.mismatched_ticks.front()
              << "\n";
    return kExitThreshold;
  }
  std::cout << "all wrist frames match the recorded hashes\n";
  return kExitOk;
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
  run->add_option("--render-threads", render_threads, "llvmpipe threads (LP_NUM_THREADS); results do not depend on it");
  run->add_flag("--no-record", no_record, "do not write episode.rec");

  auto* validate = app.add_subcommand("validate", "check a scenario file without running it");
  std::string validate_file;
  validate->add_option("scenario", validate_file, "scenario file (JSON)")->required();

  auto* replay = app.add_subcommand("replay", "re-render recorded ticks, check their hashes, write frames as PNG");
  std::string rec_file, rec_out;
  int64_t frame = -1, from = -1, to = -1;
  bool timeline = false;
  replay->add_option("recording", rec_file, "episode.rec")->required();
  auto* frame_opt = replay->add_option("--frame", frame, "one control tick");
  replay->add_option("--from", from, "first tick of a range")->excludes(frame_opt);
  replay->add_option("--to", to, "last tick of a range (inclusive)")->excludes(frame_opt);
  replay->add_option("--out", rec_out, "folder for wrist_rgb / wrist_depth_mm (16-bit PNG, mm) / scene_rgb PNGs");
  replay->add_option("--render-threads", render_threads, "llvmpipe threads");
  replay->add_flag("--timeline", timeline, "print the timeline entries of the replayed ticks");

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
    if (*run) return CmdRun(run_file, run_out, assets, render_threads, !no_record);
    if (*validate) return CmdValidate(validate_file, assets);
    if (*replay) return CmdReplay(rec_file, rec_out, frame, from, to, render_threads, timeline);
  } catch (const irl::runner::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const irl::sim::SimError& e) {
    std::cerr << "simulator error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitBadInput;
}
