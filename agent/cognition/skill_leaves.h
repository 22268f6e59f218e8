// The leaf types of the agent's behaviour trees (thesis table 3.1: conditions and actions),
// one class each, registered in a bt::NodeRegistry under its type name and bound to a
// SkillContext. A leaf keeps its parameters (strings: symbols such as "?obj" already bound,
// "impasse" naming the impasse its failure raises) so that a tree round-trips through JSON.
#pragma once

#include <string>
#include <vector>

#include "agent/bt/node_registry.h"
#include "agent/cognition/skill_context.h"

namespace irl::agent::cognition {

struct LeafType {
  std::string type;
  bool action = false;            // action or condition
  std::vector<std::string> keys;  // allowed parameter keys
};
// Every leaf type of the agent's trees.
const std::vector<LeafType>& LeafTypes();

// Registers every leaf type, bound to ctx (which must outlive the nodes made). A factory
// throws bt::ParameterError for a parameter key its type does not allow or a value that is
// not a string.
void RegisterSkillLeaves(bt::NodeRegistry* registry, SkillContext& ctx);

}  // namespace irl::agent::cognition
