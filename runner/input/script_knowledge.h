// What the people of an interaction scenario taught the robot according to the script: the
// testbench's ground truth of the robot's knowledge, kept apart from the agent's own memories.
// The question oracle (runner/episode/question_oracle.h) starts from one and ends with one.
//
// `irlbench run` writes the one at the end of an episode beside agent_state.json, as
// agent_state.taught.json; `irlbench run --agent-state X.json` reads X.taught.json back, so
// that the oracle of the next episode knows what the saved state was taught. The file is
// written and read here:
//
//   {"format": "irlbench-script-knowledge", "version": 1,
//    "humans": [1, 2],                                          characterised people (tags)
//    "tasks": [{"task": "give", "steps": 2, "picks_up": true,  known tasks (prior skills too);
//               "goal": "the goal is {object} in hand"}],      the goal phrase it was taught with
//                                                               (absent for the prior skills)
//    "objects": ["screwdriver", "wrench"],                      object words shown to the robot
//    "grasps": [{"tag": 1, "object": "wrench"}]}               (person, object) grasps shown
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "operators/interaction_spec.h"

namespace irl::runner {

struct ScriptKnowledge {
  std::set<int> humans;                                  // characterised people, by tag
  std::map<std::string, std::size_t> task_steps;         // known task word -> steps taught (prior: 0)
  std::set<std::string> tasks_with_pickup;               // known tasks that pick their object up
  std::map<std::string, std::string> task_goals;         // known task word -> the goal phrase taught
  std::set<std::string> objects;                         // object words with a known appearance
  std::set<std::pair<int, std::string>> grasps;          // (person tag, object word)
};

// The scenario's prior (its "agent" section): the known humans and the prior skills of thesis
// table 6.2, pickup (which picks up) and putin.
ScriptKnowledge PriorKnowledge(const operators::InteractionSpec& spec);

// Everything either one holds.
ScriptKnowledge Union(ScriptKnowledge a, const ScriptKnowledge& b);

// The companion file of an agent state: "dir/x.json" -> "dir/x.taught.json" (any other name
// gets ".taught.json" appended).
std::string TaughtFileFor(const std::string& agent_state_file);

// The file's text (sorted, pretty-printed, ends with a newline).
std::string ScriptKnowledgeText(const ScriptKnowledge& k);

// Reads the file's text strictly. Throws InputError naming `file` and the key path.
ScriptKnowledge ParseScriptKnowledge(const std::string& text, const std::string& file);

}  // namespace irl::runner
