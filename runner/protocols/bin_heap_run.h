// One heap of bin picking (thesis 4.2) cleared by the agent's BinClearer
// (agent/motion/bin_clearer.h), graded from the simulator's ground truth only: a bin cell with a
// heap of parts dropped from the heap seed's poses and settled (sim/heap.h), the arm at the
// agent's observation pose, the clearer ticked until it stops, the wrist frame rendered on the
// ticks it asks for. After each move the grader compares which parts are in the bin
// (sim::ObjectInBin) with before it: parts that left during a grasp were picked, parts that left
// during a push were pushed out of the workspace. It never reads the agent's rewards or memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/learning/bin_q_learner.h"
#include "agent/motion/bin_clearer.h"

namespace irl::runner {

struct BinHeapOptions {
  std::string assets_dir;
  std::vector<std::string> models;  // the heap's parts (library models), in drop order
  std::uint64_t heap_seed = 0;
  agent::BinClearerOptions clearer;
  int max_ticks_per_move = 3000;    // 60 s of simulated time: a move that takes longer is an error
};

// Ground truth of one heap.
struct BinHeapResult {
  int parts = 0;
  int moves = 0;
  bool completed = false;          // no part left in the bin at the end
  bool agent_saw_empty = false;    // the agent stopped because it saw the bin empty
  int grasps = 0, grasp_successes = 0;  // a grasp succeeded when at least one part left the bin during it
  int parts_picked = 0;
  int pushes = 0;
  int pushes_followed = 0;               // pushes with a next move in the heap
  int pushes_then_grasp_success = 0;     // ... whose next move was a successful grasp
  int pushed_out = 0;                    // parts that left the bin during a push
  int settle_ticks = 0;
  std::int64_t ticks = 0;                // control ticks of the clearing
  int physics_warnings = 0;
  nlohmann::json move_log = nlohmann::json::array();  // per move: the action and its graded outcome
  nlohmann::json ToJson() const;
  // Wall-clock seconds (timing.json only, never in ToJson): the agent's ticks (perception,
  // choosing, learning, motion planning), the physics steps, the wrist renders.
  double agent_s = 0.0, physics_s = 0.0, render_s = 0.0;
};

// Throws std::runtime_error if a move exceeds max_ticks_per_move or the world cannot be built.
BinHeapResult RunBinHeap(const BinHeapOptions& options, agent::learning::BinQLearner& learner);

}  // namespace irl::runner
