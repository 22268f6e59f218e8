// Parallel node (thesis table 3.1 "=>"; the thesis uses it for simultaneous multimodal
// sensing). Semantics of BehaviorTree.CPP 4.x ParallelNode:
//   - each tick, the children that have not completed yet are ticked in order (a child
//     that succeeded or failed is not ticked again until the parallel completes);
//   - success as soon as at least M children succeeded (M = success threshold);
//   - failure as soon as N children failed (N = failure threshold), or as soon as success
//     has become impossible (fewer than M children left that have not failed);
//   - otherwise running. The decision is taken right after the child that causes it, so
//     later children are not ticked in that tick.
// On completion or Halt() all children are reset (running ones halted).
// Thresholds: a positive value is a count of children; a negative value t means
// child_count() + 1 + t (-1: all children). 0 is invalid. A threshold above child_count()
// (after resolution) can never be met: ticking such a parallel throws std::logic_error
// (an always-on check: it is a programming or skill-file error, not a behaviour).
// The thesis' "more than M" is read as "at least M", as in BehaviorTree.CPP.
#pragma once

#include <cstddef>
#include <vector>

#include "agent/bt/control_node.h"

namespace irl::agent::bt {

class Parallel : public ControlNode {
 public:
  // Throws std::invalid_argument if a threshold is 0.
  Parallel(std::string name, int success_threshold = -1, int failure_threshold = 1);

  std::string type() const override { return "Parallel"; }
  // {"success_threshold": M, "failure_threshold": N} as given (negative values kept).
  nlohmann::json parameters() const override;

  int success_threshold() const { return success_threshold_; }
  int failure_threshold() const { return failure_threshold_; }
  // The thresholds resolved against child_count() (may exceed it, or be < 1).
  int ResolvedSuccessThreshold() const;
  int ResolvedFailureThreshold() const;
  // Throws std::logic_error naming the node if a resolved threshold is outside
  // [1, child_count()].
  void CheckThresholds() const;

  std::size_t success_count() const { return success_count_; }  // in the current run
  std::size_t failure_count() const { return failure_count_; }

 protected:
  Status DoTick(double now_s) override;
  void ResetMemory() override;

 private:
  int success_threshold_;
  int failure_threshold_;
  std::vector<Status> completed_;  // per child: idle until it succeeded or failed
  std::size_t success_count_ = 0;
  std::size_t failure_count_ = 0;
};

}  // namespace irl::agent::bt
