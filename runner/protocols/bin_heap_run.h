// One heap of bin picking (thesis 4.2) cleared by the agent's BinClearer
// (agent/motion/bin_clearer.h), graded from the simulator's ground truth only: a bin cell with a
// heap of parts dropped from the heap seed's poses and settled (sim/heap.h), the arm at the
// agent's observation pose, the clearer ticked until it stops, the wrist frame rendered on the
// ticks it asks for. After each move the grader compares which parts are in the bin
// (sim::ObjectInBin) with before it: parts that left during a grasp were picked, parts that left
// during a push were pushed out of the workspace. It never reads the agent's rewards or memory.
//
// Definitions (ground truth, frame K, metres):
// - A part is in the workspace while the (x, y) of its origin O lies over the bin's inner square:
//   |x_K| <= h and |y_K| <= h with h = BinSpec::inner_half_size_m (0.15), at any height
//   (sim::ObjectInBin).
// - A move's window runs from the tick the agent starts it (just after its look at the bin) to
//   the tick it starts the next move (after the primitive, the drop for a held part, the return
//   to the observation pose and the next look), or to the end of the heap for the last move.
// - A part leaves the workspace during a move when it is in it at the start of the move's window
//   and not at its end (move_log parts_out_of_bin, with where O lies then: "in_wall" when its
//   farther coordinate is within the wall's thickness, h < max(|x_K|, |y_K|) <= h + wall
//   thickness: pressed into a wall's soft contact or lying on its top; "outside" beyond the
//   walls' outer faces, over the wall or in the drop zone). A part may come back (off a wall's
//   edge: parts_back_in_bin, parts_returned); it is then in the heap again.
// - Each part out of the workspace at the end of the heap counts once, for the last move it left
//   in: parts pushed out of the workspace (pushed_out) when that move was a push, of which
//   pushed_over_walls were "outside" then; parts picked when it was a grasp (carried to the drop
//   zone, or knocked out by the gripper: the grader does not tell them apart).
// - A grasp succeeded when at least one part left the workspace during it.
// - A heap is completed when no part is in the workspace at the end.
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
  int parts_picked = 0;                  // parts out at the end whose last exit was during a grasp
  int pushes = 0;
  int pushes_followed = 0;               // pushes with a next move in the heap
  int pushes_then_grasp_success = 0;     // ... whose next move was a successful grasp
  int pushed_out = 0;                    // parts pushed out of the workspace (above)
  int pushed_over_walls = 0;             // ... of them "outside" (beyond the walls)
  int parts_returned = 0;                // times a part came back into the workspace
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
