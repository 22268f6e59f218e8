// Explanations (thesis 3.1, 7.1: "reason and have at least partial explanation
// abilities"): what the agent is doing, why, and how, in plain words, generated from the
// running branch of its behaviour tree and from its memories.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agent/cognition/impasse.h"

namespace irl::agent::cognition {

// What the explainer reads, gathered by the agent from its tree and memories.
struct ExplanationInput {
  std::string request_text;                 // "give wrench" as heard; "" if none
  std::string task;                         // "give"
  std::string object;                       // "wrench"
  std::vector<std::string> running_path;    // node names root -> running leaf
  std::vector<std::string> procedure;       // "pickup(wrench)", "putin(hand)"; "binpick(bin)" for the bin skill
  std::string goal;                         // "In(wrench, hand)"
  std::string person_name;                  // "Alice"
  std::string dominant_hand;                // "right"
  std::string preference_owner;             // whose grasp branch is used ("Alice"), "" if none
  std::string preference_part;              // the part named when it was shown ("head"), may be ""
  std::optional<ImpasseType> pending_question;  // the impasse awaiting an answer, if any
  std::string pending_about;
};

// "I am picking up the wrench." + "Then I will put it in your right hand."
std::string ExplainWhat(const ExplanationInput& in);
// "... because Alice asked me to give the wrench: the goal is In(wrench, hand). I take it by
// the head because Alice showed me so."
std::string ExplainWhy(const ExplanationInput& in);
// "To give the wrench I pick it up, then I put it in your hand." For the bin skill
// (task "binpick", procedure {"binpick(bin)"}): "To clear the bin I look at the bin from above, ...".
std::string ExplainHow(const ExplanationInput& in);

// The action a leaf name stands for, as a gerund phrase: "grasp" -> "picking up the wrench".
std::string Gerund(const std::vector<std::string>& running_path, const std::string& object);

}  // namespace irl::agent::cognition
