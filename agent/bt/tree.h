// A behaviour tree: owns the root node, ticks it with the simulated time and reports every
// status change of every node to its observers (observer.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "agent/bt/node.h"
#include "agent/bt/observer.h"

namespace irl::agent::bt {

class Tree {
 public:
  // Throws std::invalid_argument if root is null.
  explicit Tree(std::unique_ptr<Node> root);
  ~Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  // Ticks the root at simulated time now_s (s) and returns its status. Throws
  // std::invalid_argument if now_s is not finite or earlier than the previous tick or halt.
  Status Tick(double now_s);
  // Halts the whole tree (running actions get OnHalted) at simulated time now_s (same
  // checks as Tick), or, without an argument, at the time of the last tick or halt (0 s if
  // none). Every node is idle afterwards.
  void Halt(double now_s);
  void Halt();

  // Halts the current root at the last tick time and replaces it; returns the old root.
  std::unique_ptr<Node> ReplaceRoot(std::unique_ptr<Node> root);

  Node& root() { return *root_; }
  const Node& root() const { return *root_; }
  Status status() const { return root_->status(); }
  // Number of Tick calls so far.
  std::uint64_t tick_count() const { return tick_count_; }
  // Simulated time of the last tick or halt (s); nullopt before the first.
  std::optional<double> last_time_s() const { return last_time_s_; }

  // The node at path ("give/pickup/grasp", first component = root name), or nullptr.
  Node* Find(std::string_view path) { return FindNode(*root_, path); }
  const Node* Find(std::string_view path) const { return FindNode(*root_, path); }

  // Observers are not owned and must outlive the tree or be removed first. Throws
  // std::invalid_argument for a null or already added observer.
  void AddObserver(StatusObserver* observer);
  void RemoveObserver(StatusObserver* observer);

 private:
  void CheckTime(double now_s, const char* what) const;

  std::unique_ptr<Node> root_;
  std::unique_ptr<internal::ObserverList> observers_;  // stable address across moves
  std::uint64_t tick_count_ = 0;
  std::optional<double> last_time_s_;
};

}  // namespace irl::agent::bt
