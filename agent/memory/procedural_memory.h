// Procedural memory (thesis 3.2.4): skills as behaviour trees. A prior skill (pickup,
// putin: table 6.2) is a tree template built in code; a learned task (give) is a sequence
// of steps, each a skill applied to arguments, learned one question at a time. Templates are
// behaviour-tree JSON (agent/bt/serialization.h) with variables ("?obj") that a request
// binds; per-person branches are added to a template when a person teaches a preference.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/knowledge/skill_step.h"

namespace irl::agent::memory {

struct SkillRecord {
  std::string name;                          // "pickup", "give"
  std::vector<std::string> params;           // {"?obj"}
  bool prior = false;                        // built in (table 6.2) or learned
  std::vector<knowledge::SkillStep> steps;   // learned tasks: their procedure, in order
  nlohmann::json tree;                       // prior skills: the BT template
  std::string learned_from;                  // "prior" or "human_1 at 20.1 s"
};

class ProceduralMemory {
 public:
  void Add(SkillRecord record);  // replaces a record of the same name
  const SkillRecord* Find(const std::string& name) const;
  SkillRecord* FindMutable(const std::string& name);
  const std::map<std::string, SkillRecord>& skills() const { return skills_; }

  nlohmann::json ToJson() const;
  // Throws io::JsonInputError (sim/io/json_path.h: key path, what is wrong) on a malformed document.
  static ProceduralMemory FromJson(const nlohmann::json& j);

 private:
  std::map<std::string, SkillRecord> skills_;
};

}  // namespace irl::agent::memory
