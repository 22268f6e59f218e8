// The virtual people of an interaction scenario (DESIGN.md §1 "operators.Tick"): they run
// the script (arrive and show their tag, speak requests, ask "why", leave) and answer the
// robot's questions by type, physically where a real person would:
//
//   unknown_human          -> type name and dominant hand at the keyboard
//   unknown_goal           -> say their goal phrase for the task ("the goal is {object} in hand")
//   unknown_procedure_step -> say their next step phrase ("pickup {object}", "putin hand"); the
//                             same one again if the robot asks before taking it ("OK, ...")
//   unknown_object         -> hold the index fingertip marker above the object, say "this is the {word}"
//   missing_affordance /   -> pinch the authorised part with the thumb and index markers and say
//   uncertain_prediction      "take it here by the {part}"; once the robot acknowledges, the
//                             prohibited part and "not here"; then "ok that is it"
//   unknown_word           -> the task word of their request: "a task, the goal is ..." (their
//                             goal phrase); one of its object words: point at it and say "an
//                             object, this is the {word}"; a word they did not say: "no, I said
//                             <their request>" (also to unknown_object about such a word)
//   contradiction          -> "<said>=<seen>": point at the object they mean by <said> and say
//                             "this is the <said>"
//   synonym                -> "<word>=<task>": "yes" if they teach <word> as the same as <task>,
//                             else "no"
//   unclear_speech         -> repeat what they last said (a "why" during a task included)
//   unclear_word           -> "after:<w>": say the one word that followed <w> in what they last
//                             said (the first word if <w> is empty); "confirm:<words>": "yes" if
//                             those are the words they last said, else "no"
//
// They hold their hands ready in front of them; an object released by the gripper within
// reach of a hand is taken (removed from the cell) and the hand-over is recorded. Operators
// may read ground truth (a person knows what they mean and where the object is); the
// agent never does. Oracle operators: they make no mistakes but the scripted ones (a say
// step's points_at: the first pointing of that request is at the wrong object). Randomness (speech noise,
// marker jitter) comes from seeded streams.
#pragma once

#include <cstdint>
#include <optional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "operators/interaction_spec.h"
#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::operators {

// A hand-over the crew observed: the robot released `object_id` and a person took it.
struct Handover {
  double time_s = 0.0;
  std::string operator_id;      // who took it (the person in front of the robot)
  std::string object_id;
  std::string hand;             // "left" | "right": the hand nearer to the released object
  std::string intended_hand;    // the person's dominant hand
  double error_m = 0.0;         // |TCP - hand-over point of the intended hand| at release
  double other_hand_error_m = 0.0;
};

// A request an operator made (a "say" step that the robot should carry out).
struct RequestRecord {
  std::string operator_id;
  std::string text;
  double said_s = 0.0;
  bool finished = false;        // the robot said it was done (achieved or not)
  std::string robot_outcome;    // the robot's "done" text
  double finished_s = 0.0;
  std::string label;            // the script step's case label ("" if none)
  std::string task;             // the task word the person means (ScriptStep::task)
  bool hands_over = false;      // they taught it with a goal "... in hand" (give, deliver, ...)
  std::vector<std::string> objects;  // the object words they mean (ScriptStep::objects)
};

// A scripted mistake (ScriptStep::wrong_part, wrong_word, kStop) as the person made it
// (operators/scripted_mistakes.cc), for the testbench's grading of its repair.
struct MistakeRecord {
  std::string kind;          // "wrong_part" | "wrong_word" | "stop" | "you_are_wrong"
  std::size_t step = 0;      // its script step
  std::string operator_id;
  std::string object;        // wrong_part, wrong_word: the object word meant
  std::string detail;        // wrong_part: the part shown; wrong_word: the word used
  double made_s = -1.0;      // when they made it (-1: the occasion never came)
  double corrected_s = -1.0; // wrong_word: when they said the correction (-1: not yet)
  int request = -1;          // stop, a you_are_wrong during a grasp: the index of the request it
                             // interrupted (requests())
  bool during_grasp = false; // you_are_wrong: said while the arm executed the grasp
};

