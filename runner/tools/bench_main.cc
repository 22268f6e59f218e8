// irlbench_bench: irlbench's stepping and rendering against raw MuJoCo on the same compiled
// scene (the smoke scenario's). Prints one JSON object. Wall-clock figures: not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "runner/assets_location.h"
#include "runner/input/scenario.h"
#include "runner/wall_clock.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace {

using Clock = irl::runner::WallClock;
using irl::runner::Seconds;

}  // namespace

int main(int argc, char** argv) {
  const std::string scenario = argc > 1 ? argv[1] : "scenarios/smoke/pick_by_part.json";
  const std::string assets = argc > 2 ? argv[2] : irl::runner::DefaultAssetsDir();
  const int steps = 20000, frames = 200, repeats = 3;
  const irl::runner::Scenario sc = irl::runner::ReadScenario(scenario, assets);
  auto world = irl::sim::World::Create(sc.world);
  const mjModel* m = world->model();

  // Physics: raw mj_step on a bare mjData vs irlbench's Step (with the controller's gravity
  // compensation). Interleaved, best of `repeats`.
  double raw_best = 1e9, irl_best = 1e9;
  for (int r = 0; r < repeats; ++r) {
    {
      irl::sim::SimState s(*world);  // same initial state
      mjData* d = s.data();
      const auto t0 = Clock::now();
      for (int i = 0; i < steps; ++i) mj_step(m, d);
      raw_best = std::min(raw_best, Seconds(Clock::now() - t0));
    }
    {
      irl::sim::SimState s(*world);
      const auto t0 = Clock::now();
      irl::sim::Step(*world, s, steps);
      irl_best = std::min(irl_best, Seconds(Clock::now() - t0));
    }
  }

  // Rendering: raw mjv_updateScene + mjr_render + mjr_readPixels vs irlbench's Render
  // (adds the vertical flip and metric depth conversion), same context and resolution.
  irl::sim::SimState s(*world);
  irl::sim::RefreshKinematics(*world, s);
  irl::sim::Renderer renderer(*world);
  const int w = world->image_width(), h = world->image_height();
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3);
  std::vector<float> depth(static_cast<std::size_t>(w) * h);
  // Paired repeats (raw then irlbench, back to back): the median of the paired ratios is
  // robust to the drift of a shared virtual machine; best-of-repeats rates are printed too.
  const int render_repeats = 9;
  double raw_r = 1e9, irl_r = 1e9;
  std::vector<double> ratios;
  irl::io::RgbdFrame f;
  for (int r = 0; r < render_repeats; ++r) {
    auto t0 = Clock::now();
    for (int i = 0; i < frames; ++i) renderer.RenderRaw(s, world->wrist_camera(), rgb.data(), depth.data());
    const double raw = Seconds(Clock::now() - t0);
    t0 = Clock::now();
    for (int i = 0; i < frames; ++i) renderer.RenderInto(s, world->wrist_camera(), "wrist", &f);
    const double irl = Seconds(Clock::now() - t0);
    if (!f.valid()) return 3;
    raw_r = std::min(raw_r, raw);
    irl_r = std::min(irl_r, irl);
    ratios.push_back(irl / raw);
  }
  std::sort(ratios.begin(), ratios.end());

  nlohmann::json out = {
      {"scene", scenario},
      {"physics", {{"steps", steps},
                   {"raw_mj_step_per_s", steps / raw_best},
                   {"irlbench_step_per_s", steps / irl_best},
                   {"time_ratio_irlbench_over_raw", irl_best / raw_best}}},
      {"render", {{"frames", frames}, {"width", w}, {"height", h},
                  {"raw_fps", frames / raw_r},
                  {"irlbench_fps", frames / irl_r},
                  {"time_ratio_irlbench_over_raw", ratios[ratios.size() / 2]},
                  {"time_ratio_min", ratios.front()},
                  {"time_ratio_max", ratios.back()}}},
  };
  std::cout << out.dump(2) << "\n";
  return 0;
}
