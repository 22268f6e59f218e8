#include "agent/bt/control_node.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace irl::agent::bt {

ControlNode::~ControlNode() {
  for (auto& c : children_) SetParent(*c, nullptr);
}

const Node& ControlNode::child(std::size_t i) const {
  if (i >= children_.size()) {
    throw std::out_of_range("behaviour-tree node '" + path() + "' has " +
                            std::to_string(children_.size()) + " children, no child " +
                            std::to_string(i));
  }
  return *children_[i];
}

Node& ControlNode::AddChild(std::unique_ptr<Node> child) {
  return InsertChild(children_.size(), std::move(child));
}

Node& ControlNode::InsertChild(std::size_t index, std::unique_ptr<Node> child) {
  CheckEditable("add a child to");
  if (child == nullptr) {
    throw std::invalid_argument("behaviour-tree node '" + path() + "': null child");
  }
  if (index > children_.size()) {
    throw std::out_of_range("behaviour-tree node '" + path() + "': cannot insert at " +
                            std::to_string(index) + " among " +
                            std::to_string(children_.size()) + " children");
  }
  if (FindChild(child->name()) != nullptr) {
    throw std::invalid_argument("behaviour-tree node '" + path() + "' already has a child named '" +
                                child->name() + "'");
  }
  SetParent(*child, this);
  auto it = children_.insert(children_.begin() + static_cast<std::ptrdiff_t>(index),
                             std::move(child));
  return **it;
}

std::unique_ptr<Node> ControlNode::RemoveChild(std::size_t index) {
  CheckEditable("remove a child from");
  if (index >= children_.size()) {
    throw std::out_of_range("behaviour-tree node '" + path() + "': no child " +
                            std::to_string(index) + " to remove");
  }
  if (children_[index]->status() != Status::kIdle) {
    throw std::logic_error("behaviour-tree node '" + children_[index]->path() +
                           "' is not idle: halt it before removing it");
  }
  std::unique_ptr<Node> out = std::move(children_[index]);
  children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(index));
  SetParent(*out, nullptr);
  return out;
}

Status ControlNode::TickInOrderWithMemory(std::size_t* current, Status decisive, double now_s) {
  const Status exhausted = decisive == Status::kFailure ? Status::kSuccess : Status::kFailure;
  while (*current < child_count()) {
    const Status s = mutable_child(*current).Tick(now_s);  // never idle
    if (s == Status::kRunning) return Status::kRunning;
    if (s == decisive) {
      HaltChildren(0, now_s);
      *current = 0;
      return decisive;
    }
    ++*current;
  }
  HaltChildren(0, now_s);
  *current = 0;
  return exhausted;
}

Status ControlNode::TickInOrderReactive(Status decisive, double now_s) {
  const Status exhausted = decisive == Status::kFailure ? Status::kSuccess : Status::kFailure;
  for (std::size_t i = 0; i < child_count(); ++i) {
    const Status s = mutable_child(i).Tick(now_s);  // never idle
    if (s == Status::kRunning) {
      HaltChildren(i + 1, now_s);
      return Status::kRunning;
    }
    if (s == decisive) {
      HaltChildren(0, now_s);
      return decisive;
    }
  }
  HaltChildren(0, now_s);
  return exhausted;
}

void ControlNode::HaltChildren(std::size_t first, double now_s) {
  for (std::size_t i = first; i < children_.size(); ++i) children_[i]->Halt(now_s);
}

void ControlNode::DoHalt(double now_s) {
  HaltChildren(0, now_s);
  ResetMemory();
}

void ControlNode::CheckEditable(const char* what) const {
  if (IsRunning()) {
    throw std::logic_error(std::string("cannot ") + what + " the running behaviour-tree node '" +
                           path() + "': halt it first");
  }
}

}  // namespace irl::agent::bt
