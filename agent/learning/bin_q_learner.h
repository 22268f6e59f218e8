// The push-and-grasp learner of bin picking (thesis 4.2, after Zeng et al.'s VPG, 2018): a deep
// Q-network on the agent's top-view heightmap of the bin. Torch-free header (the network lives
// in bin_q_learner.cc, the one translation unit of it that includes torch).
//
// State: the heightmap (heights in m above the bin floor on a square grid centred on the bin,
// row-major, rows along +y_B, columns along +x_B; 160 cells of 2 mm by default). The learner
// max-pools it 2 x 2 into its Q grid (80 cells of 4 mm: the resolution of its actions), scales
// heights to clamp(h / input_scale_m, 0, 1) and pads it with floor to a 120-cell canvas, so
// that every rotation keeps the whole bin in view.
//
// Actions: 8 pushes and 8 grasps. The canvas is rotated 8 ways (rotation k by k * 45 deg, nearest
// cell, bin_rotation.h) and one fully convolutional network maps each rotated canvas to two
// Q-maps: a push from that cell along the rotated +x axis (direction k * 45 deg from +x_B towards
// +y_B, agent/motion/push_executor.h's direction k) and a top-down grasp centred on that cell with
// the jaw-closing axis along the rotated +x axis (io::Grasp theta = k * 45 deg; as in VPG, k and
// k + 4 are the same jaw line, valued from two views). Each map is rotated back onto the Q grid:
// 8 push and 8 grasp Q-maps of 80 x 80 cells. Only cells where the primitive is feasible are
// valued (pushes: the push start inside the bin shrunk by push_region_margin_m, on floor clear
// of parts within push_clear_radius_m: the pusher descends to 5 mm above the floor there, so a
// start on or beside a part would press the part into the floor rather than push it; grasps:
// inside the bin shrunk by grasp_region_margin_m).
//
// Network (input 120 x 120 x 1): the project's pretrained affordance encoder
// (assets/learning/encoder.pt, agent/learning/affordance_network.h: 4 conv3x3 layers, 1 -> 32
// channels at 1/8 resolution, receptive field 31 cells = 124 mm, a part and its neighbours),
// fine-tuned by default, then a Q head of its own: conv3x3 32->16, ReLU, bilinear x2, conv3x3
// 16->8, ReLU, x2, conv3x3 8->8, ReLU, x2, conv3x3 (8 + the input)->2, linear (push, grasp).
// 15 136 + 6 532 parameters: small enough that choosing a move (8 rotated passes) and learning
// from it cost a small fraction of a second on one CPU thread.
//
// Learning: Double DQN (van Hasselt et al. 2016) with a target network. The target of a
// transition (s, a, r, s') is r + gamma * Q_target(s', argmax_a' Q_online(s', a')), or r when s'
// is terminal (the bin looked empty, or the caller learns the move without the future term:
// agent/motion/bin_clearer.h's BinFutureTerm); the online network is trained on the Huber loss at the
// chosen map and cell only (VPG), one Adam step per move on a minibatch of the newest transition
// and replay_batch transitions drawn uniformly from the experience replay (the last
// replay_capacity moves); the target network copies the online one every target_sync_updates
// steps. Exploration: epsilon-greedy, epsilon decreasing linearly from epsilon_start to
// epsilon_end over epsilon_decay_moves moves, then constant; an explored move draws the
// primitive, the rotation and the cell uniformly: a grasp among the feasible cells higher than
// occupied_min_height_m, a push among the feasible starts whose line meets such a cell within
// push_explore_reach_m ahead (a push that touches a part); every feasible cell of the primitive
// if there is none (an explored push with no feasible start becomes a grasp).
//
// Determinism: weights from a generator seeded from `seed`, exploration and replay draws from
// io::MakeStream(seed, ...), one intra-op thread, deterministic kernels (cpu_kernels.h): the same
// seed and the same observations give the same moves and weights bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace irl::agent::learning {

enum class BinPrimitive { kPush = 0, kGrasp = 1 };
inline constexpr int kBinRotations = 8;

