// Fallback (selector) nodes (thesis table 3.1 "?": one child succeeds; all children fail),
// the duals of the sequences in sequence.h. The IRL process grows the tree by adding
// fallback branches where a condition failed (thesis 3.3).
//
//   Fallback (with memory; BT.CPP "Fallback"): ticks children in order until one does not
//     fail; a running child makes the fallback running and the next tick resumes at that
//     child without re-ticking the children that already failed. On a success or when all
//     children failed, the children are reset and the next tick starts again at the first.
//   ReactiveFallback: every tick re-ticks the children from the first one, so a
//     higher-priority child that now succeeds or runs pre-empts (halts) a lower-priority
//     running child. The children before the running one keep the failure they returned
//     this tick; those after it are halted and reset.
// An empty fallback fails.
#pragma once

#include <cstddef>

#include "agent/bt/control_node.h"

namespace irl::agent::bt {

class Fallback : public ControlNode {
 public:
  using ControlNode::ControlNode;
  std::string type() const override { return "Fallback"; }
  // The child the next tick starts at (0 unless a child was running).
  std::size_t current_child() const { return current_; }

 protected:
  Status DoTick(double now_s) override;
  void ResetMemory() override { current_ = 0; }

 private:
  std::size_t current_ = 0;
};

class ReactiveFallback : public ControlNode {
 public:
  using ControlNode::ControlNode;
  std::string type() const override { return "ReactiveFallback"; }

 protected:
  Status DoTick(double now_s) override;
};

}  // namespace irl::agent::bt
