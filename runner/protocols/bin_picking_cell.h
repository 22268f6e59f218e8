// One cell of the bin-picking protocol (thesis 4.2: a push reward variant x a training seed): a
// fresh BinQLearner trained for train_moves moves over successive heaps (each cleared until the
// agent sees it empty or moves_per_heap moves), then tested greedily on test_heaps fresh heaps
// (without learning, or with test_learns learning online from the trained learner on each heap,
// as VPG's test runs do), every heap graded from ground truth (bin_heap_run.h).
//
// With model_in the learner starts from a saved one (its networks and counters, so epsilon goes
// on from its move count) instead of fresh weights.
//
// Heaps: parts cycle through `part_cycle` (screw, bolt, screw, nut, screw, ... by default);
// training heap h drops from io::StreamSeed(seed, "bin.train.heap.<h>"), test heap h from
// io::StreamSeed(test_seed, "bin.test.heap.<h>") (the same test heaps for every cell of a
// protocol). The learner's seed is io::StreamSeed(seed, "bin.learner").
//
// Result (deterministic): the test metrics (completion rate, grasp success, pushes followed by a
// successful grasp, parts pushed out of the workspace, moves per completion), the training
// totals, the learning curve (per training heap: the moves made so far, whether it was cleared,
// its grasps and pushes), the smoothed learning curves ("learning_curves": at the end of each
// training heap, over the heaps that ended within the last curve_window_moves moves: the
// completion rate, the grasp success rate and the rate of pushes followed by a successful grasp)
// and the FNV-1a hash of the trained learner's bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/learning/bin_q_learner.h"
#include "agent/motion/bin_clearer.h"

namespace irl::runner {

struct BinPickingCellOptions {
  std::string assets_dir;
  std::uint64_t seed = 0;       // learner and training heaps
  std::uint64_t test_seed = 0;  // test heaps
  agent::BinPushReward reward = agent::BinPushReward::kDispersion;
  std::vector<std::string> part_cycle{"screw", "bolt", "screw", "nut", "screw"};
  int parts = 10;
  int train_moves = 2000;
  int moves_per_heap = 30;
  int test_heaps = 30;
  int test_moves_per_heap = 30;
  agent::learning::BinQOptions learner;  // seed and encoder_file are set by the cell
  agent::BinClearerOptions clearer;      // reward, max_moves, learn, explore are set by the cell
  std::function<void(const std::string&)> progress;  // one line per heap; may be empty
  std::string model_out;  // when not empty, the trained learner's bytes are written there
  std::string model_in;   // when not empty, the learner starts from these bytes (SaveBytes)
  int curve_window_moves = 200;  // the smoothed learning curves' trailing window, training moves
  // The test phase learns online as VPG's does (Zeng et al.'s test runs): every test heap starts
  // from the trained learner's bytes and learns from each of its moves, still greedy; false:
  // greedy and frozen.
  bool test_learns = false;
};

// Wall-clock seconds of a cell's heaps (timing.json only).
struct BinPickingTiming {
  double agent_s = 0.0, physics_s = 0.0, render_s = 0.0;
  std::int64_t ticks = 0;
};

// Throws std::runtime_error on a simulator failure (bin_heap_run.h). `timing` may be null.
nlohmann::json RunBinPickingCell(const BinPickingCellOptions& options, BinPickingTiming* timing = nullptr);

// The name of a push reward in protocol files and results: "dispersion" or "image_change".
const char* BinPushRewardName(agent::BinPushReward reward);

}  // namespace irl::runner
