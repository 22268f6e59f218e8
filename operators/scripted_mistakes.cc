// OperatorCrew: the scripted errors of the people and their repairs (interaction_spec.h,
// ScriptStep::wrong_part, wrong_word, corrects and kStop; docs/scenarios.md "Mistakes and
// repair"). A person errs at most once per mistake step and repairs by what they mean:
//
//   wrong_part  asked to demonstrate the grasp of the request's object, they first pinch the
//               wrong part ("take it here by the <part>"); once the robot acknowledges it
//               ("I see, here."), they say "no, not there". Asked again (a "repair" question
//               about "missing_affordance:<object>"), they demonstrate as they always do.
//   wrong_word  they call the object they mean (objects[0]) by another object's word: in the
//               request, when they point at it ("this is the <wrong word>") and when they show
//               its grasp. A later step `corrects` says "that is not the <wrong word>, ...".
//   you_are_wrong  they say "you are wrong" about the robot's last lesson although it was right;
//               they teach it again when asked (as any question). As a concurrent step of a
//               request, they say it during the grasp: at the first tick, at least delay_s after
//               the request started, at which the TCP is within kReachingM of the object meant
//               (ground truth), about the lesson that grasp follows; asked to show the grasp
//               again (a "repair" question about "missing_affordance:<object>"), they do.
//               With once_lifted_m, they wait instead until a pad touches the object and it is
//               that much above where it rested (ground truth): the fingers closed on it.
//   stop        they say "stop" at the first tick, at least delay_s after the request started,
//               at which the arm moves (a joint faster than stop_at_rad_s, 0.1 rad/s unless the
//               script says otherwise, ground truth); asked
//               "Shall I continue?" (a "repair" question about "stop") they say "yes".
#include "operators/operator_crew.h"

#include <algorithm>
#include <cmath>

#include "sim/state_edit.h"
#include "sim/world.h"

namespace irl::operators {
namespace {

constexpr double kReachingM = 0.16;  // the TCP this near the object's origin: the gripper reaches for it, m

}  // namespace

void OperatorCrew::StartRequestMistakes(const ScriptStep& s, double now_s) {
  request_wrong_part_.clear();
  request_wrong_word_ = s.wrong_word;
  if (s.wrong_part.empty() && s.wrong_word.empty()) return;
  MistakeRecord m;
  m.kind = s.wrong_part.empty() ? "wrong_word" : "wrong_part";
  m.step = step_;
  m.operator_id = s.operator_id;
  m.object = s.objects.empty() ? "" : s.objects[0];
  m.detail = s.wrong_part.empty() ? s.wrong_word : s.wrong_part;
  if (!s.wrong_word.empty()) m.made_s = now_s;  // the request itself uses the wrong word
  mistakes_.push_back(m);
  if (!s.wrong_part.empty()) {
    request_wrong_part_ = s.wrong_part;
    request_wrong_part_mistake_ = mistakes_.size() - 1;
  }
}

void OperatorCrew::SayCorrection(const ScriptStep& s, double now_s) {
  if (s.you_are_wrong) {  // about the lesson of their last request
    MistakeRecord m;
    m.kind = "you_are_wrong";
    m.step = step_;
    m.operator_id = s.operator_id;
    m.made_s = now_s;
    for (auto it = requests_.rbegin(); it != requests_.rend(); ++it) {
      if (it->operator_id == s.operator_id && !it->objects.empty()) {
        m.object = it->objects[0];
        break;
      }
    }
    mistakes_.push_back(m);
    return;
  }
  for (MistakeRecord& m : mistakes_) {
    if (m.kind == "wrong_word" && m.operator_id == s.operator_id && m.detail == s.corrects && m.corrected_s < 0) {
      m.corrected_s = now_s;
    }
  }
}

bool OperatorCrew::TickStop(double now_s, const sim::World& world, const sim::SimState& state) {
  const io::JointState j = sim::ReadJoints(world, state);
  double fastest = 0.0;
  for (double v : j.velocity) fastest = std::max(fastest, std::abs(v));
  const ScriptStep& s = spec_.script[step_ + 1];
  if (fastest < s.stop_at_rad_s) return false;
  MistakeRecord m;
  m.kind = "stop";
  m.step = step_ + 1;
  m.operator_id = s.operator_id;
  m.made_s = now_s;
  m.request = static_cast<int>(requests_.size()) - 1;
  mistakes_.push_back(m);
  Speak("stop", now_s, false);
  return true;
}

bool OperatorCrew::TickWrongDuringGrasp(std::size_t k, double now_s, const sim::World& world,
                                        const sim::SimState& state) {
  if (requests_.empty() || requests_.back().objects.empty()) return false;
  const int obj = ObjectIndexForWord(world, requests_.back().objects[0]);
  if (obj < 0) return false;
  const sim::FreePose o = sim::ObjectPose(world, state, obj);
  const double* tcp_W = state.data()->site_xpos + 3 * world.tcp_site();
  const double d = std::sqrt((tcp_W[0] - o[0]) * (tcp_W[0] - o[0]) + (tcp_W[1] - o[1]) * (tcp_W[1] - o[1]) +
                             (tcp_W[2] - o[2]) * (tcp_W[2] - o[2]));
  const ScriptStep& s = spec_.script[k];
  if (s.once_lifted_m > 0.0) {
    const bool touched = static_cast<std::size_t>(obj) < pad_contact_.size() && pad_contact_[obj];
    if (!touched) held_rest_z_ = o[2];  // not yet touched: where it rests
    if (!touched || !held_rest_z_ || o[2] < *held_rest_z_ + s.once_lifted_m) return false;
  } else if (d > kReachingM) {
    return false;
  }
  MistakeRecord m;
  m.kind = "you_are_wrong";
  m.step = k;
  m.operator_id = s.operator_id;
  m.object = requests_.back().objects[0];
  m.made_s = now_s;
  m.request = static_cast<int>(requests_.size()) - 1;
  m.during_grasp = true;
  mistakes_.push_back(m);
  Speak(s.text, now_s, false);
  return true;
}

void OperatorCrew::AnswerRepair(const io::Speech& q, double now_s, const sim::World& world,
                                const sim::SimState& state) {
  const OperatorSpec* op = Find(current_);
  if (!op) return;
  if (q.about == "stop") {  // "Shall I continue?"
    Say("yes", now_s + op->reaction_s, false);
    return;
  }
  // "<question type>:<about>": the question asked again after a repair.
  const std::size_t colon = q.about.find(':');
  if (colon == std::string::npos) return;
  io::Speech again = q;
  again.question = q.about.substr(0, colon);
  again.about = q.about.substr(colon + 1);
  if (again.question == "repair") return;
  Answer(again, now_s, world, state);
}

int OperatorCrew::MeantObject(const sim::World& world, const std::string& word) const {
  if (!request_wrong_word_.empty() && word == request_wrong_word_ && !request_objects_.empty()) {
    return ObjectIndexForWord(world, request_objects_[0]);
  }
  return ObjectIndexForWord(world, word);
}

bool OperatorCrew::WrongPartStage(const sim::World& world, const sim::SimState& state, int obj, double at_s) {
  if (request_wrong_part_.empty()) return false;
  DemoStage st;
  PinchPoints(world, state, obj, request_wrong_part_, &st.thumb_W, &st.index_W);
  st.phrase = "take it here by the " + request_wrong_part_;
  st.retract = true;
  demo_ = {st};
  demo_final_phrase_.clear();
  demo_stage_ = 0;
  mistakes_[request_wrong_part_mistake_].made_s = at_s;
  request_wrong_part_.clear();
  return true;
}

}  // namespace irl::operators
