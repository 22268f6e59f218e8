// Leaves for the behaviour-tree tests: an action whose outcome and duration are scripted
// and which counts its starts, ticks and halts, and a condition reading a flag. Both can
// append "<name>" to a shared log on every tick, to check the order of ticks.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "agent/bt/leaves.h"

namespace irl::agent::bt::testing {

class ScriptedAction : public ActionNode {
 public:
  // After a start, returns running for running_ticks ticks (the start tick included), then
  // result. result == kRunning: runs until halted.
  explicit ScriptedAction(std::string name, Status result = Status::kSuccess,
                          int running_ticks = 0, std::vector<std::string>* log = nullptr)
      : ActionNode(std::move(name)), result_(result), running_ticks_(running_ticks), log_(log) {}

  std::string type() const override { return "ScriptedAction"; }
  nlohmann::json parameters() const override {
    return {{"result", std::string(ToString(result_))}, {"running_ticks", running_ticks_}};
  }

  void set_result(Status result) { result_ = result; }
  void set_running_ticks(int ticks) { running_ticks_ = ticks; }
  int starts() const { return starts_; }
  int ticks() const { return ticks_; }
  int halts() const { return halts_; }
  double last_halt_s() const { return last_halt_s_; }

 protected:
  Status OnStart(double now_s) override {
    ++starts_;
    remaining_ = running_ticks_;
    return Step();
  }
  Status OnRunning(double now_s) override { return Step(); }
  void OnHalted(double now_s) override {
    ++halts_;
    last_halt_s_ = now_s;
  }

 private:
  Status Step() {
    ++ticks_;
    if (log_ != nullptr) log_->push_back(name());
    if (remaining_ > 0) {
      --remaining_;
      return Status::kRunning;
    }
    return result_;
  }

  Status result_;
  int running_ticks_;
  std::vector<std::string>* log_;
  int remaining_ = 0;
  int starts_ = 0;
  int ticks_ = 0;
  int halts_ = 0;
  double last_halt_s_ = -1.0;
};

class FlagCondition : public ConditionNode {
 public:
  explicit FlagCondition(std::string name, bool value = true,
                         std::vector<std::string>* log = nullptr)
      : ConditionNode(std::move(name)), value_(value), log_(log) {}

  std::string type() const override { return "Flag"; }
  nlohmann::json parameters() const override { return {{"value", value_}}; }
  void set(bool value) { value_ = value; }
  int ticks() const { return ticks_; }

 protected:
  bool Check(double now_s) override {
    ++ticks_;
    if (log_ != nullptr) log_->push_back(name());
    return value_;
  }

 private:
  bool value_;
  std::vector<std::string>* log_;
  int ticks_ = 0;
};

// Statuses of the children of node, in order.
inline std::vector<Status> ChildStatuses(const Node& node) {
  std::vector<Status> out;
  for (std::size_t i = 0; i < node.child_count(); ++i) out.push_back(node.child(i).status());
  return out;
}

}  // namespace irl::agent::bt::testing
