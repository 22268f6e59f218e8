#include "agent/bt/leaves.h"

#include <stdexcept>
#include <utility>

namespace irl::agent::bt {

namespace {
void CheckLeaf(const std::string& what, const std::string& name, const std::string& type,
               const nlohmann::json& parameters) {
  if (type.empty()) throw std::invalid_argument(what + " '" + name + "': empty type");
  if (!parameters.is_object()) {
    throw std::invalid_argument(what + " '" + name + "': parameters must be a JSON object");
  }
}
}  // namespace

Status ConditionNode::DoTick(double now_s) {
  return Check(now_s) ? Status::kSuccess : Status::kFailure;
}

Status ActionNode::DoTick(double now_s) {
  if (status() != Status::kRunning) {
    start_s_ = now_s;
    return OnStart(now_s);
  }
  return OnRunning(now_s);
}

void ActionNode::DoHalt(double now_s) {
  if (status() == Status::kRunning) OnHalted(now_s);
}

Condition::Condition(std::string name, Predicate predicate, std::string type,
                     nlohmann::json parameters)
    : ConditionNode(std::move(name)),
      predicate_(std::move(predicate)),
      type_(std::move(type)),
      parameters_(std::move(parameters)) {
  if (!predicate_) throw std::invalid_argument("Condition '" + this->name() + "': empty predicate");
  CheckLeaf("Condition", this->name(), type_, parameters_);
}

Action::Action(std::string name, TickFunction tick, std::string type, nlohmann::json parameters)
    : Action(std::move(name), Callbacks{std::move(tick), nullptr, nullptr}, std::move(type),
             std::move(parameters)) {}

Action::Action(std::string name, Callbacks callbacks, std::string type, nlohmann::json parameters)
    : ActionNode(std::move(name)),
      callbacks_(std::move(callbacks)),
      type_(std::move(type)),
      parameters_(std::move(parameters)) {
  if (!callbacks_.on_start) throw std::invalid_argument("Action '" + this->name() + "': empty on_start");
  CheckLeaf("Action", this->name(), type_, parameters_);
}

Status Action::OnRunning(double now_s) {
  return callbacks_.on_running ? callbacks_.on_running(now_s) : callbacks_.on_start(now_s);
}

void Action::OnHalted(double now_s) {
  if (callbacks_.on_halted) callbacks_.on_halted(now_s);
}

}  // namespace irl::agent::bt
