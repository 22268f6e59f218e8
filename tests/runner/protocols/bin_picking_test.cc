// The bin-clearing loop (runner/protocols/bin_heap_run.h with agent/motion/bin_clearer.h and the
// Q-learner of agent/learning/bin_q_learner.h) on a 3-part heap in the bin cell: the moves are
// executed, graded from ground truth and consistent with the agent's own account, and the same
// seeds give the same result and the same learner, byte for byte. BinPickingFull (label `full`):
// the short CI protocol, about 50 training moves on 3-part heaps then 3 test heaps, run twice.
#include "runner/protocols/bin_picking_cell.h"

#include <gtest/gtest.h>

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
    for (const auto& m : r.move_log) {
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
  std::printf("%s\n", a["test"].dump().c_str());
  std::printf("train %s\n", a["train"].dump().c_str());
  EXPECT_EQ(RunBinPickingCell(o).dump(), a.dump());
}

}  // namespace
}  // namespace irl::runner
