// The oracle minimum of questions (DESIGN.md §6): how many questions the scenario's
// unknowns strictly require, computed from the scenario and the robot's initial knowledge
// according to the testbench (runner/input/script_knowledge.h), never from the run nor from the
// agent's memories or parser. One question per unknown item, in script order:
//   a person who arrives and is not in the database             1 (name and hand, one form)
//   a requested task word that is not known                     1 (unknown_word: what it is; the
//                                                                  answer gives its goal)
//     taught with the goal phrase of a known task               + 1 (synonym: "the same as ...?")
//     unless it is that task (teaching same_as)                 + 1 per step of its procedure
//     not taught by the person who asks                         + 1 (unknown_goal: "a task" alone)
//   an object word not known                                    1 (pointing)
//     the first of a request whose person points at another     + 1 (contradiction: "which one
//     object (points_at) already known by its word                   do you mean?")
//   a (person, object) pair whose grasp must be shown          1 (one demonstration session)
//     shown first on a wrong part (mistake wrong_part)          + 1 (repair: "show me again")
//   a "stop" step                                               1 (repair: "Shall I continue?")
//   a request with the mistake wrong_word W                     its object counted as the word W;
//   a correction of W (corrects)                                0; W unknown again, what was
//                                                                  taught under W is the meant word's
//   "you are wrong" (you_are_wrong)                             0; the script's last lesson (a
//                                                                  grasp or an object word) is
//                                                                  unknown again
// A task needs a grasp of its object if it is pickup or its procedure has a pickup step.
// What a request means (task word, object words) is data of its script step
// (operators::ScriptStep); explanation requests ("why") and repetitions caused by speech noise
// are not counted.
#pragma once

#include <map>
#include <set>
#include <string>

#include "operators/interaction_spec.h"
#include "runner/input/script_knowledge.h"

namespace irl::runner {

struct OracleCount {
  int total = 0;
  std::map<std::string, int> by_type;  // impasse type -> count
  ScriptKnowledge taught;              // the initial knowledge and all the script taught
};

OracleCount OracleMinimumQuestions(const operators::InteractionSpec& spec, const ScriptKnowledge& initial);

}  // namespace irl::runner
