#include "runner/protocols/bin_heap_run.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "agent/agent.h"
#include "agent/geometry/robot_model.h"
#include "runner/episode/cell_prior.h"
#include "runner/input/object_library.h"
#include "runner/wall_clock.h"
#include "sim/ground_truth.h"
#include "sim/heap.h"
#include "sim/renderer.h"
#include "sim/state_edit.h"
#include "sim/world.h"

namespace irl::runner {
namespace {

const char* PrimitiveName(agent::learning::BinPrimitive p) {
  return p == agent::learning::BinPrimitive::kPush ? "push" : "grasp";
}

}  // namespace

nlohmann::json BinHeapResult::ToJson() const {
  return {{"parts", parts},
          {"moves", moves},
          {"completed", completed},
          {"agent_saw_empty", agent_saw_empty},
          {"grasps", grasps},
          {"grasp_successes", grasp_successes},
          {"parts_picked", parts_picked},
          {"pushes", pushes},
          {"pushes_followed", pushes_followed},
          {"pushes_then_grasp_success", pushes_then_grasp_success},
          {"pushed_out", pushed_out},
          {"pushed_over_walls", pushed_over_walls},
          {"parts_returned", parts_returned},
          {"settle_ticks", settle_ticks},
          {"ticks", ticks},
          {"physics_warnings", physics_warnings},
          {"move_log", move_log}};
}

BinHeapResult RunBinHeap(const BinHeapOptions& o, agent::learning::BinQLearner& learner) {
  const ObjectLibrary library(o.assets_dir + "/objects");
  std::vector<sim::ObjectModel> parts;
  for (const std::string& m : o.models) parts.push_back(library.Load(m));
  agent::AgentConfig config;
  config.urdf_path = o.assets_dir + "/robot/ur10e.urdf";
  const agent::geometry::RobotModel robot(config.urdf_path);
  const io::JointVector q_observe = agent::ObservationPose(robot, config);
  sim::WorldSpec spec;
  spec.robot_mjcf_path = o.assets_dir + "/robot/ur10e_2f85.xml";
  spec.cell = sim::CellKind::kBin;
  spec.objects = sim::HeapDrop(parts, o.heap_seed);
  spec.initial_joints = q_observe;
  spec.seed = o.heap_seed;
  const std::unique_ptr<const sim::World> world = sim::World::Create(spec);
  sim::SimState state(*world);
  BinHeapResult r;
  r.parts = static_cast<int>(parts.size());
  r.settle_ticks = sim::SettleObjects(*world, state).ticks;
  sim::RefreshKinematics(*world, state);
  sim::Renderer renderer(*world);
  agent::BinClearer clearer(robot, q_observe, CalibratedBinLayout(*world, state), learner, o.clearer);

  const auto in_bin = [&] {
    std::vector<bool> in(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) in[i] = sim::ObjectInBin(*world, state, static_cast<int>(i));
    return in;
  };
  const auto observe = [&](bool wrist) {
    io::Observation obs;
    obs.time_s = state.data()->time;
    obs.tick = state.tick;
    obs.joints = sim::ReadJoints(*world, state);
    if (wrist) {
      const double t0 = NowSeconds();
      obs.wrist = renderer.Render(state, world->wrist_camera(), "wrist");
      r.render_s += NowSeconds() - t0;
    }
    return obs;
  };
  std::vector<bool> before = in_bin();
  std::vector<int> removed_by_move, back_by_move;
  std::vector<int> exit_move(parts.size(), -1);   // per part: the move it last left the workspace in
  std::vector<bool> exit_outside(parts.size());   // ... and whether it was then beyond the walls
  std::vector<nlohmann::json> left_at;  // per move: where the parts that left the bin lie (K, m)
  const auto grade = [&](int k) {  // move k just ended: who left the bin during it
    const std::vector<bool> now = in_bin();
    int removed = 0, back = 0;
    nlohmann::json at = nlohmann::json::array();
    for (std::size_t i = 0; i < now.size(); ++i) {
      if (!before[i] && now[i]) {  // back in the workspace (e.g. off a wall's edge): in the heap again
        ++back;
        exit_move[i] = -1;
      }
      if (!before[i] || now[i]) continue;
      ++removed;
      const sim::FreePose q = sim::ObjectPose(*world, state, static_cast<int>(i));
      const double x = q[0] - sim::kWorkspaceCentreX, y = q[1] - sim::kWorkspaceCentreY;
      const sim::BinSpec& bin = world->spec().bin;
      const bool in_wall = std::max(std::abs(x), std::abs(y)) <= bin.inner_half_size_m + bin.wall_thickness_m;
      exit_move[i] = k;
      exit_outside[i] = !in_wall;
      at.push_back({{"object", world->objects()[i].id},
                    {"x_K", x},
                    {"y_K", y},
                    {"z_above_table", q[2] - sim::kTableTopZ},
                    {"where", in_wall ? "in_wall" : "outside"}});
    }
    left_at.push_back(at);
    before = now;
    const agent::BinMove& m = clearer.moves()[k];
    const bool grasp = m.action.primitive == agent::learning::BinPrimitive::kGrasp;
    if (grasp) {
      ++r.grasps;
      r.grasp_successes += removed > 0;
    } else {
      ++r.pushes;
    }
    r.parts_returned += back;
    removed_by_move.push_back(removed);
    back_by_move.push_back(back);
  };

  clearer.Start(observe(false));
  int started = 0;
  std::int64_t move_start_tick = 0;
  while (!clearer.Done()) {
    const io::Observation obs = observe(clearer.WantsWrist());
    const double t_agent = NowSeconds();
    const io::ArmCommand cmd = clearer.Tick(obs);
    r.agent_s += NowSeconds() - t_agent;
    if (clearer.moves_started() != started || clearer.Done()) {
      if (started > 0) grade(started - 1);
      started = clearer.moves_started();
      move_start_tick = r.ticks;
    }
    if (clearer.Done()) break;
    const double t_physics = NowSeconds();
    sim::ApplyCommand(*world, state, cmd);
    sim::StepTick(*world, state);
    r.physics_s += NowSeconds() - t_physics;
    if (++r.ticks - move_start_tick > o.max_ticks_per_move)
      throw std::runtime_error("bin heap (seed " + std::to_string(o.heap_seed) + "): move " + std::to_string(started) +
                               " did not finish within " + std::to_string(o.max_ticks_per_move) + " ticks (phase " +
                               clearer.Phase() + ")");
  }
  r.moves = static_cast<int>(clearer.moves().size());
  r.agent_saw_empty = clearer.SawEmpty();
  const std::vector<bool> end = in_bin();
  r.completed = std::none_of(end.begin(), end.end(), [](bool b) { return b; });
  r.physics_warnings = state.physics_warnings;
  // Each part out at the end counts once, for the move it last left in.
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (end[i] || exit_move[i] < 0) continue;
    if (clearer.moves()[exit_move[i]].action.primitive == agent::learning::BinPrimitive::kGrasp) {
      ++r.parts_picked;
    } else {
      ++r.pushed_out;
      r.pushed_over_walls += exit_outside[i];
    }
  }
  for (int k = 0; k < r.moves; ++k) {
    const agent::BinMove& m = clearer.moves()[k];
    const bool push = m.action.primitive == agent::learning::BinPrimitive::kPush;
    if (push && k + 1 < r.moves) {
      ++r.pushes_followed;
      const agent::BinMove& next = clearer.moves()[k + 1];
      r.pushes_then_grasp_success += next.action.primitive == agent::learning::BinPrimitive::kGrasp && removed_by_move[k + 1] > 0;
    }
    r.move_log.push_back({{"primitive", PrimitiveName(m.action.primitive)},
                       {"rotation", m.action.rotation},
                       {"cell", {m.action.row, m.action.col}},
                       {"explored", m.action.explored},
                       {"q", m.action.q},
                       {"agent_outcome", m.outcome},
                       {"reward", m.reward},
                       {"image_changed", m.image_changed},
                       {"bootstrapped", m.bootstrapped},
                       {"parts_out_of_bin", removed_by_move[k]},
                       {"parts_back_in_bin", back_by_move[k]},
                       {"parts_left_at", left_at[k]}});
  }
  return r;
}

}  // namespace irl::runner
