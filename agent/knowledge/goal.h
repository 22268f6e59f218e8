// Ontology (thesis 3.1): predicates and goals. A goal is a conjunction of predicates over
// symbols, e.g. In(screwdriver, hand). Symbols are lemmas of the domain vocabulary; a
// symbol starting with '?' is a variable ("?obj") that a task's argument binds.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace irl::agent::knowledge {

struct SymbolicPredicate {
  std::string name;               // "In"
  std::vector<std::string> args;  // {"screwdriver", "hand"} or {"?obj", "hand"}
  bool operator==(const SymbolicPredicate& o) const { return name == o.name && args == o.args; }
};

struct Goal {
  std::vector<SymbolicPredicate> conjunction;  // all must hold; empty = unknown goal
  bool empty() const { return conjunction.empty(); }
  bool operator==(const Goal& o) const { return conjunction == o.conjunction; }
};

// "In(screwdriver, hand)"; a goal joins its predicates with " & ".
std::string ToString(const SymbolicPredicate& p);
std::string ToString(const Goal& g);

// The inverse of ToString: "In(?obj, hand) & On(cup, table)". nullopt if malformed.
std::optional<Goal> ParseGoal(const std::string& text);

// Replaces variables by their bindings ({"?obj": "screwdriver"}); unbound variables stay.
Goal Bind(const Goal& g, const std::map<std::string, std::string>& bindings);

// Replaces every occurrence of a bound value by its variable: the generalisation of a goal
// stated for give(screwdriver) into the goal of give(?obj).
Goal Generalise(const Goal& g, const std::map<std::string, std::string>& bindings);

}  // namespace irl::agent::knowledge
