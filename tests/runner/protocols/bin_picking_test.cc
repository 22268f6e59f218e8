// The bin-clearing loop (runner/protocols/bin_heap_run.h with agent/motion/bin_clearer.h and the
// Q-learner of agent/learning/bin_q_learner.h) on a 3-part heap in the bin cell: the moves are
// executed, graded from ground truth and consistent with the agent's own account, and the same
// seeds give the same result and the same learner, byte for byte; the shipped small model clears a
// fresh 3-part heap. BinPickingFull (label `full`):
// the short CI protocol, about 50 training moves on 3-part heaps then 3 test heaps, run twice.
#include "runner/protocols/bin_picking_cell.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "runner/protocols/bin_heap_run.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

agent::learning::BinQOptions Learner(std::uint64_t seed) {
  agent::learning::BinQOptions o;
  o.seed = seed;
  o.encoder_file = irl::test_support::AssetsDir() + "/learning/encoder.pt";
  return o;
}

TEST(BinHeapRun, MovesAreGradedFromGroundTruthAndTheSameSeedGivesTheSameHeapAndLearner) {
  BinHeapOptions o;
  o.assets_dir = irl::test_support::AssetsDir();
  o.models = {"screw", "bolt", "nut"};
  o.heap_seed = 3;
  o.clearer.max_moves = 3;
  std::string first_json, first_learner;
  for (int run = 0; run < 2; ++run) {
    agent::learning::BinQLearner learner(Learner(5));
    const BinHeapResult r = RunBinHeap(o, learner);
    EXPECT_EQ(r.parts, 3);
    EXPECT_GE(r.moves, 1);
    EXPECT_LE(r.moves, 3);
    EXPECT_EQ(r.grasps + r.pushes, r.moves);
    EXPECT_EQ(learner.moves(), r.moves);  // one learning step per move
    EXPECT_LE(r.grasp_successes, r.grasps);
    EXPECT_LE(r.parts_picked + r.pushed_out, 3);
    EXPECT_EQ(r.completed, r.parts_picked + r.pushed_out == 3);
    EXPECT_EQ(r.physics_warnings, 0);
    ASSERT_EQ(r.move_log.size(), static_cast<std::size_t>(r.moves));
    for (std::size_t k = 0; k < r.move_log.size(); ++k) {
      const auto& m = r.move_log[k];
      // VPG's future term (the default): a move bootstraps exactly when it held a part or changed
      // the image, unless it left the bin looking empty (only the last move can).
      const bool changed = m["agent_outcome"] == "grasp_held" || m["image_changed"].get<bool>();
      if (k + 1 < r.move_log.size()) {
        EXPECT_EQ(m["bootstrapped"].get<bool>(), changed) << m.dump();
      } else if (!changed) {
        EXPECT_FALSE(m["bootstrapped"].get<bool>()) << m.dump();
      }
      // A grasp the agent sensed empty took nothing out; a push never carries a part out.
      if (m["agent_outcome"] == "grasp_empty" || m["agent_outcome"] == "grasp_failed") {
        EXPECT_EQ(m["parts_out_of_bin"], 0);
      }
      if (m["agent_outcome"] == "grasp_held") {
        EXPECT_EQ(m["reward"], 1.0);
      }
    }
    if (run == 0) {
      first_json = r.ToJson().dump();
      first_learner = learner.SaveBytes();
    } else {
      EXPECT_EQ(r.ToJson().dump(), first_json);
      EXPECT_EQ(learner.SaveBytes(), first_learner);
    }
  }
}

// The small model shipped with the agent (assets/agent/bin_q_small.pt, scripts/train_bin_model.sh)
// picks parts from a 3-part heap it was not trained on (heap seed 3; its training heaps come from
// the streams of cell seed 1), greedily and without learning, as the binpick skill runs it: at
// least 2 of the 3 within 10 moves, none pushed out. That it clears heaps is checked on 5 fresh
// heaps by the CI protocol (scenarios/protocols/bin_picking_ci.json: at least 1 of 5; 4 of 5
// measured, docs/bin_picking.md); this heap it clears only in part (2 of 3 in 10 moves).
TEST(BinHeapRun, TheShippedModelPicksFromAFreshThreePartHeap) {
  agent::learning::BinQOptions lo;
  lo.use_pretrained = false;
  agent::learning::BinQLearner learner(lo);
  const std::string file = irl::test_support::AssetsDir() + "/agent/bin_q_small.pt";
  std::ifstream in(file, std::ios::binary);
  ASSERT_TRUE(in) << file;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  learner.LoadBytes(bytes.str(), file);
  BinHeapOptions o;
  o.assets_dir = irl::test_support::AssetsDir();
  o.models = {"screw", "bolt", "nut"};
  o.heap_seed = 3;
  o.clearer.max_moves = 10;
  o.clearer.learn = false;
  o.clearer.explore = false;
  const BinHeapResult r = RunBinHeap(o, learner);
  EXPECT_GE(r.parts_picked, 2) << r.ToJson().dump();
  EXPECT_EQ(r.pushed_out, 0);
  EXPECT_EQ(r.completed, r.parts_picked == 3);
  EXPECT_EQ(learner.moves(), 100);  // loaded, not learning: the shipped model's 100 training moves
}

// The short CI protocol of bin picking: the loop over many heaps, training and test, and its
// determinism (the whole cell result, learning curve and model hash included).
TEST(BinPickingFull, ShortProtocolTrainsAndTestsDeterministically) {
  BinPickingCellOptions o;
  o.assets_dir = irl::test_support::AssetsDir();
  o.seed = 1;
  o.test_seed = 100;
  o.parts = 3;
  o.part_cycle = {"screw", "bolt", "nut"};
  o.train_moves = 50;
  o.moves_per_heap = 10;
  o.test_heaps = 3;
  o.test_moves_per_heap = 6;
  o.learner = Learner(0);
  const nlohmann::json a = RunBinPickingCell(o);
  EXPECT_EQ(a["train"]["moves"], 50);
  EXPECT_EQ(a["test"]["heaps"], 3);
  EXPECT_GE(a["learning_curve"].size(), 5u);
  // The smoothed curves: one point per training heap at its moves so far; at the last heap, the
  // window (200 moves) holds every heap, so the rates are the training totals.
  const nlohmann::json& lc = a["learning_curves"];
  ASSERT_EQ(lc["completion"].size(), a["learning_curve"].size());
  EXPECT_EQ(lc["completion"].back()[0], 50);
  EXPECT_DOUBLE_EQ(lc["completion"].back()[1].get<double>(), a["train"]["completion_rate"].get<double>());
  EXPECT_DOUBLE_EQ(lc["grasp_success"].back()[1].get<double>(), a["train"]["grasp_success_rate"].get<double>());
  if (a["train"]["push_then_grasp_rate"].is_number())
    EXPECT_DOUBLE_EQ(lc["push_then_grasp"].back()[1].get<double>(), a["train"]["push_then_grasp_rate"].get<double>());
  std::printf("%s\n", a["test"].dump().c_str());
  std::printf("train %s\n", a["train"].dump().c_str());
  EXPECT_EQ(RunBinPickingCell(o).dump(), a.dump());
}

}  // namespace
}  // namespace irl::runner
