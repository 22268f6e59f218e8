// Sequence nodes (thesis table 3.1 "->": all children must succeed; one child fails).
//
// Two flavours, as in BehaviorTree.CPP:
//   Sequence (with memory; BT.CPP "Sequence"): ticks children in order; a running child
//     makes the sequence running and the next tick resumes at that child, without
//     re-ticking the children that already succeeded. On a failure or when all children
//     succeeded, the children are reset and the next tick starts again at the first one.
//     Use it for the steps of a procedure (give = pickup then putin): a finished step is
//     not redone although its postcondition may no longer hold (the object left the hand).
//   ReactiveSequence: every tick re-ticks the children from the first one, so a condition
//     that stops holding interrupts the running action (which is halted). Use it for a
//     skill's preconditions -> action guard (figure 3.3), so the robot reacts to the world.
//     When child i is running, the children after i are halted and reset; the children
//     before i keep the success they returned this tick (BT.CPP 3.x; 4.x resets them to idle
//     too, which only makes the recording noisier: their next tick starts them afresh in
//     both cases, since an action restarts whenever it is not running).
// An empty sequence succeeds.
#pragma once

#include <cstddef>

#include "agent/bt/control_node.h"

namespace irl::agent::bt {

class Sequence : public ControlNode {
 public:
  using ControlNode::ControlNode;
  std::string type() const override { return "Sequence"; }
  // The child the next tick starts at (0 unless a child was running).
  std::size_t current_child() const { return current_; }

 protected:
  Status DoTick(double now_s) override;
  void ResetMemory() override { current_ = 0; }

 private:
  std::size_t current_ = 0;
};

class ReactiveSequence : public ControlNode {
 public:
  using ControlNode::ControlNode;
  std::string type() const override { return "ReactiveSequence"; }

 protected:
  Status DoTick(double now_s) override;
};

}  // namespace irl::agent::bt
