#include "agent/cognition/explainer.h"

namespace irl::agent::cognition {
namespace {

bool Contains(const std::vector<std::string>& path, const std::string& prefix) {
  for (const auto& n : path) {
    if (n.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

std::string Step(const std::string& step, const std::string& hand) {
  if (step.rfind("pickup(", 0) == 0) return "pick up the " + step.substr(7, step.size() - 8);
  if (step.rfind("putin(hand", 0) == 0) return "put it in " + hand;
  if (step.rfind("putin(", 0) == 0) return "put it in the " + step.substr(6, step.size() - 7);
  if (step.rfind("binpick(", 0) == 0) {
    return "look at the " + step.substr(8, step.size() - 9) +
           " from above, push or grasp where my learned Q-network values a move most, put each part I pick up "
           "in the drop zone and look again, until I see the " + step.substr(8, step.size() - 9) + " empty";
  }
  return step;
}

std::string Hand(const ExplanationInput& in) {
  return in.dominant_hand.empty() ? std::string("your hand") : "your " + in.dominant_hand + " hand";
}

std::string Waiting(ImpasseType q, const std::string& about) {
  switch (q) {
    case ImpasseType::kUnknownHuman: return "I am waiting for your name and dominant hand.";
    case ImpasseType::kUnknownGoal: return "I am waiting for you to tell me the goal of " + about + ".";
    case ImpasseType::kUnknownObject: return "I am waiting for you to point at the " + about + ".";
    case ImpasseType::kUnknownProcedureStep: return "I am waiting for the next step of " + about + ".";
    case ImpasseType::kMissingAffordance: return "I am waiting for you to show me where to take the " + about + ".";
    case ImpasseType::kUncertainPrediction:
      return "I am not sure where to take the " + about + ": I am waiting for you to show me.";
    case ImpasseType::kUnknownWord:
      return "I am waiting for you to tell me whether " + about + " is a task or an object.";
    case ImpasseType::kSynonym: {
      const std::size_t eq = about.find('=');
      return "I am waiting for you to tell me whether " + about.substr(0, eq) + " is the same as " +
             (eq == std::string::npos ? std::string("what I know") : about.substr(eq + 1)) + ".";
    }
    case ImpasseType::kContradiction: {
      const std::size_t eq = about.find('=');
      return "I am waiting for you to point at the " + about.substr(0, eq) + " you mean.";
    }
    case ImpasseType::kRepair:
      return about == "stop" ? "I stopped: I am waiting for you to tell me whether to continue."
                             : "I am waiting for you to show me again.";
    case ImpasseType::kUnclearSpeech:
    case ImpasseType::kUnclearWord: break;
  }
  return "I am waiting for your answer.";
}

}  // namespace

std::string Gerund(const std::vector<std::string>& path, const std::string& object) {
  if (path.empty()) return "";
  const std::string& leaf = path.back();
  if (leaf == "grasp") return "picking up the " + object;
  if (leaf == "move_to") return "bringing the " + object + " to your hand";
  if (leaf == "release") return "handing the " + object + " over";
  if (leaf == "retreat") return "moving back to look at the table";
  if (leaf == "clear_bin") return "clearing the " + object;
  return "";
}

std::string ExplainWhat(const ExplanationInput& in) {
  if (in.pending_question) return Waiting(*in.pending_question, in.pending_about);
  if (in.request_text.empty()) return "I am waiting for a request.";
  std::string g = Gerund(in.running_path, in.object);
  std::string s = g.empty() ? "I am working on \"" + in.request_text + "\"." : "I am " + g + ".";
  // What comes next in the procedure.
  if (Contains(in.running_path, "pickup(") && in.procedure.size() > 1) {
    for (std::size_t i = 0; i + 1 < in.procedure.size(); ++i) {
      if (in.procedure[i].rfind("pickup(", 0) == 0) {
        s += " Then I will " + Step(in.procedure[i + 1], Hand(in)) + ".";
        break;
      }
    }
  }
  return s;
}

std::string ExplainWhy(const ExplanationInput& in) {
  if (in.pending_question) return Waiting(*in.pending_question, in.pending_about) + " I need it to go on.";
  if (in.request_text.empty()) return "Nobody has asked me anything yet.";
  std::string who = in.person_name.empty() ? std::string("you") : in.person_name;
  const std::string g = Gerund(in.running_path, in.object);
  std::string s = (g.empty() ? "I am working on \"" + in.request_text + "\"" : "I am " + g) + " because " + who +
                  " asked me to " + in.request_text;
  if (!in.goal.empty()) s += ": the goal is " + in.goal;
  s += ".";
  if (Contains(in.running_path, "pickup(") && !in.preference_owner.empty()) {
    s += " I take it";
    if (!in.preference_part.empty()) s += " by the " + in.preference_part;
    s += " because " + in.preference_owner + " showed me so";
    s += ", then I will put it in " + (in.person_name.empty() ? std::string("the") : in.person_name + "'s") +
         " " + (in.dominant_hand.empty() ? std::string("") : in.dominant_hand + " ") + "hand.";
  }
  return s;
}

std::string ExplainHow(const ExplanationInput& in) {
  if (in.task.empty()) return "I have no task now.";
  if (in.procedure.empty()) return "I do not know yet how to " + in.task + ".";
  const std::string task = in.task == "binpick" ? std::string("clear") : in.task;
  std::string s = "To " + task + (in.object.empty() ? "" : " the " + in.object) + " I ";
  for (std::size_t i = 0; i < in.procedure.size(); ++i) {
    if (i) s += i + 1 == in.procedure.size() ? ", then I " : ", ";
    s += Step(in.procedure[i], Hand(in));
  }
  return s + ".";
}

}  // namespace irl::agent::cognition
