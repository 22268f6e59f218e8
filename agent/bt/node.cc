#include "agent/bt/node.h"

#include <ostream>
#include <stdexcept>
#include <utility>

#include "agent/bt/observer.h"

namespace irl::agent::bt {

std::string_view ToString(Status status) {
  switch (status) {
    case Status::kIdle:
      return "idle";
    case Status::kRunning:
      return "running";
    case Status::kSuccess:
      return "success";
    case Status::kFailure:
      return "failure";
  }
  return "invalid";
}

std::optional<Status> StatusFromString(std::string_view text) {
  for (Status s : {Status::kIdle, Status::kRunning, Status::kSuccess, Status::kFailure}) {
    if (ToString(s) == text) return s;
  }
  return std::nullopt;
}

std::ostream& operator<<(std::ostream& os, Status status) { return os << ToString(status); }

std::string_view ToString(NodeKind kind) {
  switch (kind) {
    case NodeKind::kControl:
      return "control";
    case NodeKind::kDecorator:
      return "decorator";
    case NodeKind::kCondition:
      return "condition";
    case NodeKind::kAction:
      return "action";
  }
  return "invalid";
}

Node::Node(std::string name) : name_(std::move(name)) {
  if (name_.empty()) throw std::invalid_argument("behaviour-tree node name is empty");
  if (name_.find('/') != std::string::npos) {
    throw std::invalid_argument("behaviour-tree node name '" + name_ + "' contains '/'");
  }
}

Node::~Node() = default;

Status Node::Tick(double now_s) {
  const Status result = DoTick(now_s);
  if (result == Status::kIdle) {
    throw std::logic_error("behaviour-tree node '" + path() + "' (" + type() +
                           ") returned idle from a tick");
  }
  last_tick_s_ = now_s;
  SetStatus(result, now_s);
  return result;
}

void Node::Halt(double now_s) {
  if (status_ == Status::kIdle) return;
  DoHalt(now_s);
  SetStatus(Status::kIdle, now_s);
}

nlohmann::json Node::parameters() const { return nlohmann::json::object(); }

std::size_t Node::child_count() const { return 0; }

const Node& Node::child(std::size_t i) const {
  throw std::out_of_range("behaviour-tree node '" + path() + "' has no child " + std::to_string(i));
}

Node& Node::child(std::size_t i) { return const_cast<Node&>(static_cast<const Node&>(*this).child(i)); }

const Node* Node::FindChild(std::string_view name) const {
  for (std::size_t i = 0; i < child_count(); ++i) {
    if (child(i).name() == name) return &child(i);
  }
  return nullptr;
}

Node* Node::FindChild(std::string_view name) {
  return const_cast<Node*>(static_cast<const Node&>(*this).FindChild(name));
}

std::string Node::path() const {
  std::vector<const std::string*> names;
  for (const Node* n = this; n != nullptr; n = n->parent_) names.push_back(&n->name_);
  std::string out;
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    if (!out.empty()) out += '/';
    out += **it;
  }
  return out;
}

void Node::SetStatus(Status status, double now_s) {
  if (status == status_) return;
  const Status previous = status_;
  status_ = status;
  const Node* root = this;
  while (root->parent_ != nullptr) root = root->parent_;
  const internal::ObserverList* list = root->observers_;
  if (list == nullptr || list->observers.empty()) return;
  StatusChange change;
  change.time_s = now_s;
  change.tick = list->tick;
  change.path = path();
  change.name = name_;
  change.type = type();
  change.kind = kind();
  change.previous = previous;
  change.current = status;
  change.node = this;
  for (StatusObserver* observer : list->observers) observer->OnStatusChange(change);
}

namespace {
void Visit(const Node& node, int depth, const std::function<void(const Node&, int)>& visit) {
  visit(node, depth);
  for (std::size_t i = 0; i < node.child_count(); ++i) Visit(node.child(i), depth + 1, visit);
}
}  // namespace

void ForEachNode(const Node& root, const std::function<void(const Node& node, int depth)>& visit) {
  Visit(root, 0, visit);
}

const Node* FindNode(const Node& root, std::string_view path) {
  std::size_t slash = path.find('/');
  if (path.substr(0, slash) != root.name()) return nullptr;
  const Node* node = &root;
  while (slash != std::string_view::npos) {
    path.remove_prefix(slash + 1);
    slash = path.find('/');
    node = node->FindChild(path.substr(0, slash));
    if (node == nullptr) return nullptr;
  }
  return node;
}

Node* FindNode(Node& root, std::string_view path) {
  return const_cast<Node*>(FindNode(static_cast<const Node&>(root), path));
}

}  // namespace irl::agent::bt
