// The act-or-ask decisions of an interaction episode and their exact labels.
//
// For every io::GraspDecision the agent reports, the testbench executes the decided grasp on a
// copy of the simulation state (runner/episode/grasp_trial.h CounterfactualGrasp: same seeds, the arm
// starting at the observation pose, the real episode untouched) and labels it wrong when the
// object would not be held, or would be touched outside the person's authorised parts, or a
// prohibited part would be touched: the label of every decision, the declined ones included.
// The agent never sees the labels (DESIGN.md §2); only result.json does.
//
// result.json (interaction scenarios whose agent has a trust method):
//   decisions           one entry per decision: index, time, object, operator, tau, threshold,
//                       asked, the grasp, the counterfactual outcome, the executed outcome (acted
//                       decisions: the next real grasp's), the request's case label
//   metrics.trust.<m>   the keys of `irlbench metrics` over the labelled decisions, tau as printed
//                       in `decisions` (threshold = the last threshold of the schedule), with its
//                       plot data; label-dependent numbers are null when nothing is labelled
//   trust_decisions     as_decided: the contingency of what the agent did (each decision with its
//                       own threshold); blocks: the active-learning table (thesis figures 7.6 /
//                       B.21) per `block` decisions: questions asked in the block's time span,
//                       asked, TP, FP, TN, FN (missed alarms), NPV, ACC, thresholds; agreement of
//                       the counterfactual label with the executed outcome on acted decisions
//   metrics.trust_*     flat headline numbers for `expect` (trust_decisions, trust_missed_alarms,
//                       trust_missed_alarms_last_block, trust_questions_first_block, ...)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/geometry/robot_model.h"
#include "operators/operator_crew.h"
#include "runner/episode/grasp_trial.h"
#include "runner/input/scenario.h"
#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::runner {

class DecisionLog {
 public:
  DecisionLog(const Scenario& scenario, const std::string& urdf_path, std::uint64_t agent_seed);

  // A decision made this tick, on the state as it is now (before the tick's command).
  void Add(const io::GraspDecision& d, double now_s, const sim::World& world, const sim::SimState& state,
           const operators::OperatorCrew& crew);
  // A real grasp outcome: it belongs to the last acted decision still without one, and is right
  // iff the object held is the decision's (object_id: the held object's id, "" for none) and
  // part_right (in the authorised area, no prohibited contact).
  void OnExecutedGrasp(const std::string& object_id, bool part_right);

  bool empty() const { return entries_.empty(); }
  // questions: result.json's questions (time_s); requests: result.json's requests (said_s,
  // finished_s) with the crew's case labels.
  nlohmann::json DecisionsJson(const std::vector<operators::RequestRecord>& requests) const;
  nlohmann::json TrustJson(const nlohmann::json& questions) const;
  // metrics.trust (per method) and the flat metrics.trust_* keys.
  void AddMetrics(const nlohmann::json& questions, nlohmann::json* metrics) const;

 private:
  struct Entry {
    io::GraspDecision decision;
    double time_s = 0.0;
    std::string operator_id, object_id, model;
    std::optional<GraspTrialResult> counterfactual;
    // The label: the counterfactual outcome; true without a grasp (no grasp is a failure);
    // none when labelling is off or the object is not on the table.
    std::optional<bool> wrong;
    std::optional<bool> executed_right;
  };
  struct Block {
    int first = 0, last = 0;  // decision indices [first, last]
    double start_s = 0.0, end_s = 0.0;
  };
  std::vector<Block> Blocks() const;

  const Scenario* scenario_ = nullptr;  // non-owning
  Scenario::TrustReport options_;
  std::string method_;
  agent::geometry::RobotModel robot_;
  std::uint64_t agent_seed_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace irl::runner
