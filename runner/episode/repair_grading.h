// The grading of the people's scripted mistakes and their repair (docs/scenarios.md, "Mistakes
// and repair"), from the script, the world and the robot's externally visible behaviour only:
// the arm's joint speeds (ground truth), the grasps as the grasp watch scored them, the objects
// handed over. Never from the agent's parser, memories or trace.
//
//   mistakes_injected       script steps with a mistake (wrong_part, wrong_word), stop and
//                           you_are_wrong steps
//   mistakes_repaired       per mistake the person made:
//     stop                  the arm at rest (every joint slower than kHaltedRadS) within
//                           kMaxHaltS of the spoken "stop", and the request it interrupted
//                           achieved in the end
//     wrong_part            at least one grasp of that object for that person after the mistake,
//                           and every one in the authorised area, none touching the wrong part
//     you_are_wrong         (said of the lesson of their last request although it was right) the
//                           same, for that request's object: taught again and grasped right; said
//                           during the grasp of a request, also the arm at rest within kMaxHaltS
//                           of the words and that request achieved in the end
//     wrong_word            corrected, and at least one later request of that person naming
//                           the object meant or the wrong word, each handed the object they mean
//   wrong_knowledge_at_end  per mistake the person made, its wrong lesson still shows at the end:
//                           wrong_part (you_are_wrong), the last such grasp touched the wrong
//                           part or is not in the authorised area; wrong_word, the last such request was handed
//                           another object. With no such grasp or request the lesson is
//                           unverified and counts as wrong (a scenario asks again to show it).
//                           Also per task a person taught (their goal phrase, a step or a
//                           synonym answer: operators::TaskLessonRecord, ground truth of what
//                           they meant), its lesson shows at the end in the last request of that
//                           task (the task the person meant): achieved, i.e. for a goal "... in
//                           hand" the object meant handed to them. Not achieved (a goal or step
//                           learned wrong, as a misheard "In(french, hand)"), or never finished,
//                           it counts as wrong knowledge.
//   stop_halt_max_s         the longest time from a spoken "stop" to the arm at rest (null
//                           without a stop; a stop never followed by rest: the episode's end)
#pragma once

#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "operators/operator_crew.h"
#include "sim/io/types.h"

namespace irl::runner {

inline constexpr double kHaltedRadS = 0.02;  // every joint slower than this: the arm is at rest, rad/s
inline constexpr double kMaxHaltS = 0.1;     // "stop" halts the arm within this, simulated s

struct RepairGrades {
  int injected = 0;
  int repaired = 0;
  int wrong_knowledge = 0;
  std::optional<double> stop_halt_max_s;
  nlohmann::json mistakes = nlohmann::json::array();  // one entry per mistake the script holds
  nlohmann::json task_lessons = nlohmann::json::array();  // one entry per task a person taught
};

// The task lessons' part of wrong_knowledge_at_end: per task taught (lessons, in their order),
// its last request (requests: crew order; graded: result.json's "requests", same order).
// Adds one entry per task to g->task_lessons and its wrong ones to g->wrong_knowledge.
void GradeTaskLessons(const std::vector<operators::TaskLessonRecord>& lessons,
                      const std::vector<operators::RequestRecord>& requests, const nlohmann::json& graded,
                      RepairGrades* g);

class RepairGrader {
 public:
  // Once per control tick, before the people act: the arm's joint speeds now (rad/s).
  void Observe(double now_s, const io::JointVector& velocity, const std::vector<operators::MistakeRecord>& mistakes);
  // grasps, requests: result.json's graded "grasps" and "requests" (in crew.requests() order).
  RepairGrades Grade(const operators::InteractionSpec& spec, const operators::OperatorCrew& crew,
                     const nlohmann::json& grasps, const nlohmann::json& requests, double end_s) const;

 private:
  std::map<std::size_t, double> halt_s_;  // per index of crew.mistakes() (stops): spoken -> at rest, s
};

}  // namespace irl::runner
