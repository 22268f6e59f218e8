// Status-change observers of a behaviour tree: every status change of every node of a
// Tree (including the return to idle when a parent completes or a node is halted) is
// reported, in the order it happens, with the node's path, old -> new status and the
// simulated time. Used by the recording and by the explanations.
//
// Observers are called synchronously from inside Tree::Tick / Tree::Halt; they must not
// modify or tick the tree.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/bt/node.h"

namespace irl::agent::bt {

struct StatusChange {
  double time_s = 0.0;     // simulated time of the tick or halt, s
  std::uint64_t tick = 0;  // 0-based index of the Tree::Tick during which it happened
  std::string path;        // names from the root joined by '/': "give/pickup/grasp"
  std::string name;        // the node's name (last component of path)
  std::string type;        // the node's type ("Sequence", "IsInHand", ...)
  NodeKind kind = NodeKind::kAction;
  Status previous = Status::kIdle;
  Status current = Status::kIdle;
  const Node* node = nullptr;  // the node itself; valid while it lives, never serialised
};

class StatusObserver {
 public:
  virtual ~StatusObserver() = default;
  virtual void OnStatusChange(const StatusChange& change) = 0;
};

// An observer calling a function.
class FunctionObserver : public StatusObserver {
 public:
  explicit FunctionObserver(std::function<void(const StatusChange&)> function)
      : function_(std::move(function)) {}
  void OnStatusChange(const StatusChange& change) override { function_(change); }

 private:
  std::function<void(const StatusChange&)> function_;
};

// An observer keeping every change (for the recording and for tests).
class StatusRecorder : public StatusObserver {
 public:
  void OnStatusChange(const StatusChange& change) override {
    changes_.push_back(change);
    changes_.back().node = nullptr;  // the record outlives tree edits
  }
  const std::vector<StatusChange>& changes() const { return changes_; }
  void Clear() { changes_.clear(); }

 private:
  std::vector<StatusChange> changes_;
};

// {"time_s": 1.5, "tick": 3, "path": "give/pickup", "type": "Sequence",
//  "kind": "control", "from": "idle", "to": "running"}
inline nlohmann::json ToJson(const StatusChange& change) {
  return nlohmann::json{{"time_s", change.time_s},
                        {"tick", change.tick},
                        {"path", change.path},
                        {"type", change.type},
                        {"kind", std::string(ToString(change.kind))},
                        {"from", std::string(ToString(change.previous))},
                        {"to", std::string(ToString(change.current))}};
}

}  // namespace irl::agent::bt
