// IrlAgent's repair of mistakes (docs/dialogue.md "Mistakes and repair"): what the person says
// to take something back, heard before any other reading of the utterance.
//
//   "stop" (or "halt")     at any time during a request: the motor program ends at once (the
//                          measured joints become the held target), the tree is halted (the
//                          action under way is not done), and the agent asks "I stopped. Shall
//                          I continue?" (repair, about "stop"). "yes": the request's tree is
//                          built again and runs from its root, so the halted action starts
//                          anew (a grasp from the observation pose, a move to the hand from
//                          where the arm stands). "no": the request ends unachieved.
//   "no, not there"        during a grasp demonstration: the last area shown is discarded and
//                          the agent asks for the demonstration again (repair, about
//                          "missing_affordance:<object>"); the areas shown before it are kept.
//                          "there" points back at the area already acknowledged, where "not
//                          here" shows a prohibited area with the fingers.
//   "that is not the W, it is the V" (or "that is not the W"), with no question pending: the
//                          object word W is withdrawn from the semantic and perceptual memories;
//                          what was learned under it (the appearance of the object pointed at,
//                          the grasp preferences of it) is learned as V. No question: nothing is
//                          missing; a later request for W asks to point at it again.
//   "you are wrong" while the arm executes a grasp, or carries what it took: the motor program
//                          stops (as for "stop"), the tree is halted, the grasp preference of
//                          the person for the object of the request is withdrawn; the arm, once
//                          braked to rest, puts the object back where it took it if the fingers
//                          had closed on it (the put-back motion: over the place, down, open,
//                          up), goes back to the observation pose, and from there the agent asks
//                          for the grasp again (repair, about "missing_affordance:<object>");
//                          once shown, the tree runs from its root and grasps as shown.
//   "you are wrong" with no request under way: the last lesson (the last grasp preference
//                          learned, or the last object word) is withdrawn; the next request
//                          that needs it asks for it again, as for anything not known.
#include "agent/cognition/irl_agent.h"

#include <algorithm>

