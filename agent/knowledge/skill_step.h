// Ontology (thesis 3.1, 3.3): a step of a procedure, i.e. a skill applied to arguments:
// pickup(?obj), putin(hand). Arguments may be variables bound by the task's arguments.
#pragma once

#include <string>
#include <vector>

namespace irl::agent::knowledge {

struct SkillStep {
  std::string skill;              // "pickup"
  std::vector<std::string> args;  // {"?obj"} or {"hand"}
  bool operator==(const SkillStep& o) const { return skill == o.skill && args == o.args; }
};

// "pickup(?obj)".
inline std::string ToString(const SkillStep& s) {
  std::string out = s.skill + "(";
  for (std::size_t i = 0; i < s.args.size(); ++i) out += (i ? ", " : "") + s.args[i];
  return out + ")";
}

}  // namespace irl::agent::knowledge
