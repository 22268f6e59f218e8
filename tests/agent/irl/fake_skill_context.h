// A SkillContext for tests: conditions are answered from sets of known facts, actions
// succeed at once (or fail on request) and change a tiny world (what is held, where the
// last object was delivered). Every call is logged.
#pragma once

#include <deque>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/irl/skill_context.h"
#include "agent/irl/trust_gate.h"
#include "agent/knowledge/goal.h"

namespace irl::agent::irl::testing {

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
    c.method = "map_value";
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

  std::vector<std::string> conditions;  // "KnowsHuman{...}" in call order
  std::vector<std::string> actions;
  std::vector<std::string> halted;

  bool CheckCondition(const std::string& type, const nlohmann::json& params, double) override {
    conditions.push_back(type + params.dump());
    const auto s = [&](const char* k) { return params.value(k, std::string()); };
    if (type == "KnowsHuman") return human_known;
    if (type == "KnowsGoal") return goals.count(s("task")) > 0;
    if (type == "KnowsObject" || type == "SeesObject") return objects.count(s("object")) > 0;
    if (type == "IsHolding") return !holding.empty() && holding == s("object");
    if (type == "IsHoldingSomething") return !holding.empty();
    if (type == "IsHuman") return s("human") == current_human;
    if (type == "HasAffordance") return affordances.count({s("human"), s("object")}) > 0;
    if (type == "Delivered") return !delivered.empty() && delivered == s("location");
    if (type == "GoalHolds") {
      const auto g = knowledge::ParseGoal(s("goal"));
      if (!g) return false;
      for (const auto& p : g->conjunction) {
        if (p.name != "In" || p.args.size() != 2 || p.args[0] != delivered_object || p.args[1] != delivered) {
          return false;
        }
      }
      return true;
    }
    unknown_types.push_back(type);
    return false;
  }

  bt::Status RunAction(const std::string& type, const nlohmann::json& params, double now_s, bool first) override {
    if (first && type != "TrustsGrasp") actions.push_back(type + params.dump());  // gates: see `decisions`
    // The gate is a decision, not a motion: actions_succeed does not apply to it.
    if (type == "TrustsGrasp") {
      if (decided_at && *decided_at == now_s && !decisions.empty()) {
        return decisions.back().ask ? bt::Status::kFailure : bt::Status::kSuccess;
      }
      if (taus.empty()) return bt::Status::kSuccess;
      decisions.push_back(gate.Decide(taus.front()));
      taus.pop_front();
      decided_at = now_s;
      return decisions.back().ask ? bt::Status::kFailure : bt::Status::kSuccess;
    }
    if (!actions_succeed) return bt::Status::kFailure;
    const auto s = [&](const char* k) { return params.value(k, std::string()); };
    if (type == "Grasp") {
      if (!affordances.count({s("human"), s("object")})) return bt::Status::kFailure;
      holding = s("object");
      delivered.clear();
      delivered_object.clear();
    } else if (type == "MoveTo") {
      moved_to = s("location");
    } else if (type == "OpenGripper") {
      delivered = moved_to;
      delivered_object = holding;
      holding.clear();
    } else if (type != "Retreat") {
      unknown_types.push_back(type);
      return bt::Status::kFailure;
    }
    return bt::Status::kSuccess;
  }

  void HaltAction(const std::string& type, double) override { halted.push_back(type); }

  std::vector<std::string> unknown_types;  // leaf types the fake does not know (a test error)
};

}  // namespace irl::agent::irl::testing