struct BinQOptions {
  std::uint64_t seed = 0;
  // The input heightmap's grid (it must be even: the Q grid is half of it).
  int map_cells = 160;
  double map_pixel_m = 0.002;
  double input_scale_m = 0.02;  // heights at or above this read as 1 (walls, stacked parts)
  // Feasible cells, by distance of the cell centre from the map's centre along x and y.
  double bin_inner_half_size_m = 0.15;
  double push_region_margin_m = 0.025;   // PushOptions::wall_clearance_m
  double grasp_region_margin_m = 0.012;  // the closing fingers' half-width beside a wall
  double occupied_min_height_m = 0.004;  // explored cells: above this (HeapBlobOptions' floor)
  // Push starts: no occupied cell within this distance (the closed fingers reach 16 mm from
  // the TCP in the floor's plane, PushOptions) ...
  double push_clear_radius_m = 0.016;
  // ... and explored pushes meet an occupied cell within this distance ahead of the start.
  double push_explore_reach_m = 0.05;
  // DQN.
  double gamma = 0.5;  // VPG's discount
  double learning_rate = 3e-4;
  int replay_capacity = 1000;  // transitions kept
  int replay_batch = 1;        // replayed transitions per step, besides the newest one
  int target_sync_updates = 50;
  double epsilon_start = 0.5;  // VPG's
  double epsilon_end = 0.1;
  int epsilon_decay_moves = 1500;
  // Network.
  bool use_pretrained = true;     // start the encoder from encoder_file
  bool finetune_encoder = true;   // false: the encoder stays as loaded
  std::string encoder_file;       // assets/learning/encoder.pt; required when use_pretrained
  int threads = 1;
};

// A chosen action on the Q grid (q_cells() x q_cells(); row along +y_B, column along +x_B).
struct BinAction {
  BinPrimitive primitive = BinPrimitive::kGrasp;
  int rotation = 0;  // 0..7: k * 45 deg from +x_B towards +y_B
  int row = 0, col = 0;
  float q = 0.0f;         // the online network's value of it when chosen
  bool explored = false;  // drawn by epsilon-greedy exploration
};

class BinQLearner {
 public:
  // Throws std::invalid_argument for bad options, std::runtime_error if the encoder file
  // cannot be read.
  explicit BinQLearner(const BinQOptions& options);
  ~BinQLearner();
  BinQLearner(BinQLearner&&) noexcept;
  BinQLearner& operator=(BinQLearner&&) noexcept;

  const BinQOptions& options() const;
  int q_cells() const;  // map_cells / 2
  double q_pixel_m() const;
  // Offset (x, y) in m of Q cell (row, col)'s centre from the map's centre.
  void QCellOffset(int row, int col, double* dx_m, double* dy_m) const;

  // The 16 Q-maps of a heightmap (map_cells^2 heights, m): [primitive][rotation][row * q + col],
  // infeasible cells -inf. Throws std::invalid_argument for a map of the wrong size.
  std::vector<std::vector<std::vector<float>>> QMaps(const std::vector<float>& height_m) const;

  // The greedy (explore = false) or epsilon-greedy action on a heightmap. Exploration draws
  // advance the learner's own stream.
  BinAction Choose(const std::vector<float>& height_m, bool explore);

  // One learning step on the transition (height_m, action, reward, next_height_m); terminal:
  // no bootstrap, the target is the reward alone (next_height_m is the end of the episode, or
  // the caller learns this move without the future term). Stores the transition in the replay
  // and counts the move (epsilon's schedule). Returns the step's mean Huber loss.
  double Learn(const std::vector<float>& height_m, const BinAction& action, double reward,
               const std::vector<float>& next_height_m, bool terminal);

  int moves() const;    // transitions learned from
  int updates() const;  // optimiser steps
  double Epsilon() const;  // at the current move count

  // The networks (online and target) and the counters as bytes, and back (the experience
  // replay and the optimiser's moments are not kept: a loaded learner acts as saved and starts
  // learning again from an empty replay). Load throws std::runtime_error naming `what` for
  // bytes that are not a bin Q-learner of these options' sizes.
  std::string SaveBytes() const;
  void LoadBytes(const std::string& bytes, const std::string& what);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace irl::agent::learning
