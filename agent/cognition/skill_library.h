// The agent's skills as behaviour trees (thesis 3.1.4, figure 3.3: preconditions -> action
// -> postconditions; table 6.2: the prior skills pickup(obj) and putin(location)), the
// request trees the IRL process grows, and the node registry that binds leaves to a
// SkillContext so that every tree round-trips through JSON.
//
// Templates use variables: ?obj (an object), ?loc (a location), ?human (the person served
// by the request, "human_<tag>"). pickup(?obj):
//
//   Fallback pickup(?obj)
//     IsHolding{?obj}                                  postcondition already true
//     Sequence do
//       SeesObject{?obj}                               precondition
//       Fallback grasp_by_preference                   one branch per person who taught a grasp
//         Sequence human_1: IsHuman{human_1}, HasAffordance{human_1, ?obj}, TrustsGrasp{human_1, ?obj}
//                           [impasse uncertain_prediction], Grasp{human_1, ?obj}
//         Sequence default: HasAffordance{?human, ?obj} [impasse missing_affordance],
//                           TrustsGrasp{?human, ?obj} [impasse uncertain_prediction], Grasp{?human, ?obj}
//       IsHolding{?obj}                                postcondition
//
// TrustsGrasp is the uncertainty-aware gate (thesis 5.4.3, figure 7.4): at the
// observation pose it lets the trust method score the grasp the network chose and succeeds iff
// tau < tau_thresh (so it is an action leaf: it runs while the arm returns to look). With no
// trust method configured it always succeeds. A person's branch failing on it falls through to
// the default branch, whose gate gives the same (cached) decision and raises the impasse.
//
// The default branch is the one that drives preference learning: it fails with a
// missing-affordance impasse for a person who has not shown this object yet. A person's
// branch is inserted before it the first time they teach a grasp.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/bt/node_registry.h"
#include "agent/cognition/skill_context.h"
#include "agent/cognition/skill_leaves.h"
#include "agent/knowledge/skill_step.h"
#include "agent/memory/procedural_memory.h"
#include "agent/memory/semantic_memory.h"

namespace irl::agent::cognition {

// A registry knowing the built-in control nodes and every leaf type (skill_leaves.h), bound
// to ctx.
bt::NodeRegistry MakeRegistry(SkillContext& ctx);

// Prior skill templates (table 6.2).
nlohmann::json PickupTemplate();
nlohmann::json PutinTemplate();
// The bin-picking skill (thesis 4.2), prior knowledge of a robot installed at a bin:
//   Fallback binpick(?loc)
//     BinEmpty{?loc}                 postcondition already true (the last look saw it empty)
//     Sequence do
//       ClearBin{?loc}               the learned push-and-grasp policy, until it looks empty
//       BinEmpty{?loc}               postcondition
nlohmann::json BinpickTemplate();

// Inserts person human_key's branch into a pickup template before its default branch.
// Returns false (and changes nothing) if the branch is already there.
bool AddHumanBranch(nlohmann::json* pickup_template, const std::string& human_key);

// Replaces variables in every string of the tree (names and parameter values).
nlohmann::json BindVariables(const nlohmann::json& tree, const std::map<std::string, std::string>& bindings);

// The tree of skill `name` applied to args, with its steps expanded from procedural memory
// (a learned task expands into its steps' trees). Throws std::invalid_argument for an
// unknown skill.
nlohmann::json ExpandSkill(const std::string& name, const std::vector<std::string>& args,
                           const memory::ProceduralMemory& procedures, const memory::SemanticMemory& semantic,
                           const std::string& human_key);

// A request: a task (learned or prior skill) on arguments, for a person.
struct Request {
  std::string task;               // "give"
  std::vector<std::string> args;  // {"screwdriver"}
  std::string human_key;          // "human_1"
};
std::string ToString(const Request& r);  // "give(screwdriver)"

// The request tree:
//   Sequence give(screwdriver)
//     KnowsHuman                                 [impasse unknown_human]
//     KnowsGoal{give}                            [impasse unknown_goal]     (learned tasks)
//     KnowsObject{screwdriver}                   [impasse unknown_object]   (each object argument)
//     Fallback achieve                                                       (learned tasks)
//       GoalHolds{In(screwdriver, hand)}
//       Sequence procedure: the steps learned so far, expanded
//     GoalHolds{In(screwdriver, hand)}           [impasse unknown_procedure_step]
// A prior skill requested directly has the first and third kinds of checks and its tree.
nlohmann::json RequestTree(const Request& request, const memory::ProceduralMemory& procedures,
                           const memory::SemanticMemory& semantic);

// The words of the arguments that are not objects: locations ("hand", "table", "bin").
bool IsLocationSymbol(const std::string& symbol);

}  // namespace irl::agent::cognition
