// irlbench_episode_ratio: an episode's wall time divided by the bare physics of the same ticks.
//
//   irlbench_episode_ratio [--repeats N] [--json FILE] [--render-unread] SCENARIO...
//
// Per scenario: runs the episode in this process, exactly as `irlbench run` does (recording
// on), then re-steps the same compiled world through the recording's physics input
// (sim/physics_replay.h: the commands applied and the operators' edits; no rendering, no
// agent, no operators) and times only that stepping. Prints the episode's split from its
// timing.json figures (physics / render / agent, seconds of wall time) and the ratio
// episode wall / bare physics; bare physics is the best of --repeats re-steppings (default 1).
// --render-unread renders every scheduled camera frame, read by the agent or not
// (RunOptions::render_unread_frames), to compare with the default in the same build.
// A scenario named give_reuse_state*.json starts from the agent state the previous
// scenario of the list saved (as the thesis tests chain them).
//
// A benchmark, not a test: wall-clock figures differ from one run to the next (scripts/bench.sh).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/assets_location.h"
#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "runner/wall_clock.h"
#include "sim/physics_replay.h"
#include "sim/recording.h"
#include "sim/world.h"

namespace {

using Clock = irl::runner::WallClock;
using irl::runner::Seconds;

int Usage() {
  std::cerr << "usage: irlbench_episode_ratio [--repeats N] [--json FILE] [--render-unread] SCENARIO...\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 1;
  std::string json_out;
  bool render_unread = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--json" && i + 1 < argc) {
      json_out = argv[++i];
    } else if (a == "--render-unread") {
      render_unread = true;
    } else if (!a.empty() && a[0] == '-') {
      return Usage();
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) return Usage();

  nlohmann::json all = nlohmann::json::array();
  nlohmann::json previous_state = nullptr;
  int status = 0;
  for (const std::string& file : files) {
    try {
      const irl::runner::Scenario sc = irl::runner::ReadScenario(file, irl::runner::DefaultAssetsDir());
      irl::runner::RunOptions opt;
      opt.assets_dir = irl::runner::DefaultAssetsDir();
      opt.record = true;
      opt.render_unread_frames = render_unread;
      if (file.find("give_reuse_state") != std::string::npos) {
        opt.agent_state = previous_state;
        opt.agent_state_file = "(the previous scenario's agent_state.json)";
      }
      const irl::runner::EpisodeOutput ep = irl::runner::RunEpisode(sc, opt);
      previous_state = ep.agent_state;
      const irl::sim::Recording rec = irl::sim::ParseRecording(ep.recording, file + " (recording)");
      auto world = irl::sim::World::Create(sc.world);
      if (world->xml() != rec.world_xml) throw std::runtime_error("the recompiled world differs from the recorded one");

      double bare = 1e300;
      std::int64_t stepped = 0, compared = 0, identical = 0;
      for (int r = 0; r < repeats; ++r) {
        irl::sim::PhysicsReplay replay(*world, rec);
        Clock::duration t{};
        for (;;) {
          const auto t0 = Clock::now();
          const bool more = replay.Step();
          t += Clock::now() - t0;
          if (!more) break;
        }
        bare = std::min(bare, Seconds(t));
        stepped = replay.ticks_stepped();
        compared = replay.ticks_compared();
        identical = replay.ticks_identical();
      }
      const nlohmann::json& tm = ep.timing;
      const double wall = tm["wall_s"].get<double>();
      const double physics = tm["physics_s"].get<double>(), render = tm["render_s"].get<double>(),
                   agent = tm["agent_s"].get<double>();
      const double ratio = bare > 0 ? wall / bare : 0.0;
      std::printf("%s%s: %lld ticks (%.1f s simulated), episode wall %.2f s (physics %.2f, render %.2f, agent %.2f, "
                  "other %.2f); bare physics %.2f s (%lld ticks re-stepped, %lld/%lld bit-identical); "
                  "episode / bare physics = %.2fx\n",
                  sc.name.c_str(), render_unread ? " (every scheduled frame rendered)" : "",
                  static_cast<long long>(tm["ticks"].get<std::int64_t>()),
                  tm["sim_time_s"].get<double>(), wall, physics, render, agent, wall - physics - render - agent, bare,
                  static_cast<long long>(stepped), static_cast<long long>(identical),
                  static_cast<long long>(compared), ratio);
      std::fflush(stdout);
      all.push_back({{"scenario", file}, {"name", sc.name}, {"render_unread_frames", render_unread}, {"ticks", tm["ticks"]}, {"sim_time_s", tm["sim_time_s"]},
                     {"wall_s", wall}, {"physics_s", physics}, {"render_s", render}, {"agent_s", agent},
                     {"bare_physics_s", bare}, {"ticks_restepped", stepped}, {"ticks_compared", compared},
                     {"ticks_identical", identical}, {"ratio", ratio}});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", file.c_str(), e.what());
      status = 1;
    }
  }
  if (!json_out.empty()) std::ofstream(json_out) << all.dump(2) << "\n";
  return status;
}
