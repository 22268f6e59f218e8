// Decorator nodes (thesis table 3.1 "diamond": user defined): one child whose status the
// decorator transforms. Built in: Inverter and Retry (BehaviorTree.CPP semantics). User
// defined: derive from Decorator (override type() and DoTick(), and parameters() if any),
// or use a FunctionDecorator with a std::function and register its type in a NodeRegistry
// to load it from JSON.
//
// Every decorator resets its child (halting it if running) when it completes, and halts it
// when the decorator is halted.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "agent/bt/node.h"

namespace irl::agent::bt {

class Decorator : public Node {
 public:
  // child may be null and set later with SetChild(); ticking without a child throws
  // std::logic_error.
  explicit Decorator(std::string name, std::unique_ptr<Node> child = nullptr);
  ~Decorator() override;

  NodeKind kind() const final { return NodeKind::kDecorator; }
  std::size_t child_count() const final { return child_ ? 1 : 0; }
  const Node& child(std::size_t i) const final;
  using Node::child;
  bool has_child() const { return child_ != nullptr; }

  // Sets (replacing) the child and returns it. Throws std::invalid_argument if child is
  // null, std::logic_error if this decorator is running.
  Node& SetChild(std::unique_ptr<Node> child);
  // Removes and returns the child (the decorator must not be running).
  std::unique_ptr<Node> ReleaseChild();

 protected:
  // The child; throws std::logic_error if there is none.
  Node& decorated();
  // Halts and resets the child, then calls ResetMemory().
  void DoHalt(double now_s) override;
  virtual void ResetMemory() {}

 private:
  std::unique_ptr<Node> child_;
};

// Swaps success and failure; running stays running.
class Inverter : public Decorator {
 public:
  using Decorator::Decorator;
  std::string type() const override { return "Inverter"; }

 protected:
  Status DoTick(double now_s) override;
};

// BehaviorTree.CPP RetryUntilSuccessful: ticks the child; when it fails, resets it and
// ticks it again in the same tick, at most num_attempts times in total (the first try
// plus num_attempts - 1 re-ticks); success as soon as the child succeeds, failure after
// num_attempts failures. A running child makes Retry running and the attempt continues
// at the next tick (the attempts counter is kept while running).
class Retry : public Decorator {
 public:
  // Throws std::invalid_argument if num_attempts < 1.
  Retry(std::string name, int num_attempts, std::unique_ptr<Node> child = nullptr);

  std::string type() const override { return "Retry"; }
  nlohmann::json parameters() const override;  // {"num_attempts": n}
  int num_attempts() const { return num_attempts_; }
  // Failures of the child in the current run.
  int failures() const { return failures_; }

 protected:
  Status DoTick(double now_s) override;
  void ResetMemory() override { failures_ = 0; }

 private:
  int num_attempts_;
  int failures_ = 0;
};

// A user-defined decorator from a function of (child, now_s) that ticks the child as it
// likes (or not at all) and returns the decorator's status (never idle). When it returns
// success or failure the child is reset (halted if still running). type and parameters
// are what serialisation writes (register the type in a NodeRegistry to load it back).
class FunctionDecorator : public Decorator {
 public:
  using TickFunction = std::function<Status(Node& child, double now_s)>;
  using HaltFunction = std::function<void(double now_s)>;

  // Throws std::invalid_argument if tick is empty or parameters is not an object.
  FunctionDecorator(std::string name, TickFunction tick, std::string type = "Decorator",
                    nlohmann::json parameters = nlohmann::json::object(),
                    std::unique_ptr<Node> child = nullptr);

  std::string type() const override { return type_; }
  nlohmann::json parameters() const override { return parameters_; }
  // Called (after the child is halted) when the decorator is halted while not idle, e.g.
  // to clear the function's state.
  void set_on_halted(HaltFunction on_halted) { on_halted_ = std::move(on_halted); }

 protected:
  Status DoTick(double now_s) override;
  void DoHalt(double now_s) override;

 private:
  TickFunction tick_;
  HaltFunction on_halted_;
  std::string type_;
  nlohmann::json parameters_;
};

}  // namespace irl::agent::bt