// A lesson about a task a person gave the robot (their goal phrase, a step, a synonym answer),
// for the testbench's check that what they taught shows at the end (repair_grading.h).
struct TaskLessonRecord {
  std::string operator_id;
  std::string task;   // the task the person means (ScriptStep::task of their request)
  std::string kind;   // "goal" | "step" | "synonym"
  std::string said;   // what they said, before STT noise
  double said_s = 0.0;
};

// The wrist camera's depth noise the script has switched on (ScriptStep::kSensor).
struct SensorConditions {
  double sigma_m = 0.0;       // Gaussian depth noise, standard deviation (m)
  double edge_dropout = 0.0;  // probability an edge pixel returns no depth
  double speckle = 0.0;       // probability a pixel returns a wrong depth
  bool Clean() const { return sigma_m == 0.0 && edge_dropout == 0.0 && speckle == 0.0; }
};

class OperatorCrew {
 public:
  OperatorCrew(InteractionSpec spec, std::uint64_t seed);

  // Before the first tick: the stock objects go to the shelf behind the people (then the
  // caller runs mj_forward / RefreshKinematics).
  void Setup(const sim::World& world, sim::SimState& state);

  // Called once per control tick after the agent, with what the robot said; moves props and
  // returns what the agent hears next tick.
  io::Heard Tick(double now_s, const sim::World& world, sim::SimState& state,
                 const std::vector<io::Speech>& robot_speech);

  // The operator in front of the robot ("" if nobody).
  const std::string& current() const { return current_; }
  const OperatorSpec* Find(const std::string& id) const;
  const std::vector<Handover>& handovers() const { return handovers_; }
  const std::vector<RequestRecord>& requests() const { return requests_; }
  const std::vector<MistakeRecord>& mistakes() const { return mistakes_; }
  const std::vector<TaskLessonRecord>& task_lessons() const { return task_lessons_; }
  bool script_done() const { return step_ >= spec_.script.size() && !step_active_; }
  // What the operators said (as spoken, before STT noise) with the times: the transcript
  // side that the agent does not hear exactly.
  const std::vector<io::Speech>& spoken() const { return spoken_; }
  const SensorConditions& sensor() const { return sensor_; }

 private:
  // A timed physical or spoken act of the person in front (answers, demonstrations).
  struct Act {
    double at_s = 0.0;
    enum class Kind { kSay, kType, kPlaceMarkers, kParkMarkers, kShowTag, kParkTag } kind = Kind::kSay;
    std::string text;           // kSay; kType: field=value
    Eigen::Vector3d thumb_W{0, 0, 0}, index_W{0, 0, 0};
    bool thumb_visible = true;  // kPlaceMarkers: the thumb is parked (pointing)
    bool remember = true;       // kSay: what a request to repeat repeats (not a one-word reply)
  };

