// Benchmark (not a test) of scripts/bench.sh: the wall time of one counterfactual grasp trial
// (runner/episode/grasp_trial.h) of the library screwdriver's handle from the observation pose, no
// rendering. Prints the median of 5 trials with the robot model preloaded, and one trial that
// reads the URDF itself.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <vector>

#include "agent/geometry/robot_model.h"
#include "runner/assets_location.h"
#include "runner/episode/grasp_trial.h"
#include "runner/input/object_library.h"
#include "sim/ground_truth.h"
#include "sim/world.h"

int main() {
  using namespace irl;
  using Clock = std::chrono::steady_clock;
  try {
    const runner::ObjectLibrary lib(irl::runner::DefaultAssetsDir() + "/objects");
    sim::WorldSpec spec;
    spec.robot_mjcf_path = irl::runner::DefaultAssetsDir() + "/robot/ur10e_2f85.xml";
    sim::ObjectInstance o;
    o.id = "sd";
    o.model = lib.Load("screwdriver");
    spec.objects = {o};
    const auto world = sim::World::Create(spec);
    sim::SimState state(*world);
    for (int i = 0; i < 25; ++i) sim::StepTick(*world, state);
    sim::RefreshKinematics(*world, state);
    io::Grasp g;
    double width = 0.0;
    sim::GraspForPart(*world, state, 0, "handle", &g, &width);

    const agent::geometry::RobotModel robot(irl::runner::DefaultAssetsDir() + "/robot/ur10e.urdf");
    runner::GraspTrialOptions options;
    options.robot_model = &robot;
    options.preferences["screwdriver"] = {{"handle"}, {"shaft"}};
    std::vector<double> walls;
    runner::GraspTrialResult r;
    for (int k = 0; k < 5; ++k) {
      const auto t0 = Clock::now();
      r = runner::CounterfactualGrasp(*world, state, g, options);
      walls.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(walls.begin(), walls.end());
    const double wall = walls[walls.size() / 2];
    options.robot_model = nullptr;
    options.urdf_path = irl::runner::DefaultAssetsDir() + "/robot/ur10e.urdf";
    const auto t0 = Clock::now();
    runner::CounterfactualGrasp(*world, state, g, options);
    const double wall_urdf = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf(
        "counterfactual grasp trial (screwdriver handle, no rendering): wall %.3f s median of 5 "
        "(min %.3f), %.2f s simulated in %lld ticks, %.1f x real time, held %s, wrong %s; "
        "reading the URDF too: %.3f s\n",
        wall, walls.front(), r.sim_time_s, static_cast<long long>(r.ticks), r.sim_time_s / wall,
        r.held ? "yes" : "no", r.wrong ? "yes" : "no", wall_urdf);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "irlbench_trial_bench: %s\n", e.what());
    return 1;
  }
}
