// The IRL process (thesis 3.3, figures 3.7-3.8): a failing condition node of a behaviour
// tree is an impasse with a type, which says what knowledge is missing and therefore what
// the agent asks for. The type is the "impasse" parameter of the condition.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace irl::agent::cognition {

enum class ImpasseType {
  kUnknownHuman,          // the person's name / dominant hand        -> keyboard entries
  kUnknownGoal,           // the goal of a task                       -> "the goal is ..."
  kUnknownObject,         // what an object word refers to           -> pointing
  kUnknownProcedureStep,  // the next step of a task                 -> "pickup screwdriver"
  kMissingAffordance,     // where this person wants this object taken -> grasp demonstration
  kUnclearSpeech,         // a word outside the vocabulary or low STT confidence -> repeat
  kUncertainPrediction,   // the trust method says the grasp is risky -> demonstration
  kUnclearWord,           // two repeats did not help: one word, or a yes/no on what was heard
  kUnknownWord,           // a content word of a request outside the vocabulary -> "a task, the goal is ..."
                          //                                                     or "an object" and pointing
  kSynonym,               // a new task word taught with a known task's goal  -> yes / no
  kContradiction,         // "this is the wrench" pointing at an object recognised as another
                          // word ("wrench=screwdriver": said=recognised) -> point at the one meant
  kRepair,                // the person repaired a mistake (agent/cognition/repair.cc): "stop" ->
                          // "Shall I continue?" (yes / no); a demonstration or a lesson taken back
                          // -> the question asked again ("missing_affordance:screwdriver")
};

// "unknown_human", "unknown_goal", "unknown_object", "unknown_procedure_step",
// "missing_affordance", "unclear_speech", "uncertain_prediction", "unclear_word", "unknown_word",
// "synonym", "contradiction", "repair".
const char* ImpasseName(ImpasseType type);
std::optional<ImpasseType> ImpasseFromName(const std::string& name);
const std::vector<std::string>& ImpasseNames();  // in enum order

struct Impasse {
  ImpasseType type = ImpasseType::kUnclearSpeech;
  std::string about;      // the symbol concerned: a task, an object, a person key
  std::string node_path;  // the failing condition's path in the request tree
};

}  // namespace irl::agent::cognition
