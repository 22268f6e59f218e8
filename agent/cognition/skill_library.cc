#include "agent/cognition/skill_library.h"

#include <stdexcept>

#include "agent/cognition/impasse.h"
#include "agent/knowledge/goal.h"

namespace irl::agent::cognition {
using nlohmann::json;

namespace {

json Leaf(const std::string& type, const std::string& name, json params = json::object()) {
  return {{"type", type}, {"name", name}, {"parameters", params}};
}

json Control(const std::string& type, const std::string& name, json children) {
  return {{"type", type}, {"name", name}, {"parameters", json::object()}, {"children", children}};
}

// The act-or-ask gate (thesis 5.4.3, figure 7.4): succeeds when the trust method's
// tau for the grasp the network chose is below tau_thresh, else fails with the impasse
// uncertain_prediction (the agent asks for a demonstration).
json TrustLeaf(const std::string& human) {
  return Leaf("TrustsGrasp", "trusts_grasp", {{"human", human}, {"object", "?obj"}, {"impasse", ImpasseName(ImpasseType::kUncertainPrediction)}});
}

json HumanBranch(const std::string& human) {
  return Control("Sequence", human,
                 {Leaf("IsHuman", "is:" + human, {{"human", human}}),
                  Leaf("HasAffordance", "knows_grasp", {{"human", human}, {"object", "?obj"}}),
                  TrustLeaf(human), Leaf("Grasp", "grasp", {{"human", human}, {"object", "?obj"}})});
}

}  // namespace

bt::NodeRegistry MakeRegistry(SkillContext& ctx) {
  bt::NodeRegistry registry;
  RegisterSkillLeaves(&registry, ctx);
  return registry;
}

json PickupTemplate() {
  // json::array: a braced list of one json is a copy, not an array, for some compilers (clang).
  json by_preference = Control(
      "Fallback", "grasp_by_preference",
      json::array({Control("Sequence", "default",
                           {Leaf("HasAffordance", "knows_grasp",
                                 {{"human", "?human"}, {"object", "?obj"}, {"impasse", ImpasseName(ImpasseType::kMissingAffordance)}}),
                            TrustLeaf("?human"), Leaf("Grasp", "grasp", {{"human", "?human"}, {"object", "?obj"}})})}));
  return Control("Fallback", "pickup(?obj)",
                 {Leaf("IsHolding", "holding", {{"object", "?obj"}}),
                  Control("Sequence", "do",
                          {Leaf("SeesObject", "sees", {{"object", "?obj"}}), by_preference,
                           Leaf("IsHolding", "post:holding", {{"object", "?obj"}})})});
}

json PutinTemplate() {
  return Control("Fallback", "putin(?loc)",
                 {Leaf("Delivered", "delivered", {{"location", "?loc"}}),
                  Control("Sequence", "do",
                          {Leaf("IsHoldingSomething", "holding"),
                           Leaf("KnowsHuman", "knows_receiver", {{"impasse", ImpasseName(ImpasseType::kUnknownHuman)}}),
                           Leaf("MoveTo", "move_to", {{"location", "?loc"}}), Leaf("OpenGripper", "release"),
                           Leaf("Retreat", "retreat"), Leaf("Delivered", "post:delivered", {{"location", "?loc"}})})});
}

json BinpickTemplate() {
  return Control("Fallback", "binpick(?loc)",
                 {Leaf("BinEmpty", "bin_empty", {{"location", "?loc"}}),
                  Control("Sequence", "do",
                          {Leaf("ClearBin", "clear_bin", {{"location", "?loc"}}),
                           Leaf("BinEmpty", "post:bin_empty", {{"location", "?loc"}})})});
}

bool AddHumanBranch(json* pickup, const std::string& human_key) {
  // Only reads until the insertion point is found (operator[] would add keys and elements to
  // a tree of another shape before the throw).
  const auto children = [](json& node) -> json* {
    if (!node.is_object()) return nullptr;
    const auto it = node.find("children");
    return it != node.end() && it->is_array() ? &*it : nullptr;
  };
  const auto named = [](const json& node, const std::string& name) {
    if (!node.is_object()) return false;
    const auto it = node.find("name");
    return it != node.end() && *it == name;
  };
  json* top = children(*pickup);
  json* do_children = top && top->size() >= 2 ? children((*top)[1]) : nullptr;
  if (do_children) {
    for (json& c : *do_children) {
      json* branches = named(c, "grasp_by_preference") ? children(c) : nullptr;
      if (!branches || branches->empty() || !named(branches->back(), "default")) continue;
      for (const json& b : *branches) {
        if (named(b, human_key)) return false;
      }
      branches->insert(branches->end() - 1, HumanBranch(human_key));
      return true;
    }
  }
  throw std::invalid_argument("pickup template has no grasp_by_preference fallback ending with a default branch");
}

json BindVariables(const json& tree, const std::map<std::string, std::string>& bindings) {
  if (tree.is_string()) {
    std::string s = tree.get<std::string>();
    // Longest variable names first, so "?obj" never eats part of a longer name.
    for (auto it = bindings.rbegin(); it != bindings.rend(); ++it) {
      std::size_t pos = 0;
      while ((pos = s.find(it->first, pos)) != std::string::npos) {
        s.replace(pos, it->first.size(), it->second);
        pos += it->second.size();
      }
    }
    return s;
  }
  if (tree.is_array() || tree.is_object()) {
    json out = tree;
    for (auto it = out.begin(); it != out.end(); ++it) *it = BindVariables(*it, bindings);
    return out;
  }
  return tree;
}

bool IsLocationSymbol(const std::string& symbol) { return symbol == "hand" || symbol == "table" || symbol == "bin"; }

std::string ToString(const Request& r) {
  std::string s = r.task + "(";
  for (std::size_t i = 0; i < r.args.size(); ++i) s += (i ? ", " : "") + r.args[i];
  return s + ")";
}

json ExpandSkill(const std::string& name, const std::vector<std::string>& args,
                 const memory::ProceduralMemory& procedures, const memory::SemanticMemory& semantic,
                 const std::string& human_key) {
  const memory::SkillRecord* skill = procedures.Find(name);
  if (!skill) throw std::invalid_argument("unknown skill \"" + name + "\"");
  std::map<std::string, std::string> bindings{{"?human", human_key}};
  for (std::size_t i = 0; i < skill->params.size() && i < args.size(); ++i) bindings[skill->params[i]] = args[i];
  if (skill->prior) return BindVariables(skill->tree, bindings);
  json steps = json::array();
  for (const knowledge::SkillStep& step : skill->steps) {
    std::vector<std::string> step_args;
    for (const auto& a : step.args) step_args.push_back(bindings.count(a) ? bindings.at(a) : a);
    steps.push_back(ExpandSkill(step.skill, step_args, procedures, semantic, human_key));
  }
  Request r{name, args, human_key};
  const auto goal = semantic.TaskGoal(name);
  json achieve = json::array();
  if (goal) {
    achieve.push_back(Leaf("GoalHolds", "goal_holds", {{"goal", knowledge::ToString(knowledge::Bind(*goal, bindings))}}));
  }
  achieve.push_back(Control("Sequence", "procedure", steps));
  return Control("Fallback", ToString(r), achieve);
}

json RequestTree(const Request& request, const memory::ProceduralMemory& procedures,
                 const memory::SemanticMemory& semantic) {
  const memory::SkillRecord* skill = procedures.Find(request.task);
  json children = json::array();
  children.push_back(Leaf("KnowsHuman", "knows_human", {{"impasse", ImpasseName(ImpasseType::kUnknownHuman)}}));
  const bool learned = !skill || !skill->prior;
  if (learned) {
    children.push_back(Leaf("KnowsGoal", "knows_goal", {{"task", request.task}, {"impasse", ImpasseName(ImpasseType::kUnknownGoal)}}));
  }
  for (const std::string& a : request.args) {
    if (IsLocationSymbol(a)) continue;
    children.push_back(Leaf("KnowsObject", "knows:" + a, {{"object", a}, {"impasse", ImpasseName(ImpasseType::kUnknownObject)}}));
  }
  const auto goal = semantic.TaskGoal(request.task);
  if (skill) {
    children.push_back(ExpandSkill(request.task, request.args, procedures, semantic, request.human_key));
  }
  if (learned && goal) {
    std::map<std::string, std::string> bindings;
    const std::vector<std::string> params = skill ? skill->params : std::vector<std::string>{"?obj"};
    for (std::size_t i = 0; i < params.size() && i < request.args.size(); ++i) bindings[params[i]] = request.args[i];
    children.push_back(Leaf("GoalHolds", "goal_reached",
                            {{"goal", knowledge::ToString(knowledge::Bind(*goal, bindings))},
                             {"task", request.task},
                             {"impasse", ImpasseName(ImpasseType::kUnknownProcedureStep)}}));
  }
  return Control("Sequence", "request:" + ToString(request), children);
}

}  // namespace irl::agent::cognition
