// The oracle minimum of questions (DESIGN.md §6): how many questions the scenario's
// unknowns strictly require, computed from the scenario and the agent's initial knowledge,
// never from the run. One question per unknown item, in script order:
//   a person who arrives and is not in the database             1 (name and hand, one form)
//   a requested task that is not known                          1 (its goal)
//                                                                + 1 per step of its procedure
//   an object word not known                                    1 (pointing)
//   a (person, object) pair whose grasp must be shown          1 (one demonstration session)
// A task needs a grasp of its object if it is pickup or its procedure has a pickup step.
// Explanation requests ("why") and repetitions caused by speech noise are not counted.
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "operators/interaction_spec.h"

namespace irl::runner {

struct InitialKnowledge {
  std::set<int> humans;                                  // characterised tags
  std::map<std::string, std::size_t> task_steps;         // known tasks -> number of steps (prior: 0)
  std::set<std::string> tasks_with_pickup;               // known tasks whose procedure picks up
  std::set<std::string> objects;                         // object words with an appearance
  std::set<std::pair<std::string, std::string>> grasps;  // (person key "human_<tag>", object)
};

// From the agent's KnowledgeReport()["known"] (before the episode starts).
InitialKnowledge InitialKnowledgeFrom(const nlohmann::json& known);

struct OracleCount {
  int total = 0;
  std::map<std::string, int> by_type;  // impasse type -> count
};

OracleCount OracleMinimumQuestions(const operators::InteractionSpec& spec, const InitialKnowledge& initial);

}  // namespace irl::runner
