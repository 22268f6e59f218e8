// Behaviour-tree engine (thesis 3.1.4, table 3.1): the node base class and the statuses.
//
// A node is ticked with the simulated time now_s (seconds since the start of the episode;
// the only clock: no wall clock, no threads, no randomness) and returns success, failure or
// running; idle means "not ticked since the last completion or halt". The semantics follow
// BehaviorTree.CPP (one Tick() per control node with a switch over the child's status):
//   - a control node that completes (success or failure) resets its children to idle,
//     halting those still running;
//   - Halt() stops a running node: running descendants are halted (actions get their
//     OnHalted hook), then every halted node is idle again.
// A node's status is set once per tick, after its own DoTick() returned, so an observer
// sees children's changes before their parent's (and never a transient running of a node
// that completes within the tick).
//
// Names: every node has a non-empty name without '/'; siblings have distinct names, so a
// node's path (names from the root joined by '/', e.g. "give/pickup/grasp") identifies it
// in recordings, explanations and JSON diffs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::agent::bt {

enum class Status { kIdle, kRunning, kSuccess, kFailure };

// "idle", "running", "success", "failure".
std::string_view ToString(Status status);
// The inverse of ToString; nullopt for any other text.
std::optional<Status> StatusFromString(std::string_view text);
std::ostream& operator<<(std::ostream& os, Status status);

// What a node is, independently of its concrete type (for explanations and the IRL
// process: a failing kCondition is an impasse).
enum class NodeKind { kControl, kDecorator, kCondition, kAction };
std::string_view ToString(NodeKind kind);  // "control", "decorator", "condition", "action"

class StatusObserver;  // observer.h

namespace internal {
// The observers of one Tree, reached from any node through its root.
struct ObserverList {
  std::vector<StatusObserver*> observers;  // not owned, in registration order
  std::uint64_t tick = 0;                  // index of the current (or last) Tree::Tick
};
}  // namespace internal

class Node {
 public:
  // Throws std::invalid_argument if name is empty or contains '/'.
  explicit Node(std::string name);
  virtual ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // Ticks the node at simulated time now_s (s) and returns its new status (never idle).
  // Throws std::logic_error if the implementation returns idle.
  Status Tick(double now_s);

  // If the node is not idle: stops it (a running action gets OnHalted(now_s), a control
  // node or decorator halts and resets its children) and sets it idle. No-op when idle.
  void Halt(double now_s);

  // The type name used by serialisation and the NodeRegistry ("Sequence", "Retry", or a
  // leaf's registered type such as "IsInHand").
  virtual std::string type() const = 0;
  virtual NodeKind kind() const = 0;
  // The node's parameters as a JSON object (e.g. {"num_attempts": 3}); {} if none.
  virtual nlohmann::json parameters() const;

  virtual std::size_t child_count() const;
  // Throws std::out_of_range if i >= child_count().
  virtual const Node& child(std::size_t i) const;
  Node& child(std::size_t i);
  // The child with this name, or nullptr.
  const Node* FindChild(std::string_view name) const;
  Node* FindChild(std::string_view name);

  const std::string& name() const { return name_; }
  Status status() const { return status_; }
  bool IsRunning() const { return status_ == Status::kRunning; }
  // Simulated time of the last Tick (s); nullopt if never ticked.
  std::optional<double> last_tick_s() const { return last_tick_s_; }
  const Node* parent() const { return parent_; }
  // Names from the root to this node joined by '/': "give/pickup/grasp".
  std::string path() const;

 protected:
  // Computes this tick's status (never idle). The node's status() still holds the
  // previous tick's status while DoTick runs.
  virtual Status DoTick(double now_s) = 0;
  // Called by Halt() when the node is not idle, before it becomes idle.
  virtual void DoHalt(double now_s) {}

  // For control nodes and decorators adopting or releasing a child.
  static void SetParent(Node& child, Node* parent) { child.parent_ = parent; }

 private:
  friend class Tree;

  void SetStatus(Status status, double now_s);

  std::string name_;
  Status status_ = Status::kIdle;
  std::optional<double> last_tick_s_;
  Node* parent_ = nullptr;
  internal::ObserverList* observers_ = nullptr;  // set on a Tree's root only
};

// Visits root and its descendants depth first, parents before children, children in
// order; depth 0 is root.
void ForEachNode(const Node& root, const std::function<void(const Node& node, int depth)>& visit);

// The node at path (names joined by '/', the first being root's name), or nullptr.
const Node* FindNode(const Node& root, std::string_view path);
Node* FindNode(Node& root, std::string_view path);

}  // namespace irl::agent::bt
