// IrlAgent's words (thesis 6.2.1, 3.2.1): the vocabulary it understands is its prior one
// (assets/agent/vocabulary.json: function words, answers, question words, the prior skills
// pickup and putin and what they take) plus the words of its semantic memory, which people
// teach it. The policy (docs/dialogue.md):
//
//   - a confident request with a word outside the vocabulary is held; with a known task word
//     in it, the unknown words are that task's objects (the request runs and its tree asks
//     to point at each: "unknown_object"); with none, the agent asks about the first unknown
//     word: "I do not know 'deliver'. Is it a task or an object?" ("unknown_word");
//   - "a task, the goal is screwdriver in hand" (or the goal alone): the word is a task whose goal is the stated
//     one, the stated object generalised to the task's argument (In(?obj, hand)); if a known
//     task has that very goal, the agent asks "Is deliver the same as give?" ("synonym"):
//     yes, the word grounds to that task; no, it is a new task with that goal;
//   - "an object, this is the driver" with the index fingertip on an object: the word is an
//     object word and the pointed object its appearance (as the answer to "unknown_object");
//   - "no, I said give screwdriver" to a question about a word (unknown_word, unknown_object):
//     the word was misheard; the request asked about is dropped and the words after the
//     denial are heard as the request. At most three in a row (speech_repair.cc), then it gives up.
//     The denied word is remembered as a mishearing: never again taken for a new word.
//   - with a known task word, a word outside the vocabulary is taken for a new object word only
//     while some object in view has no word (speech_repair.cc); else it was misheard;
//   - a held request that lost its object ("give"), once its task word is taught with a goal,
//     takes the object the goal was stated with ("a task, the goal is screwdriver in hand").
//   - "this is the wrench" pointing at an object the agent recognises as the screwdriver
//     (its appearance within the recognition threshold of the screwdriver's model, and nearer
//     to it than to any model of "wrench"): speech and gesture disagree, nothing is learned;
//     the agent asks "You said the wrench, but you point at the screwdriver. Which one do you
//     mean?" ("contradiction"). "this is the wrench" pointing at an object not recognised as
//     another word teaches the wrench; naming the screwdriver asks the first question again.
//
// Every word learned is a word of a semantic-memory concept, so it is saved with the agent
// state and understood again after loading it.
#include "agent/cognition/irl_agent.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "agent/cognition/object_frame.h"
#include "agent/knowledge/goal.h"

