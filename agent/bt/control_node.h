// Base class of the control nodes (Sequence, ReactiveSequence, Fallback, ReactiveFallback,
// Parallel): an ordered list of owned children. The tree may be edited while the agent
// learns (new fallback branches, new skills) but not under a running control node: halt
// it (or the whole Tree) first.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "agent/bt/node.h"

namespace irl::agent::bt {

class ControlNode : public Node {
 public:
  using Node::Node;
  ~ControlNode() override;

  NodeKind kind() const final { return NodeKind::kControl; }
  std::size_t child_count() const final { return children_.size(); }
  const Node& child(std::size_t i) const final;
  using Node::child;

  // Appends child and returns it. Throws std::invalid_argument if child is null or a
  // sibling already has its name, std::logic_error if this node is running.
  Node& AddChild(std::unique_ptr<Node> child);
  // Inserts child before position index (index == child_count() appends); same errors,
  // plus std::out_of_range for index > child_count().
  Node& InsertChild(std::size_t index, std::unique_ptr<Node> child);
  // Removes and returns child index (idle children only; the node must not be running).
  std::unique_ptr<Node> RemoveChild(std::size_t index);

  // Convenience for building trees in code: AddChild(std::make_unique<T>(args...)).
  template <typename T, typename... Args>
  T& Emplace(Args&&... args) {
    return static_cast<T&>(AddChild(std::make_unique<T>(std::forward<Args>(args)...)));
  }

 protected:
  // Halts children [first, child_count()): running ones are halted, all become idle.
  void HaltChildren(std::size_t first, double now_s);
  // Halts all children and forgets the node's memory (ResetMemory()).
  void DoHalt(double now_s) override;
  // Clears per-execution state (the index of the running child, completed children).
  virtual void ResetMemory() {}

  Node& mutable_child(std::size_t i) { return *children_[i]; }

  // The one tick of Sequence and Fallback, which are duals: children are ticked in order
  // until one returns `decisive` (failure for a sequence, success for a fallback), which the
  // node returns after halting its children; a running child makes the node running; when
  // every child returned the other status, the node returns that.
  // With memory: ticking resumes at *current (the running child); it is reset to 0 when the
  // node completes.
  Status TickInOrderWithMemory(std::size_t* current, Status decisive, double now_s);
  // Reactive: every tick starts at the first child; a running child halts those after it.
  Status TickInOrderReactive(Status decisive, double now_s);

 private:
  void CheckEditable(const char* what) const;

  std::vector<std::unique_ptr<Node>> children_;
};

}  // namespace irl::agent::bt