  // One area of a demonstration: where the fingertips go and what the person says there.
  struct DemoStage {
    Eigen::Vector3d thumb_W{0, 0, 0}, index_W{0, 0, 0};
    bool thumb_visible = true;
    std::string phrase;
    bool retract = false;  // a scripted wrong area: once acknowledged, "no, not there"
  };
  void StartDemoStage(double at_s);
  // Index fingertip above object `obj` (thumb parked), then `phrase`, from `at_s`.
  void PointAt(const sim::World& world, const sim::SimState& state, int obj, const std::string& phrase, double at_s);
  // A lesson about the current request's task, said at at_s (task_lessons()).
  void RecordTaskLesson(const std::string& asked_about, const std::string& kind, const std::string& said, double at_s);
  void OnDemoFeedback(const io::Speech& s, double now_s);
  void Advance(double now_s);  // the active step completed
  void StartStep(double now_s, const sim::World& world, sim::SimState& state);
  void OnRobotSpeech(const io::Speech& s, double now_s, const sim::World& world, const sim::SimState& state);
  void Answer(const io::Speech& q, double now_s, const sim::World& world, const sim::SimState& state);
  void Say(const std::string& text, double at_s, bool remember = true);  // scheduled
  // Says it now (through the STT noise); `remember`: what a request to repeat repeats.
  void Speak(const std::string& text, double now_s, bool remember);
  io::Speech Noisy(const std::string& text, double now_s);
  void ShowTag(const sim::World& world, sim::SimState& state, bool show);
  void HandsReady(const sim::World& world, sim::SimState& state);
  void WatchHandover(double now_s, const sim::World& world, sim::SimState& state);
  int ObjectIndexForWord(const sim::World& world, const std::string& word) const;
  std::string ModelOf(const sim::World& world, int object) const;
  // Thumb and index positions (W) pinching `part` of object `object` across its narrowest side.
  bool PinchPoints(const sim::World& world, const sim::SimState& state, int object, const std::string& part,
                   Eigen::Vector3d* thumb_W, Eigen::Vector3d* index_W);
  Eigen::Vector3d Jitter(double sigma_m);
  std::string Fill(const std::string& phrase) const;  // {object} -> the current request's object word
  // Scripted mistakes (operators/scripted_mistakes.cc).
  void StartRequestMistakes(const ScriptStep& s, double now_s);
  void SayCorrection(const ScriptStep& s, double now_s);
  // A concurrent stop step: "stop" once the arm moves; true once said.
  bool TickStop(double now_s, const sim::World& world, const sim::SimState& state);
  // A concurrent you_are_wrong step (script step k): "you are wrong" once the gripper reaches for
  // the object of the request (ground truth); true once said.
  bool TickWrongDuringGrasp(std::size_t k, double now_s, const sim::World& world, const sim::SimState& state);
  void AnswerRepair(const io::Speech& q, double now_s, const sim::World& world, const sim::SimState& state);
  // The object the person means by `word` in the current request (a wrong_word mistake: the
  // object they call so), or -1.
  int MeantObject(const sim::World& world, const std::string& word) const;
  // The first stage of a grasp demonstration: the scripted wrong part, once, if any.
  bool WrongPartStage(const sim::World& world, const sim::SimState& state, int obj, double at_s);

  InteractionSpec spec_;
  std::uint64_t seed_;
  std::mt19937_64 speech_rng_;
  std::mt19937_64 motion_rng_;
  std::size_t step_ = 0;         // next script step
  bool step_active_ = false;     // the step started and has not completed
  double step_started_s_ = 0.0;
  double step_completed_s_ = 0.0;
  std::string current_;          // operator in front
  bool tag_shown_ = false;
  std::vector<Act> acts_;        // scheduled, in time order
  std::vector<io::Speech> out_speech_;
  std::vector<io::KeyboardEntry> out_keys_;
  std::string last_said_;        // for repeats
  std::string request_object_word_;  // the object of the current request ("screwdriver")
  std::string request_text_;         // the current request as said, its task and object words
  std::string request_task_;         // (ScriptStep::task, objects: what the person means)
  std::vector<std::string> request_objects_;
  std::string request_points_at_;    // ScriptStep::points_at, until the mistake is made
  std::map<std::string, std::size_t> steps_told_;  // per operator:task, steps the robot took ("OK, ...")
  std::string step_unacknowledged_;                // operator:task whose last told step awaits "OK, ..."
  std::vector<Handover> handovers_;
  std::vector<RequestRecord> requests_;
  std::vector<io::Speech> spoken_;
  std::vector<int> pad_contact_;  // per object: touched by a pad at the previous tick
  std::vector<bool> taken_;       // per object: a person took it
  int taken_count_ = 0;
  SensorConditions sensor_;
  void ToShelf(const sim::World& world, sim::SimState& state, std::size_t object);
  void EnsureObjectState(const sim::World& world);
  std::set<std::size_t> concurrent_said_;  // concurrent steps already spoken
  std::optional<double> held_rest_z_;      // a lifted object's "you are wrong": its rest height, W z (m)
  std::vector<DemoStage> demo_;            // the demonstration under way (empty: none)
  std::size_t demo_stage_ = 0;
  std::string demo_final_phrase_;          // said once every area was acknowledged
  std::vector<MistakeRecord> mistakes_;
  std::vector<TaskLessonRecord> task_lessons_;
  std::string request_wrong_part_;         // ScriptStep::wrong_part, until the mistake is made
  std::string request_wrong_word_;         // ScriptStep::wrong_word for this request
  std::size_t request_wrong_part_mistake_ = 0;  // its index in mistakes_
};

}  // namespace irl::operators