namespace irl::agent::cognition {
using nlohmann::json;

namespace {

// The words that mark each take-back, beside a word of "no" (the vocabulary's `no` entry):
// "no, not there" (kThere), "you are wrong" (kYou and kWrong), "that is not the W" (kNot and
// an object word). "stop" is the vocabulary's verb `stop`.
constexpr const char* kThere = "there";
constexpr const char* kYou = "you";
constexpr const char* kWrong = "wrong";
constexpr const char* kNot = "not";
constexpr const char* kThe = "the";

bool Has(const std::vector<std::string>& words, const char* w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

}  // namespace

bool IrlAgent::MayBeTakeBack(const std::vector<std::string>& words) const {
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::optional<language::LexicalEntry> e = parser_.lexicon().Find(words[i]);
    if (e && e->pos == language::PartOfSpeech::kVerb && e->lemma == "stop") return true;
    if (words[i] == kThere || words[i] == kWrong) return true;
    if (words[i] == kNot && i + 1 < words.size() && words[i + 1] == kThe) return true;  // "that is not the W"
  }
  return false;
}

bool IrlAgent::HearRepair(const io::Speech& s, double now, io::AgentOutput& out) {
  if (s.confidence < config_.parser.min_confidence || (repair_ && repair_->awaiting_targeted)) return false;
  const language::ParsedUtterance u = parser_.ParseOpen(s.text, s.confidence);
  const std::vector<std::string> words = language::Lexicon::Words(s.text);
  const auto said = [&](const char* w) { return Has(words, w); };
  if (u.intent == language::Intent::kCommand && u.verb == "stop") {
    Trace({{"heard", s.text}, {"repair", "stop"}});
    if (!request_ || pending_) {
      Say(pending_ ? "I am not moving: I am waiting for your answer." : "I am not doing anything.", "say", now, out);
      return true;
    }
    motor_->Stop(last_obs_);
    stopping_ = true;
    if (tree_) tree_->Halt();
    stopping_ = false;
    Trace({{"stopped", ToString(*request_)}, {"motion", last_motion_}, {"time_s", now}});
    last_motion_ = "stopped";
    scene_fresh_ = false;
    Ask(ImpasseType::kRepair, "stop", now, out);
    return true;
  }
  if (pending_ && (pending_->type == ImpasseType::kMissingAffordance ||
                   pending_->type == ImpasseType::kUncertainPrediction) &&
      u.intent == language::Intent::kNo && said(kThere)) {
    Trace({{"heard", s.text}, {"repair", "demonstration withdrawn"}});
    Pending keep = *pending_;
    if (keep.demos.empty()) {
      Say("I have not seen anything yet.", "say", now, out);
      return true;
    }
    const memory::AffordanceDemo last = keep.demos.back();
    keep.demos.pop_back();
    const bool authorised_left = std::any_of(keep.demos.begin(), keep.demos.end(),
                                             [](const memory::AffordanceDemo& d) { return d.authorised; });
    if (last.authorised && !authorised_left) keep.part_word.clear();
    Trace({{"demonstration", "withdrawn"}, {"object", keep.about}, {"authorised", last.authorised}});
    Ask(ImpasseType::kRepair, std::string(ImpasseName(keep.type)) + ":" + keep.about, now, out);
    keep.asked_s = now;
    keep.asked = 1;
    pending_ = keep;  // the demonstration goes on, without the area taken back
    return true;
  }
  const bool grasping = motor_->Busy() && last_motion_ == "grasp";
  const bool carrying = request_ && !request_->args.empty() && held_object_ == request_->args[0] &&
                        motor_->Phase() != "open_gripper";  // not yet letting go at the hand
  if (!pending_ && request_ && u.intent == language::Intent::kNo && said(kYou) && said(kWrong) &&
      (grasping || carrying) && !request_->args.empty() && regrasp_object_.empty()) {
    const std::string object = request_->args[0];  // the object of the grasp under way, or carried
    put_back_ = motor_->command().gripper_closing > 0.0;  // the fingers closing or closed on it
    Trace({{"heard", s.text}, {"repair", carrying ? "grasp rejected while carried" : "grasp under way rejected"},
           {"object", object}, {"put_back", put_back_}});
    motor_->Stop(last_obs_);
    stopping_ = true;
    if (tree_) tree_->Halt();
    stopping_ = false;
    WithdrawGrasp(last_grasp_human_, object, now);
    if (last_lesson_ && last_lesson_->human == last_grasp_human_ && last_lesson_->object == object) last_lesson_.reset();
    shown_this_request_.erase(object);
    Say(put_back_ ? "I see, I stop, put the " + object + " back and forget how you showed me to take it."
                  : "I see, I stop and forget how you showed me to take the " + object + ".",
        "say", now, out);
    last_motion_ = "stopped";
    scene_fresh_ = false;
    regrasp_object_ = object;
    RebuildTree();
    return true;
  }
  if (!pending_ && !request_ && u.intent == language::Intent::kNo && said(kYou) && said(kWrong)) {
    Trace({{"heard", s.text}, {"repair", "last lesson withdrawn"}});
    if (!last_lesson_) {
      Say("I have learned nothing I could take back.", "say", now, out);
      return true;
    }
    const Lesson l = *last_lesson_;
    last_lesson_.reset();
    if (l.human.empty()) {
      WithdrawObjectWord(l.object, "", now, out);
      return true;
    }
    WithdrawGrasp(l.human, l.object, now);
    Say("I see, I forget how you showed me to take the " + l.object + ". Please show me again when I need it.", "say",
        now, out);
    return true;
  }
  if (!pending_ && u.intent == language::Intent::kNo && said(kNot) && !u.objects.empty()) {
    const memory::Concept* c = semantic_.Ground(u.objects[0], memory::ConceptKind::kObject);
    if (!c) return false;
    const std::string wrong = c->label;  // a copy: the concept goes
    const std::string right = u.objects.size() > 1 && u.objects[1] != wrong ? u.objects[1] : "";
    Trace({{"heard", s.text}, {"repair", "object word withdrawn"}, {"word", wrong}, {"instead", right}});
    WithdrawObjectWord(wrong, right, now, out);
    return true;
  }
  return false;
}

void IrlAgent::WithdrawGrasp(const std::string& human, const std::string& object, double now) {
  perceptual_.ForgetAffordance(human, object);
  networks_.erase({human, object});
  estimators_.erase({human, object});
  part_words_.erase({human, object});
  learned_.push_back({{"kind", "withdrawn"}, {"human", human}, {"affordance", object}, {"time_s", now}});
  Trace({{"memory", "perceptual"}, {"withdraw", "affordance (" + human + ", " + object + ")"}});
}

bool IrlAgent::AskRegrasp(double now, io::AgentOutput& out) {
  if (regrasp_object_.empty()) return false;
  if (motor_->Braking()) return true;
  if (put_back_ && PutBack(now, out)) return true;
  if (last_motion_ == "stopped") {  // at rest: back to where demonstrations are watched
    motor_->MoveJoints(q_observation_, last_obs_, "to_observation");
    last_motion_ = "to_observation";
    scene_fresh_ = false;
    return true;
  }
  if (!AtObservation() || !scene_fresh_) return true;
  Pending p;
  p.type = ImpasseType::kMissingAffordance;
  p.about = regrasp_object_;
  p.asked_s = now;
  regrasp_object_.clear();
  Trace({{"impasse", ImpasseName(p.type)}, {"about", p.about}, {"repair", "grasp rejected"}});
  Ask(ImpasseType::kRepair, std::string(ImpasseName(p.type)) + ":" + p.about, now, out);
  pending_ = p;  // the demonstration of the grasp, asked as a repair
  pending_->asked_s = now;
  return true;
}

bool IrlAgent::PutBack(double now, io::AgentOutput& out) {
  if (last_motion_ == "stopped") {  // at rest, the object in the fingers
    motor_->PutBack(last_obs_);
    last_motion_ = "put_back";
    const io::Grasp& g = motor_->last_grasp();
    Trace({{"action", "put_back"}, {"object", regrasp_object_}, {"place_B", {g.x, g.y, g.z, g.theta}}});
    return true;
  }
  if (motor_->Busy()) return true;
  put_back_ = false;
  if (motor_->failed()) {  // still held: nothing more is done with it
    Trace({{"put_back", "failed"}, {"reason", motor_->failure()}});
    regrasp_object_.clear();
    FinishRequest(false, "Sorry, I cannot put the " + held_object_ + " back.", now, out);
    return true;
  }
  if (!held_object_.empty()) {
    const int e = EntityFor(memory::EntityKind::kPhysicalObject, held_object_);
    working_.Retract("In", {e, EntityFor(memory::EntityKind::kLocation, "gripper")});
    Trace({{"memory", "working"}, {"retract", "In(" + held_object_ + ", gripper)"}});
    held_object_.clear();
  }
  last_motion_ = "stopped";  // released and risen: on to the observation pose
  return false;
}

void IrlAgent::HandleRepairAnswer(const language::ParsedUtterance& u, double now, io::AgentOutput& out) {
  const Pending p = *pending_;
  if (p.about != "stop") return;  // a demonstration asked again keeps its own pending type
  if (u.intent == language::Intent::kYes) {
    pending_.reset();
    Say("OK, I continue.", "say", now, out);
    RebuildTree();  // from the root: the halted action starts anew
    return;
  }
  if (u.intent == language::Intent::kNo) {
    pending_.reset();
    FinishRequest(false, "OK, I stop " + (request_ ? ToString(*request_) : std::string("")) + ".", now, out);
    return;
  }
  Ask(p.type, p.about, now, out);
}

void IrlAgent::WithdrawObjectWord(const std::string& wrong, const std::string& right, double now,
                                  io::AgentOutput& out) {
  const knowledge::ObjectAppearance* seen = perceptual_.Appearance(wrong);
  const std::optional<knowledge::ObjectAppearance> appearance =
      seen ? std::optional<knowledge::ObjectAppearance>(*seen) : std::nullopt;
  std::vector<std::pair<std::string, memory::AffordanceModel>> grasps;
  for (const auto& [key, m] : perceptual_.affordances()) {
    if (key.second == wrong) grasps.push_back({key.first, m});
  }
  std::vector<std::pair<std::string, std::string>> uses;  // (person, whose model they use)
  for (const auto& [key, owner] : perceptual_.shares()) {
    if (key.second == wrong) uses.push_back({key.first, owner});
  }
  perceptual_.ForgetObject(wrong);
  semantic_.RemoveConcept(memory::ConceptKind::kObject, wrong);
  for (auto it = networks_.begin(); it != networks_.end();) it = it->first.second == wrong ? networks_.erase(it) : std::next(it);
  for (auto it = estimators_.begin(); it != estimators_.end();) it = it->first.second == wrong ? estimators_.erase(it) : std::next(it);
  learned_.push_back({{"kind", "withdrawn"}, {"object", wrong}, {"instead", right}, {"time_s", now}});
  Trace({{"memory", "semantic"}, {"withdraw", "object word " + wrong}});
  if (!right.empty() && appearance && !perceptual_.Appearance(right)) {
    perceptual_.LearnAppearance(right, *appearance);
    semantic_.AddConcept(memory::ConceptKind::kObject, right, {right}, Learned(now));
    for (const auto& [human, m] : grasps) {
      if (!perceptual_.Affordance(human, right)) perceptual_.SetAffordance(human, right, m);
      const auto pw = part_words_.find({human, wrong});
      if (pw != part_words_.end()) part_words_[{human, right}] = pw->second;
    }
    for (const auto& [human, owner] : uses) {
      const auto own = perceptual_.affordances().find({owner, right});
      if (!perceptual_.Affordance(human, right) && own != perceptual_.affordances().end() && owner != human)
        perceptual_.ShareAffordance(human, right, owner);
      const auto pw = part_words_.find({human, wrong});
      if (pw != part_words_.end()) part_words_[{human, right}] = pw->second;
    }
    learned_.push_back({{"kind", "object"}, {"object", right}, {"from", "correction of " + wrong}, {"time_s", now}});
    Trace({{"memory", "perceptual"}, {"write", "appearance of " + right + " (was " + wrong + ")"}});
  }
  for (auto it = part_words_.begin(); it != part_words_.end();) it = it->first.second == wrong ? part_words_.erase(it) : std::next(it);
  for (SceneObject& o : scene_) {
    if (o.word == wrong) o.word = "";
  }
  if (last_lesson_ && last_lesson_->object == wrong) {  // what it taught is now the right word's, or gone
    if (right.empty()) last_lesson_.reset();
    else last_lesson_->object = right;
  }
  scene_fresh_ = false;  // recognise again with the models as they are now
  RefreshVocabulary();
  Say(right.empty() ? "I see, that is not the " + wrong + ". I forget it."
                    : "I see: that is the " + right + ", not the " + wrong + ".",
      "say", now, out);
}

}  // namespace irl::agent::cognition
