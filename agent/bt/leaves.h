// Execution nodes (thesis table 3.1): conditions and actions, the leaves of a tree.
//
//   Condition: success if the condition is true, failure if it is false, within the tick
//     (never running). In the IRL process a failing condition is an impasse.
//   Action: a primitive action (open/close the gripper, point-to-point motion, ask a
//     question, say something). It may take several ticks: OnStart(now_s) is called on the
//     first tick of a run (whenever the action is not running), OnRunning(now_s) on the
//     following ticks while it returns running; OnHalted(now_s) when it is interrupted
//     while running (its parent completed, a reactive parent pre-empted it, or the tree was
//     halted). An exception during execution should be reported as failure.
//
// Either derive from ConditionNode / ActionNode (virtual methods) or use Condition /
// Action with std::functions. type() and parameters() are what serialisation writes: give
// each kind of leaf a type registered in a NodeRegistry (e.g. "IsInHand" with
// {"object": "screwdriver"}) so that a tree can be loaded back from JSON.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "agent/bt/node.h"

namespace irl::agent::bt {

class ConditionNode : public Node {
 public:
  using Node::Node;
  NodeKind kind() const final { return NodeKind::kCondition; }

 protected:
  // Whether the condition holds at simulated time now_s (s).
  virtual bool Check(double now_s) = 0;

 private:
  Status DoTick(double now_s) final;
};

class ActionNode : public Node {
 public:
  using Node::Node;
  NodeKind kind() const final { return NodeKind::kAction; }
  // Simulated time (s) of the OnStart of the current or last run; nullopt if never started.
  std::optional<double> start_s() const { return start_s_; }

 protected:
  // First tick of a run; returns success, failure or running (never idle).
  virtual Status OnStart(double now_s) = 0;
  // Next ticks while running; by default the action completes at once with OnStart's
  // logic, i.e. calls OnStart again — override it for a multi-tick action.
  virtual Status OnRunning(double now_s) { return OnStart(now_s); }
  // Interrupted while running.
  virtual void OnHalted(double now_s) {}

 private:
  Status DoTick(double now_s) final;
  void DoHalt(double now_s) final;

  std::optional<double> start_s_;
};

// A condition backed by a predicate of the simulated time.
class Condition : public ConditionNode {
 public:
  using Predicate = std::function<bool(double now_s)>;
  // Throws std::invalid_argument if predicate is empty, type is empty or parameters is
  // not a JSON object.
  Condition(std::string name, Predicate predicate, std::string type = "Condition",
            nlohmann::json parameters = nlohmann::json::object());

  std::string type() const override { return type_; }
  nlohmann::json parameters() const override { return parameters_; }

 protected:
  bool Check(double now_s) override { return predicate_(now_s); }

 private:
  Predicate predicate_;
  std::string type_;
  nlohmann::json parameters_;
};

// An action backed by functions.
class Action : public ActionNode {
 public:
  using TickFunction = std::function<Status(double now_s)>;
  using HaltFunction = std::function<void(double now_s)>;
  struct Callbacks {
    TickFunction on_start;    // required
    TickFunction on_running;  // empty: on_start is called on every tick
    HaltFunction on_halted;   // optional
  };

  // tick is called on every tick of the action (first and running ones alike).
  Action(std::string name, TickFunction tick, std::string type = "Action",
         nlohmann::json parameters = nlohmann::json::object());
  // Throws std::invalid_argument if on_start is empty, type is empty or parameters is not
  // a JSON object.
  Action(std::string name, Callbacks callbacks, std::string type = "Action",
         nlohmann::json parameters = nlohmann::json::object());

  std::string type() const override { return type_; }
  nlohmann::json parameters() const override { return parameters_; }

 protected:
  Status OnStart(double now_s) override { return callbacks_.on_start(now_s); }
  Status OnRunning(double now_s) override;
  void OnHalted(double now_s) override;

 private:
  Callbacks callbacks_;
  std::string type_;
  nlohmann::json parameters_;
};

}  // namespace irl::agent::bt
