// A SkillContext for tests: conditions are answered from sets of known facts, actions
// succeed at once (or fail on request) and change a tiny world (what is held, where the
// last object was delivered). Every call is logged as "Type{parameters}".
#pragma once

#include <deque>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/cognition/skill_context.h"
#include "agent/cognition/trust_gate.h"
#include "agent/knowledge/goal.h"

namespace irl::agent::cognition::testing {

class FakeSkillContext : public SkillContext {
 public:
  bool human_known = true;
  std::string current_human = "human_1";
  std::set<std::string> goals;    // tasks whose goal is known
  std::set<std::string> objects;  // object words known (and seen on the table)
  std::set<std::pair<std::string, std::string>> affordances;  // (person key, object)
  bool actions_succeed = true;
  // TrustsGrasp: each new decision takes the next crafted tau and goes through the agent's
  // own rule (TrustGate); the same decision is reused within a tick (a person's branch failing
  // on it falls through to the default branch's gate), as IrlAgent does. No tau left = trusted.
  TrustGate gate{[] {
    TrustConfig c;
    c.method = learning::TrustMethod::kMapValue;
    c.schedule = {{0, 0.5}};
    return c;
  }()};
  std::deque<double> taus;
  std::vector<GateDecision> decisions;
  std::optional<double> decided_at;  // tick time of the last decision

  // The world.
  std::string holding;
  std::string moved_to;
  std::string delivered;         // location of the last release
  std::string delivered_object;  // what was released there
  bool bin_empty = false;        // the bin looked empty (ClearBin empties it)

  std::vector<std::string> conditions;  // "KnowsHuman{}" in call order (the symbols it was asked)
  std::vector<std::string> actions;     // "Grasp{"human":...,"object":...}" on the first tick of a run
  std::vector<std::string> halted;

  bool KnowsHuman() override {
    Log("KnowsHuman", {});
    return human_known;
  }
  bool KnowsGoal(const std::string& task) override {
    Log("KnowsGoal", {{"task", task}});
    return goals.count(task) > 0;
  }
  bool KnowsObject(const std::string& object) override {
    Log("KnowsObject", {{"object", object}});
    return objects.count(object) > 0;
  }
  bool SeesObject(const std::string& object) override {
    Log("SeesObject", {{"object", object}});
    return objects.count(object) > 0;
  }
  bool IsHolding(const std::string& object) override {
    Log("IsHolding", {{"object", object}});
    return !holding.empty() && holding == object;
  }
  bool IsHoldingSomething() override {
    Log("IsHoldingSomething", {});
    return !holding.empty();
  }
  bool IsHuman(const std::string& human) override {
    Log("IsHuman", {{"human", human}});
    return human == current_human;
  }
  bool HasAffordance(const std::string& human, const std::string& object) override {
    Log("HasAffordance", {{"human", human}, {"object", object}});
    return affordances.count({human, object}) > 0;
  }
  bool Delivered(const std::string& location) override {
    Log("Delivered", {{"location", location}});
    return !delivered.empty() && delivered == location;
  }
  bool GoalHolds(const std::string& goal) override {
    Log("GoalHolds", {{"goal", goal}});
    const auto g = knowledge::ParseGoal(goal);
    if (!g) return false;
    for (const auto& p : g->conjunction) {
      if (p.name != "In" || p.args.size() != 2 || p.args[0] != delivered_object || p.args[1] != delivered) {
        return false;
      }
    }
    return true;
  }

  // The gate is a decision, not a motion: actions_succeed does not apply to it, and it is not
  // logged in `actions` (see `decisions`).
  bt::Status TrustsGrasp(const std::string&, const std::string&, double now_s, bool) override {
    if (decided_at && *decided_at == now_s && !decisions.empty()) {
      return decisions.back().ask ? bt::Status::kFailure : bt::Status::kSuccess;
    }
    if (taus.empty()) return bt::Status::kSuccess;
    decisions.push_back(gate.Decide(taus.front()));
    taus.pop_front();
    decided_at = now_s;
    return decisions.back().ask ? bt::Status::kFailure : bt::Status::kSuccess;
  }
  bt::Status Grasp(const std::string& human, const std::string& object, double, bool first) override {
    if (first) actions.push_back("Grasp" + nlohmann::json{{"human", human}, {"object", object}}.dump());
    if (!actions_succeed || !affordances.count({human, object})) return bt::Status::kFailure;
    holding = object;
    delivered.clear();
    delivered_object.clear();
    return bt::Status::kSuccess;
  }
  bt::Status MoveTo(const std::string& location, double, bool first) override {
    if (first) actions.push_back("MoveTo" + nlohmann::json{{"location", location}}.dump());
    if (!actions_succeed) return bt::Status::kFailure;
    moved_to = location;
    return bt::Status::kSuccess;
  }
  bt::Status OpenGripper(double, bool first) override {
    if (first) actions.push_back("OpenGripper{}");
    if (!actions_succeed) return bt::Status::kFailure;
    delivered = moved_to;
    delivered_object = holding;
    holding.clear();
    return bt::Status::kSuccess;
  }
  bt::Status Retreat(double, bool first) override {
    if (first) actions.push_back("Retreat{}");
    return actions_succeed ? bt::Status::kSuccess : bt::Status::kFailure;
  }
  bool BinEmpty(const std::string& location) override {
    Log("BinEmpty", {{"location", location}});
    return bin_empty;
  }
  bt::Status ClearBin(const std::string& location, double, bool first) override {
    if (first) actions.push_back("ClearBin" + nlohmann::json{{"location", location}}.dump());
    if (!actions_succeed) return bt::Status::kFailure;
    bin_empty = true;
    return bt::Status::kSuccess;
  }
  void HaltAction(const std::string& type, double) override { halted.push_back(type); }

 private:
  void Log(const char* type, const nlohmann::json& symbols) {
    conditions.push_back(type + (symbols.is_null() ? std::string("{}") : symbols.dump()));
  }
};

}  // namespace irl::agent::cognition::testing
