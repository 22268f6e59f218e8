#include "agent/bt/decorators.h"

#include <stdexcept>
#include <utility>

namespace irl::agent::bt {

Decorator::Decorator(std::string name, std::unique_ptr<Node> child) : Node(std::move(name)) {
  if (child) SetChild(std::move(child));
}

Decorator::~Decorator() {
  if (child_) SetParent(*child_, nullptr);
}

const Node& Decorator::child(std::size_t i) const {
  if (i != 0 || !child_) {
    throw std::out_of_range("behaviour-tree decorator '" + path() + "' has no child " +
                            std::to_string(i));
  }
  return *child_;
}

Node& Decorator::SetChild(std::unique_ptr<Node> child) {
  if (IsRunning()) {
    throw std::logic_error("cannot set the child of the running behaviour-tree decorator '" +
                           path() + "': halt it first");
  }
  if (child == nullptr) {
    throw std::invalid_argument("behaviour-tree decorator '" + path() + "': null child");
  }
  if (child_) SetParent(*child_, nullptr);
  child_ = std::move(child);
  SetParent(*child_, this);
  return *child_;
}

std::unique_ptr<Node> Decorator::ReleaseChild() {
  if (IsRunning()) {
    throw std::logic_error("cannot release the child of the running behaviour-tree decorator '" +
                           path() + "': halt it first");
  }
  if (child_) SetParent(*child_, nullptr);
  return std::move(child_);
}

Node& Decorator::decorated() {
  if (!child_) {
    throw std::logic_error("behaviour-tree decorator '" + path() + "' (" + type() +
                           ") has no child");
  }
  return *child_;
}

void Decorator::DoHalt(double now_s) {
  if (child_) child_->Halt(now_s);
  ResetMemory();
}

Status Inverter::DoTick(double now_s) {
  Node& c = decorated();
  switch (c.Tick(now_s)) {
    case Status::kSuccess:
      c.Halt(now_s);
      return Status::kFailure;
    case Status::kFailure:
      c.Halt(now_s);
      return Status::kSuccess;
    case Status::kRunning:
    case Status::kIdle:
      break;
  }
  return Status::kRunning;
}

Retry::Retry(std::string name, int num_attempts, std::unique_ptr<Node> child)
    : Decorator(std::move(name), std::move(child)), num_attempts_(num_attempts) {
  if (num_attempts_ < 1) {
    throw std::invalid_argument("Retry '" + this->name() + "': num_attempts must be >= 1, got " +
                                std::to_string(num_attempts_));
  }
}

nlohmann::json Retry::parameters() const { return {{"num_attempts", num_attempts_}}; }

Status Retry::DoTick(double now_s) {
  Node& c = decorated();
  while (true) {
    switch (c.Tick(now_s)) {
      case Status::kRunning:
      case Status::kIdle:
        return Status::kRunning;
      case Status::kSuccess:
        c.Halt(now_s);
        failures_ = 0;
        return Status::kSuccess;
      case Status::kFailure:
        c.Halt(now_s);
        if (++failures_ >= num_attempts_) {
          failures_ = 0;
          return Status::kFailure;
        }
        break;
    }
  }
}

FunctionDecorator::FunctionDecorator(std::string name, TickFunction tick, std::string type,
                                     nlohmann::json parameters, std::unique_ptr<Node> child)
    : Decorator(std::move(name), std::move(child)),
      tick_(std::move(tick)),
      type_(std::move(type)),
      parameters_(std::move(parameters)) {
  if (!tick_) throw std::invalid_argument("FunctionDecorator '" + this->name() + "': empty function");
  if (!parameters_.is_object()) {
    throw std::invalid_argument("FunctionDecorator '" + this->name() +
                                "': parameters must be a JSON object");
  }
  if (type_.empty()) throw std::invalid_argument("FunctionDecorator '" + this->name() + "': empty type");
}

Status FunctionDecorator::DoTick(double now_s) {
  const Status s = tick_(decorated(), now_s);
  if (s == Status::kSuccess || s == Status::kFailure) decorated().Halt(now_s);
  return s;  // idle is rejected by Node::Tick
}

void FunctionDecorator::DoHalt(double now_s) {
  Decorator::DoHalt(now_s);
  if (on_halted_) on_halted_(now_s);
}

}  // namespace irl::agent::bt
