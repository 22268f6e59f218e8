// The agent's bin-clearing loop (thesis 4.2, after Zeng et al.'s VPG), driven by simulated time:
// observe the bin from the observation pose (its own wrist depth frame -> heightmap,
// agent/perception/heightmap.h), choose a push or a grasp with its Q-learner
// (agent/learning/bin_q_learner.h), execute it (PushExecutor; the top-down GraspExecutor through
// the MotorController, a part it senses held carried to the drop zone and let go), back to the
// observation pose, reward the move from its own sensing, learn, and again; until it sees the
// bin empty or has made max_moves moves.
//
//   to_observe (joint move to the observation pose) -> look (asks for a wrist frame; the next
//   tick's observation carries it) -> [learn from the last move] -> push | grasp
//   push: PushExecutor -> to_observe
//   grasp: MotorController::Grasp -> held ? to_drop (MoveTcp to DropToolPose) -> open : open
//   open: gripper ramp -> to_observe
//
// Rewards (the agent's own measures, never ground truth): a grasp earns grasp_reward when the
// gripper senses a part after the lift (io::GraspReport::sensed_success); a push earns
// push_reward when, on its heightmaps before and after, the heap's dispersion rose by more than
// min_dispersion_gain_m (the thesis's reward) or the image changed (VPG's), as chosen by
// `reward`. A move that could not be executed (a push PlanPush refuses, an IK failure) earns 0.
// A move is terminal when the heightmap after it shows no proto-object (agent/perception/
// heap_measures.h).
//
// The future term (BinFutureTerm): with kChanged (VPG's rule, Zeng et al.'s trainer) a move is
// learned with the bootstrapped term gamma * V(s') only when it changed something: the gripper
// held a part, or the image changed (perception::ImageChanged, whichever the push reward); a
// move that changed nothing is learned as its reward alone (0), so a futile grasp is not worth
// gamma * V(s) of the unchanged heap. With kAlways every non-terminal move bootstraps.
//
// Actions on the learner's Q grid become motions: a push starts at the cell's centre in
// direction `rotation`; a grasp is centred on the cell, jaw-closing axis at rotation * 45 deg,
// TCP grasp_depth_m below the highest point of the 3 x 3 Q cells about it, never lower than
// GraspExecutorOptions::min_tcp_above_table_m above the floor. Frames: B = robot base, metres.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agent/geometry/robot_model.h"
#include "agent/learning/bin_q_learner.h"
#include "agent/motion/bin_layout.h"
#include "agent/motion/motor_controller.h"
#include "agent/motion/push_executor.h"
#include "agent/perception/heightmap.h"
#include "sim/io/types.h"

namespace irl::agent {

enum class BinPushReward { kDispersion, kImageChange };
enum class BinFutureTerm { kChanged, kAlways };

struct BinClearerOptions {
  BinPushReward reward = BinPushReward::kDispersion;
  BinFutureTerm future = BinFutureTerm::kChanged;
  double grasp_reward = 1.0;
  double push_reward = 0.5;
  double min_dispersion_gain_m = 0.002;  // one heightmap cell
  int max_moves = 30;
  bool learn = true;    // a learning step after every move
  bool explore = true;  // epsilon-greedy (false: greedy, the test phase)
  double grasp_depth_m = 0.01;
  PushOptions push;
  MotorOptions motor;
};

// One move as the agent saw it.
struct BinMove {
  learning::BinAction action;
  Eigen::Vector2d at_B{0, 0};  // the cell's centre, m
  std::string outcome;         // "grasp_held", "grasp_empty", "grasp_failed", "push", "push_failed"
  double reward = 0.0;
  bool terminal = false;       // the heightmap after it showed the bin empty
  double loss = 0.0;           // of its learning step (0 when not learning)
  double dispersion_before_m = 0.0, dispersion_after_m = 0.0;
  bool image_changed = false;
  bool bootstrapped = false;   // learned with the future term gamma * V(s')
};

class BinClearer {
 public:
  // observation_joints: the observation pose (agent::ObservationPose). The learner is shared
  // across heaps and must outlive the clearer.
  BinClearer(const geometry::RobotModel& model, const io::JointVector& observation_joints, BinLayout bin,
             learning::BinQLearner& learner, BinClearerOptions options = {});

  // Starts clearing from the current state (call on the first tick).
  void Start(const io::Observation& obs);
  io::ArmCommand Tick(const io::Observation& obs);
  // The next tick's observation must carry a wrist frame.
  bool WantsWrist() const { return stage_ == Stage::kLook; }
  // Finished: the bin looked empty or max_moves moves were made (and learned from).
  bool Done() const { return stage_ == Stage::kDone; }
  bool SawEmpty() const { return saw_empty_; }
  // Moves started so far; a move's record is complete once the next heightmap was taken.
  int moves_started() const { return static_cast<int>(moves_.size()); }
  const std::vector<BinMove>& moves() const { return moves_; }
  std::string Phase() const;

 private:
  enum class Stage { kIdle, kToObserve, kLook, kPush, kGrasp, kToDrop, kOpen, kDone };
  void Observe(const io::Observation& obs);
  void StartMove(const io::Observation& obs);
  void ToObservation(const io::Observation& obs);

  const geometry::RobotModel& model_;
  io::JointVector q_observe_;
  BinLayout bin_;
  learning::BinQLearner& learner_;
  BinClearerOptions options_;
  perception::HeightmapSpec map_spec_;
  MotorController motor_;
  PushExecutor push_;
  Stage stage_ = Stage::kIdle;
  bool pushing_ = false;  // the push executor commands the arm
  std::optional<perception::Heightmap> last_map_;
  std::vector<BinMove> moves_;
  bool saw_empty_ = false;
  io::ArmCommand command_;
};

}  // namespace irl::agent