namespace irl::agent::cognition {
using nlohmann::json;

namespace {

constexpr double kPointingRadiusM = 0.06;  // the pointed-at object is within this (xy) of the index tip

}  // namespace

std::string VocabularyFile(const IrlAgentConfig& config) {
  if (!config.vocabulary_file.empty()) return config.vocabulary_file;
  const std::filesystem::path urdf(config.body.urdf_path);
  return (urdf.parent_path().parent_path() / "agent" / "vocabulary.json").string();
}

void IrlAgent::RefreshVocabulary() {
  language::Lexicon l = prior_lexicon_;
  for (const memory::Concept& c : semantic_.concepts()) {
    language::PartOfSpeech pos;
    if (c.kind == memory::ConceptKind::kTask || c.kind == memory::ConceptKind::kSkill) pos = language::PartOfSpeech::kVerb;
    else if (c.kind == memory::ConceptKind::kObject) pos = language::PartOfSpeech::kNoun;
    else continue;
    for (const std::string& w : c.words) l.Add(w, pos, c.label);
  }
  parser_ = language::UtteranceParser(std::move(l), config_.parser);
}

language::UtteranceParser IrlAgent::ListeningParser() const {
  if (!pending_ || (pending_->type != ImpasseType::kUnknownObject && pending_->type != ImpasseType::kContradiction)) {
    return parser_;
  }
  const std::string word = pending_->type == ImpasseType::kContradiction
                               ? pending_->about.substr(0, pending_->about.find('='))
                               : pending_->about;
  if (parser_.lexicon().Find(word)) return parser_;
  // "this is the wrench" names the object asked about, a word the agent is learning.
  language::Lexicon l = parser_.lexicon();
  l.Add(word, language::PartOfSpeech::kNoun, word);
  return language::UtteranceParser(std::move(l), config_.parser);
}

std::optional<std::string> IrlAgent::Denial(const std::string& text) const {
  const std::vector<std::string> words = language::Lexicon::Words(text);
  if (words.empty()) return std::nullopt;
  const std::optional<language::LexicalEntry> first = parser_.lexicon().Find(words[0]);
  if (!first || first->pos != language::PartOfSpeech::kNo) return std::nullopt;
  // The request starts after "said"; with "said" misheard, at its first known task or skill word.
  std::size_t from = 1;
  const auto said = std::find(words.begin(), words.end(), "said");
  if (said != words.end()) {
    from = static_cast<std::size_t>(said - words.begin()) + 1;
  } else {
    for (std::size_t i = 1; i < words.size(); ++i) {
      const std::optional<language::LexicalEntry> e = parser_.lexicon().Find(words[i]);
      if (e && e->pos == language::PartOfSpeech::kVerb) {
        from = i;
        break;
      }
    }
  }
  std::string rest;
  for (std::size_t i = from; i < words.size(); ++i) rest += (rest.empty() ? "" : " ") + words[i];
  return rest;
}

void IrlAgent::HearRequest(const language::ParsedUtterance& u, double now, io::AgentOutput& out) {
  if (u.intent == language::Intent::kCommand && !u.verb.empty()) {
    Request r;
    r.task = u.verb;
    r.args = u.objects;
    if (r.args.empty() && !u.location.empty()) r.args.push_back(u.location);
    r.human_key = CurrentHumanKey();
    // Heard again (a misheard word denied with the request repeated) while it runs or waits: once.
    const auto same = [&](const Request& o) { return o.task == r.task && o.args == r.args && o.human_key == r.human_key; };
    if ((request_ && same(*request_)) || std::any_of(queue_.begin(), queue_.end(), same)) {
      Trace({{"request_again", ToString(r)}});
      return;
    }
    queue_.push_back(r);
    last_request_text_ = u.text;
    Trace({{"request", ToString(r)}});
    return;
  }
  if (!u.unknown_words.empty() && u.kind.empty() && u.intent == language::Intent::kInformation) {
    held_ = u.text;
    Trace({{"held", u.text}, {"unknown_words", u.unknown_words}});
    Ask(ImpasseType::kUnknownWord, u.unknown_words[0], now, out);
    return;
  }
  // An answer with no question pending ("not here", "yes", "by the handle"): a late repeat of
  // an answer already taken. Nothing to do, nothing to ask.
  const bool answer_only = u.intent == language::Intent::kYes || u.intent == language::Intent::kNo ||
                           (u.intent == language::Intent::kInformation && u.objects.empty() && u.unknown_words.empty());
  if (answer_only) {
    Trace({{"ignored", u.text}, {"intent", language::IntentName(u.intent)}});
    return;
  }
  Ask(ImpasseType::kUnclearSpeech, "not a request", now, out);
}

void IrlAgent::RehearHeld(double now, io::AgentOutput& out) {
  if (!held_) return;
  const std::string text = *held_;
  held_.reset();
  const language::ParsedUtterance u = parser_.ParseOpen(text, 1.0);
  Trace({{"reheard", text}, {"intent", language::IntentName(u.intent)}});
  HearRequest(u, now, out);
}

void IrlAgent::LearnTask(const std::string& word, const std::optional<knowledge::Goal>& goal,
                         const std::string& object, double now, io::AgentOutput& out) {
  const int task = semantic_.AddConcept(memory::ConceptKind::kTask, word, {word}, Learned(now));
  if (!procedural_.Find(word)) procedural_.Add({word, {"?obj"}, false, {}, nullptr, Learned(now)});
  learned_.push_back({{"kind", "task_word"}, {"word", word}, {"time_s", now}});
  Trace({{"memory", "semantic"}, {"write", "task word " + word}});
  if (!goal) {
    Say("I see: " + word + " is a task.", "say", now, out);
    RefreshVocabulary();
    return;
  }
  semantic_.SetTaskGoal(word, *goal);
  for (const auto& p : goal->conjunction) {
    if (p.args.size() < 2) continue;
    const int loc = semantic_.AddConcept(memory::ConceptKind::kLocation, p.args[1], {p.args[1]}, "prior");
    semantic_.Relate(task, "goal_of", loc);
  }
  learned_.push_back({{"kind", "goal"}, {"task", word}, {"goal", knowledge::ToString(*goal)}, {"time_s", now}});
  Trace({{"memory", "semantic"}, {"write", "goal of " + word + " = " + knowledge::ToString(*goal)}});
  Say("I see: " + word + " is a task; its goal is " +
          knowledge::ToString(knowledge::Bind(*goal, {{"?obj", object}})) + ".",
      "say", now, out);
  RefreshVocabulary();
}

const SceneObject* IrlAgent::PointedObject() const {
  const SceneObject* best = nullptr;
  double best_d = kPointingRadiusM;
  if (!percepts_.index_B) return nullptr;
  for (const SceneObject& o : scene_) {
    const double d = (o.proto.centroid_B.head<2>() - percepts_.index_B->head<2>()).norm();
    if (d < best_d) {
      best_d = d;
      best = &o;
    }
  }
  return best;
}

void IrlAgent::LearnObject(const std::string& word, const SceneObject& o, double now, io::AgentOutput& out) {
  const knowledge::ObjectAppearance a = AppearanceOf(o.proto);
  perceptual_.LearnAppearance(word, a);
  semantic_.AddConcept(memory::ConceptKind::kObject, word, {word}, Learned(now));
  last_lesson_ = Lesson{"", word};
  const int e = EntityFor(memory::EntityKind::kPhysicalObject, word);
  working_.SetLocation(e, o.proto.centroid_B);
  learned_.push_back({{"kind", "object"}, {"object", word},
                      {"appearance", {{"mean_rgb", {a.mean_rgb[0], a.mean_rgb[1], a.mean_rgb[2]}},
                                      {"height_m", a.height_m}, {"length_m", a.length_m}, {"width_m", a.width_m}}},
                      {"time_s", now}});
  Trace({{"memory", "perceptual"}, {"write", "appearance of " + word}});
  scene_fresh_ = false;  // recognise again with the new model
  for (SceneObject& s : scene_) {
    if (&s == &o) s.word = word;
  }
  Say("Thank you, I will remember the " + word + ".", "say", now, out);
  RefreshVocabulary();
}

bool IrlAgent::AskIfContradicted(const std::string& word, const SceneObject& o, ImpasseType origin, double now,
                                  io::AgentOutput& out) {
  // The agent's confidence in what it sees: the pointed object was recognised as o.word (its
  // appearance distance o.distance is below the recognition threshold); the word said
  // contradicts it unless the word's own model, if any, is at least as near.
  if (o.word.empty() || o.word == word) return false;
  if (const knowledge::ObjectAppearance* a = perceptual_.Appearance(word);
      a && knowledge::AppearanceDistance(AppearanceOf(o.proto), *a) <= o.distance) {
    return false;
  }
  Trace({{"contradiction", {{"said", word}, {"recognised", o.word}, {"distance", std::round(o.distance * 1e6) / 1e6}}}});
  Ask(ImpasseType::kContradiction, word + "=" + o.word, now, out);
  pending_->origin = origin;
  return true;
}

void IrlAgent::HandleContradiction(const language::ParsedUtterance& u, double now, io::AgentOutput& out) {
  const Pending p = *pending_;
  const std::size_t eq = p.about.find('=');
  const std::string said = p.about.substr(0, eq), seen = p.about.substr(eq + 1);
  const auto names = [&](const std::string& w) { return std::find(u.objects.begin(), u.objects.end(), w) != u.objects.end(); };
  const auto reask = [&]() {
    Ask(ImpasseType::kContradiction, p.about, now, out);
    pending_->origin = p.origin;
  };
  const auto resume = [&]() {
    pending_.reset();
    if (p.origin == ImpasseType::kUnknownWord) {
      word_denials_ = 0;
      RehearHeld(now, out);
    } else {
      RebuildTree();
    }
  };
  if (names(said)) {
    const SceneObject* o = PointedObject();
    if (!o) {
      Say("I cannot see where you are pointing.", "say", now, out);
      return reask();
    }
    if (AskIfContradicted(said, *o, p.origin, now, out)) return;
    LearnObject(said, *o, now, out);
    return resume();
  }
  if (names(seen)) {  // they meant the object the agent sees: the word said is still unknown
    Say("I see, that is the " + seen + ".", "say", now, out);
    Ask(p.origin, said, now, out);
    return;
  }
  reask();
}

void IrlAgent::CancelRequest(double now) {
  if (!request_) return;
  Trace({{"request_cancelled", ToString(*request_)}, {"time_s", now}});
  if (tree_) {
    tree_->Halt();
    tree_->RemoveObserver(&recorder_);
  }
  tree_.reset();
  request_.reset();
}

void IrlAgent::HandleWordAnswer(const language::ParsedUtterance& u, double now, io::AgentOutput& out) {
  Pending& p = *pending_;
  const auto reask = [&]() {
    const ImpasseType t = p.type;
    const std::string about = p.about;
    const std::optional<knowledge::Goal> goal = p.goal;
    const std::string goal_object = p.goal_object;
    Ask(t, about, now, out);
    pending_->goal = goal;
    pending_->goal_object = goal_object;
  };
  if (p.type == ImpasseType::kSynonym) {
    const std::size_t eq = p.about.find('=');
    const std::string word = p.about.substr(0, eq), task = p.about.substr(eq + 1);
    if (u.intent == language::Intent::kYes) {
      semantic_.AddConcept(memory::ConceptKind::kTask, task, {word}, Learned(now));
      learned_.push_back({{"kind", "synonym"}, {"word", word}, {"task", task}, {"time_s", now}});
      Trace({{"memory", "semantic"}, {"write", "word " + word + " -> task " + task}});
      Say("I see: " + word + " is the same as " + task + ".", "say", now, out);
      RefreshVocabulary();
    } else if (u.intent == language::Intent::kNo && p.goal) {
      const knowledge::Goal goal = *p.goal;
      const std::string object = p.goal_object;
      LearnTask(word, goal, object, now, out);
    } else {
      return reask();
    }
    pending_.reset();
    word_denials_ = 0;
    RehearHeld(now, out);
    return;
  }
  // kUnknownWord
  const std::string word = p.about;
  if (u.kind == "task" || (u.kind.empty() && u.intent == language::Intent::kGoalStatement)) {
    std::optional<knowledge::Goal> general;
    std::string object;
    if (u.intent == language::Intent::kGoalStatement) {
      if (u.goal_object.empty() || u.location.empty()) return reask();
      object = u.goal_object;
      const knowledge::Goal g{{{u.relation == "on" ? "On" : "In", {object, u.location}}}};
      general = knowledge::Generalise(g, {{"?obj", object}});
      for (const memory::Concept& c : semantic_.concepts()) {
        if (c.kind != memory::ConceptKind::kTask || c.label == word) continue;
        const auto known = semantic_.TaskGoal(c.label);
        if (!known || !(*known == *general)) continue;
        Ask(ImpasseType::kSynonym, word + "=" + c.label, now, out);
        pending_->goal = general;
        pending_->goal_object = object;
        return;
      }
    }
    LearnTask(word, general, object, now, out);
    // The held request lost its object ("give"): it is the one its goal was stated with.
    if (held_ && !object.empty() && IncompleteRequest(parser_.ParseOpen(*held_, 1.0))) *held_ += " " + object;
  } else if (u.kind == "object") {
    const SceneObject* o = PointedObject();
    if (!o) {
      Say("I cannot see where you are pointing.", "say", now, out);
      return reask();
    }
    if (AskIfContradicted(word, *o, ImpasseType::kUnknownWord, now, out)) return;
    LearnObject(word, *o, now, out);
  } else {
    return reask();
  }
  pending_.reset();
  word_denials_ = 0;
  RehearHeld(now, out);
}

}  // namespace irl::agent::cognition
