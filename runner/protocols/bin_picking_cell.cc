#include "runner/protocols/bin_picking_cell.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "runner/protocols/bin_heap_run.h"
#include "sim/io/seed.h"
#include "sim/hash.h"

namespace irl::runner {
namespace {

std::string Fnv1a64Hex(const std::string& bytes) { return sim::HashHex(sim::Fnv1a64(bytes.data(), bytes.size())); }

std::vector<std::string> HeapModels(const BinPickingCellOptions& o) {
  std::vector<std::string> m;
  for (int i = 0; i < o.parts; ++i) m.push_back(o.part_cycle[i % o.part_cycle.size()]);
  return m;
}

// Rates as fractions, null when nothing was counted.
nlohmann::json Rate(int num, int den) { return den > 0 ? nlohmann::json(static_cast<double>(num) / den) : nlohmann::json(); }

// The pushes of a heap that took parts out of the bin, with where those parts lie.
void AddPushedOut(const char* phase, int heap, const BinHeapResult& r, nlohmann::json* events) {
  for (std::size_t k = 0; k < r.move_log.size(); ++k) {
    const nlohmann::json& m = r.move_log[k];
    if (m["primitive"] == "push" && m["parts_out_of_bin"].get<int>() > 0)
      events->push_back({{"phase", phase}, {"heap", heap}, {"move", k}, {"parts", m["parts_left_at"]}});
  }
}

struct Totals {
  int heaps = 0, completed = 0, moves = 0, moves_completed = 0, grasps = 0, grasp_successes = 0, pushes_followed = 0,
      pushes_then_grasp = 0, pushes = 0, pushed_out = 0, pushed_over_walls = 0, parts_picked = 0, physics_warnings = 0;
  void Add(const BinHeapResult& r) {
    ++heaps;
    completed += r.completed;
    moves += r.moves;
    moves_completed += r.completed ? r.moves : 0;
    grasps += r.grasps;
    grasp_successes += r.grasp_successes;
    pushes += r.pushes;
    pushes_followed += r.pushes_followed;
    pushes_then_grasp += r.pushes_then_grasp_success;
    pushed_out += r.pushed_out;
    pushed_over_walls += r.pushed_over_walls;
    parts_picked += r.parts_picked;
    physics_warnings += r.physics_warnings;
  }
  nlohmann::json ToJson() const {
    return {{"heaps", heaps},
            {"completed", completed},
            {"completion_rate", Rate(completed, heaps)},
            {"moves", moves},
            {"grasps", grasps},
            {"grasp_success_rate", Rate(grasp_successes, grasps)},
            {"pushes", pushes},
            {"push_then_grasp_rate", Rate(pushes_then_grasp, pushes_followed)},
            {"parts_picked", parts_picked},
            {"parts_pushed_out", pushed_out},
            {"parts_pushed_over_walls", pushed_over_walls},
            {"moves_per_completion", completed > 0 ? nlohmann::json(static_cast<double>(moves_completed) / completed)
                                                   : nlohmann::json()},
            {"physics_warnings", physics_warnings}};
  }
};

// The learning curves of a training run: at the end of each training heap, the completion rate
// of the heaps that ended within the last window_moves moves and the grasp success and
// push-then-grasp rates of their moves, as [moves so far, rate] (rate null when nothing counted).
nlohmann::json SmoothedCurves(const nlohmann::json& heaps, int window_moves) {
  nlohmann::json completion = nlohmann::json::array(), grasp = nlohmann::json::array(), push = nlohmann::json::array();
  for (std::size_t i = 0; i < heaps.size(); ++i) {
    const int end = heaps[i]["moves_so_far"].get<int>();
    int n = 0, done = 0, grasps = 0, held = 0, followed = 0, then_grasp = 0;
    for (std::size_t j = i + 1; j-- > 0;) {
      if (heaps[j]["moves_so_far"].get<int>() <= end - window_moves) break;
      ++n;
      done += heaps[j]["completed"].get<bool>();
      grasps += heaps[j]["grasps"].get<int>();
      held += heaps[j]["grasp_successes"].get<int>();
      followed += heaps[j]["pushes_followed"].get<int>();
      then_grasp += heaps[j]["pushes_then_grasp_success"].get<int>();
    }
    completion.push_back({end, Rate(done, n)});
    grasp.push_back({end, Rate(held, grasps)});
    push.push_back({end, Rate(then_grasp, followed)});
  }
  return {{"window_moves", window_moves}, {"completion", completion}, {"grasp_success", grasp}, {"push_then_grasp", push}};
}

}  // namespace

const char* BinPushRewardName(agent::BinPushReward reward) {
  return reward == agent::BinPushReward::kDispersion ? "dispersion" : "image_change";
}

nlohmann::json RunBinPickingCell(const BinPickingCellOptions& o, BinPickingTiming* timing) {
  if (o.parts < 1 || o.part_cycle.empty() || o.train_moves < 0 || o.moves_per_heap < 1 || o.test_heaps < 0 ||
      o.test_moves_per_heap < 1)
    throw std::invalid_argument("RunBinPickingCell: parts, moves_per_heap, test_moves_per_heap >= 1 and a part cycle are required");
  agent::learning::BinQOptions lo = o.learner;
  lo.seed = io::StreamSeed(o.seed, "bin.learner");
  if (lo.use_pretrained && lo.encoder_file.empty()) lo.encoder_file = o.assets_dir + "/learning/encoder.pt";
  if (!o.model_in.empty()) lo.use_pretrained = false;  // the saved networks replace the initial weights
  agent::learning::BinQLearner learner(lo);
  std::string start_hash;
  if (!o.model_in.empty()) {
    std::ifstream in(o.model_in, std::ios::binary);
    if (!in) throw std::runtime_error("RunBinPickingCell: cannot read '" + o.model_in + "'");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    learner.LoadBytes(bytes.str(), o.model_in);
    start_hash = Fnv1a64Hex(bytes.str());
  }
  BinPickingTiming clock;
  const auto time = [&](const BinHeapResult& r) {
    clock.agent_s += r.agent_s;
    clock.physics_s += r.physics_s;
    clock.render_s += r.render_s;
    clock.ticks += r.ticks;
  };
  BinHeapOptions heap;
  heap.assets_dir = o.assets_dir;
  heap.models = HeapModels(o);
  heap.clearer = o.clearer;
  heap.clearer.reward = o.reward;

  // Training: heaps until train_moves moves; the last heap stops at the budget.
  Totals train;
  nlohmann::json pushed_out_events = nlohmann::json::array();
  nlohmann::json curve = nlohmann::json::array();
  const int moves_before = learner.moves();  // a loaded learner's moves
  for (int h = 0; learner.moves() - moves_before < o.train_moves; ++h) {
    heap.heap_seed = io::StreamSeed(o.seed, "bin.train.heap." + std::to_string(h));
    heap.clearer.max_moves = std::min(o.moves_per_heap, o.train_moves - (learner.moves() - moves_before));
    heap.clearer.learn = true;
    heap.clearer.explore = true;
    const BinHeapResult r = RunBinHeap(heap, learner);
    time(r);
    train.Add(r);
    curve.push_back({{"heap", h}, {"moves_so_far", learner.moves()}, {"moves", r.moves}, {"completed", r.completed},
                     {"parts_picked", r.parts_picked}, {"pushed_out", r.pushed_out}, {"grasps", r.grasps},
                     {"grasp_successes", r.grasp_successes}, {"pushes", r.pushes}, {"pushes_followed", r.pushes_followed},
                     {"pushes_then_grasp_success", r.pushes_then_grasp_success}, {"epsilon", learner.Epsilon()}});
    AddPushedOut("train", h, r, &pushed_out_events);
    if (o.progress)
      o.progress("train heap " + std::to_string(h) + ": " + std::to_string(r.moves) + " moves, " +
                 std::to_string(r.parts_picked) + "/" + std::to_string(r.parts) + " picked" +
                 (r.completed ? ", cleared" : "") + " (" + std::to_string(learner.moves()) + " moves so far)");
    if (r.moves == 0) throw std::runtime_error("RunBinPickingCell: a training heap made no move");
  }
  const std::string model = learner.SaveBytes();
  if (!o.model_out.empty()) {
    std::ofstream out(o.model_out, std::ios::binary);
    out << model;
    if (!out) throw std::runtime_error("RunBinPickingCell: cannot write '" + o.model_out + "'");
  }

  // Test: greedy, no learning, fresh heaps.
  Totals test;
  nlohmann::json heaps = nlohmann::json::array();
  for (int h = 0; h < o.test_heaps; ++h) {
    heap.heap_seed = io::StreamSeed(o.test_seed, "bin.test.heap." + std::to_string(h));
    heap.clearer.max_moves = o.test_moves_per_heap;
    heap.clearer.learn = o.test_learns;
    heap.clearer.explore = false;
    if (o.test_learns) learner.LoadBytes(model, "the trained learner");  // every heap from the trained one
    const BinHeapResult r = RunBinHeap(heap, learner);
    time(r);
    test.Add(r);
    AddPushedOut("test", h, r, &pushed_out_events);
    nlohmann::json j = r.ToJson();
    j.erase("move_log");
    heaps.push_back(j);
    if (o.progress)
      o.progress("test heap " + std::to_string(h) + ": " + std::to_string(r.moves) + " moves, " +
                 std::to_string(r.parts_picked) + "/" + std::to_string(r.parts) + " picked" + (r.completed ? ", cleared" : ""));
  }
  if (timing) *timing = clock;
  nlohmann::json result = {{"reward", BinPushRewardName(o.reward)},
          {"future_term", o.clearer.future == agent::BinFutureTerm::kAlways ? "always" : "changed"},
          {"test_learns", o.test_learns},
          {"seed", o.seed},
          {"parts", o.parts},
          {"train", train.ToJson()},
          {"learning_curve", curve},
          {"learning_curves", SmoothedCurves(curve, o.curve_window_moves)},
          {"test", test.ToJson()},
          {"test_heaps", heaps},
          {"pushed_out_events", pushed_out_events},
          {"model_hash", Fnv1a64Hex(model)}};
  if (!start_hash.empty()) result["start_model_hash"] = start_hash;
  return result;
}

}  // namespace irl::runner
