// The people of an interaction scenario and their script (DESIGN.md §5), as plain data read
// from the scenario file (runner/input/interaction_reader.cc).
//
// Each operator has an identity (ArUco tag, name, dominant hand), preferences per object
// model (authorised and prohibited parts: where they want it taken), what they teach when
// asked (the goal and the steps of a task, as phrases with {object}), and their speech as
// the robot's STT hears it (seeded word substitutions and drops, a confidence range).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace irl::operators {

struct SpeechNoise {
  double substitution_prob = 0.0;  // per word: replaced by a word outside the vocabulary
  double drop_prob = 0.0;          // per word: lost
  double confidence_min = 0.9;     // STT confidence, uniform in [min, max]
  double confidence_max = 1.0;
};

struct ObjectPreference {
  std::vector<std::string> authorised;  // parts where they want it taken
  std::vector<std::string> prohibited;  // parts no finger may touch
};

// The skills the robot has before anyone teaches it (thesis table 6.2).
inline const std::vector<std::string>& PriorSkills() {
  static const std::vector<std::string> skills = {"pickup", "putin"};
  return skills;
}

struct TaskTeaching {
  std::string goal;                // "the goal is {object} in hand"
  std::vector<std::string> steps;  // "pickup {object}", "putin hand": a task word, then its arguments
  // Or: another word for a task of the same person's teaching ("deliver" -> "give"): its goal
  // and steps are that task's, and asked "Is deliver the same as give?" they say yes.
  std::string same_as;
};

// The task word of a taught step: its first word ("pickup {object}" -> "pickup").
inline std::string StepTask(const std::string& step) { return step.substr(0, step.find(' ')); }

struct OperatorSpec;

// The teaching of `task` by `op` with a same_as followed ("deliver" -> give's teaching), or
// nullptr if they teach no such task.
const TaskTeaching* ResolvedTeaching(const OperatorSpec& op, const std::string& task);

struct OperatorSpec {
  std::string id;            // "h1"
  int tag_id = 0;            // ArUco DICT_4X4_50 id
  std::string name;          // "Alice" (typed when asked)
  std::string dominant_hand; // "left" | "right"
  std::map<std::string, ObjectPreference> preferences;  // by object model
  std::map<std::string, TaskTeaching> teaching;         // by task word
  SpeechNoise speech;
  double reaction_s = 1.0;   // delay before answering, simulated s
};

// A pose on the table: O in the workspace frame K (m, deg).
struct TablePose {
  double x = 0.0, y = 0.0, yaw_deg = 0.0;
};

struct ScriptStep {
  // kReturn: the person puts an object they took back on the table, where it first was or at
  //   `pose`.
  // kPlace: the person puts object `object_id` (taken, or from the stock behind them) at `pose`.
  // kStow: the person takes object `object_id` off the table (wherever it lies) to the shelf
  //   behind them, out of the robot's view (nothing happens if it is already there).
  // kSensor: the cell's sensing conditions change (scripted, not a person's act): the wrist
  //   camera's depth gets noise from now on (all 0 = clean again), the testbench's depth model
  //   of runner/protocols/protocol_depth_noise.h.
  // kStop: a scripted mistake of the robot's to stop (operators/scripted_mistakes.h): the person
  //   says "stop" once the arm moves (a joint faster than `stop_at_rad_s`), at least `delay_s`
  //   after the previous step started.
  enum class Kind { kArrive, kSay, kLeave, kReturn, kPlace, kSensor, kStop, kStow };
  std::string operator_id;
  Kind kind = Kind::kSay;
  std::string text;          // kSay: the words; kReturn: the object's word
  double delay_s = 1.0;      // after the previous step completed (or started, if concurrent)
  bool concurrent = false;   // start after the previous step *started* (e.g. "why" during a task);
                             // consecutive concurrent steps each delay_s after the active one started
  std::string object_id;     // kPlace, kStow
  std::optional<TablePose> pose;  // kReturn (optional), kPlace
  double depth_sigma_m = 0.0;       // kSensor: Gaussian depth noise, standard deviation (m)
  double depth_edge_dropout = 0.0;  // kSensor: probability an edge pixel returns no depth
  double depth_speckle = 0.0;       // kSensor: probability any pixel returns a wrong depth
  std::string label;         // kSay: the case this request stands for in reports ("variant", ...)
  // kSay: what the person means, as data of the scenario (runner/input/interaction_reader.cc),
  // never as the robot's parser understands the words: a question for an explanation ("why",
  // "what ...", "how ..."), or a request of `task` (a task word) on `objects` (object words).
  bool asks_explanation = false;
  std::string task;
  std::vector<std::string> objects;
  // kSay, a scripted mistake: asked to point at an object of this request, the person points
  // the first time at the object with this word while naming the one asked about (speech and
  // gesture disagree); "" = no mistake.
  std::string points_at;
  // kSay, the person's scripted errors and repairs (operators/scripted_mistakes.h); "" = none.
  //   wrong_part: asked to demonstrate the grasp of this request's object, they first show this
  //     part ("take it here by the <part>"), then say "no, not there" and show it right.
  //   wrong_word: they call the object they mean (objects[0]) by this word, in the request and
  //     when they point at it ("this is the <wrong_word>").
  //   corrects: this step is not a request but the repair of an earlier wrong_word mistake with
  //     this word ("that is not the wrench, it is the screwdriver").
  std::string wrong_part;
  std::string wrong_word;
  std::string corrects;
  std::string corrected_to;  // corrects: the object word they meant then
  //   you_are_wrong: this step is not a request: "you are wrong" about the robot's last lesson (a
  //     grasp preference or an object word), said although it was right (the person's error);
  //     they teach it again when asked.
  bool you_are_wrong = false;
  //   once_lifted_m (a concurrent you_are_wrong, > 0): said once a finger pad touches the object
  //     and it is this much higher than where it rested (m), rather than as the gripper reaches
  //     for it (0): the fingers closed on it, and it is lifted (the grasp's own lift is 0.05 m)
  //     or carried away.
  double once_lifted_m = 0.0;
  double stop_at_rad_s = 0.1;  // kStop: the joint speed at which the person sees the arm move, rad/s
};

// A person the agent knows before the episode (table 6.2: "H1 is known and right-handed").
struct KnownHuman {
  int tag_id = 0;
  std::string name;
  std::string dominant_hand;
};

inline const TaskTeaching* ResolvedTeaching(const OperatorSpec& op, const std::string& task) {
  const auto it = op.teaching.find(task);
  if (it == op.teaching.end()) return nullptr;
  if (it->second.same_as.empty()) return &it->second;
  const auto target = op.teaching.find(it->second.same_as);
  return target == op.teaching.end() || !target->second.same_as.empty() ? nullptr : &target->second;
}

struct InteractionSpec {
  std::vector<OperatorSpec> operators;
  std::vector<ScriptStep> script;
  std::vector<KnownHuman> known_humans;
  std::map<std::string, std::string> object_words;  // object id -> the word people use for it
  // Objects that start off the table, on the shelf behind the people, until a kPlace step puts
  // them down (e.g. a similar, unreferenced variant called by the same word as another).
  std::vector<std::string> stock;
  // The agent's configuration of the scenario ("agent" key): how grasp preferences are
  // learned, "cnn" (default) or "demonstrated_point" (stand-in, see agent/memory/perceptual_memory.h).
  std::string agent_affordance = "cnn";
  // The bin cell: the robot has the bin-picking skill binpick as prior knowledge (its module is
  // installed with the bin, docs/bin_picking.md), and a script may request it.
  bool bin_module = false;
};

}  // namespace irl::operators
