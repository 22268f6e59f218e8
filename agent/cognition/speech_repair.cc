// IrlAgent's speech repair (thesis 6.2.1, bounded): what the agent does with a hearing it
// cannot understand. The failed hearings of one utterance are merged word by word
// (agent/language/hearing_merge.h); the policy, per utterance:
//
//   1. a hearing understood alone, or merged with the failed hearings before it, is taken;
//      so are its sure words alone when the agent awaits an answer and they make a complete
//      one (a goal statement to "what is the goal", a known skill to "what is the next step",
//      the awaited object's word to "point at", an authorised / prohibited area or the end
//      to a demonstration): "take it gift by the handle" is an authorised area;
//   2. else the agent asks to repeat ("Sorry, I did not understand. Can you repeat?"), at
//      most kMaxRepeats times;
//   3. then it asks a targeted question (impasse unclear_word): the first word it did not get
//      ("I did not get the word after 'give'. Can you say just that word?"), or, if it heard
//      every word but not surely, a confirmation ("Did you say 'give wrench'?"), at most
//      kMaxTargeted times;
//   4. then it gives up politely: the request (running, or the one being said) ends unachieved.
//
// A person's reply to a targeted question is heard as one more hearing: the one word fills
// its position if it is in the vocabulary (sure if heard with confidence, else doubtful);
// "yes" to a confirmation (a closed question: its confidence is not checked) makes every
// doubtful word sure; "no" drops the hearings and asks to repeat once more (the next failure
// asks a targeted question again, within the same bound).
#include "agent/cognition/irl_agent.h"

#include <algorithm>

namespace irl::agent::cognition {

namespace {

constexpr int kMaxRepeats = 2;   // requests to repeat one utterance
constexpr int kMaxTargeted = 3;  // targeted questions on one utterance, then give up

}  // namespace

std::optional<language::ParsedUtterance> IrlAgent::Understand(const io::Speech& s, double now, io::AgentOutput& out) {
  const double min_conf = config_.parser.min_confidence;
  if (repair_ && repair_->awaiting_targeted) {
    SpeechRepair& r = *repair_;
    r.awaiting_targeted = false;
    const std::vector<std::string> words = language::Lexicon::Words(s.text);
    const bool confident = s.confidence >= min_conf;
    Trace({{"heard", s.text}, {"reply_to", r.slot >= 0 ? "unclear_word" : "confirmation"}});
    if (r.slot >= 0) {
      if (words.size() == 1 && parser_.lexicon().KnowsWord(words[0])) {
        r.merged.words[static_cast<std::size_t>(r.slot)] = words[0];
        r.merged.grades[static_cast<std::size_t>(r.slot)] =
            confident ? language::SlotGrade::kSure : language::SlotGrade::kDoubtful;
      }
    } else {
      // A closed question: a yes or a no in the vocabulary counts whatever its confidence.
      const language::ParsedUtterance a = parser_.Parse(s.text, 1.0);
      if (a.intent == language::Intent::kNo) {  // misheard: start the hearings again
        r.hearings.clear();
        r.merged = {};
        Ask(ImpasseType::kUnclearSpeech, "not what was said", now, out);
        return std::nullopt;
      }
      if (a.intent == language::Intent::kYes) {
        for (auto& g : r.merged.grades) {
          if (g == language::SlotGrade::kDoubtful) g = language::SlotGrade::kSure;
        }
      }
    }
    if (r.merged.AllSure()) {
      language::ParsedUtterance u = parser_.Parse(r.merged.Text(), 1.0);
      if (u.intent != language::Intent::kRepeat) {
        Trace({{"understood", r.merged.Text()}, {"intent", language::IntentName(u.intent)}});
        repair_.reset();
        return u;
      }
      GiveUpUnderstanding(now, out);
      return std::nullopt;
    }
    AskTargeted(now, out);
    return std::nullopt;
  }
  language::ParsedUtterance u = parser_.Parse(s);
  Trace({{"heard", s.text}, {"intent", language::IntentName(u.intent)}});
  if (u.intent != language::Intent::kRepeat) {
    repair_.reset();
    return u;
  }
  if (!repair_) repair_.emplace(SpeechRepair{});
  SpeechRepair& r = *repair_;
  r.hearings.push_back({language::Lexicon::Words(s.text), s.confidence});
  r.merged = language::MergeHearings(parser_.lexicon(), r.hearings, min_conf);
  if (pending_) {
    std::string sure;
    for (std::size_t i = 0; i < r.merged.words.size(); ++i) {
      if (r.merged.grades[i] == language::SlotGrade::kSure) sure += (sure.empty() ? "" : " ") + r.merged.words[i];
    }
    language::ParsedUtterance m = parser_.Parse(sure, 1.0);
    if (AnswersPending(m)) {
      Trace({{"understood", sure}, {"intent", language::IntentName(m.intent)}, {"from", "sure words"}});
      repair_.reset();
      return m;
    }
  }
  if (r.hearings.size() > 1 && r.merged.AllSure()) {
    language::ParsedUtterance m = parser_.Parse(r.merged.Text(), 1.0);
    if (m.intent != language::Intent::kRepeat) {
      Trace({{"understood", r.merged.Text()}, {"intent", language::IntentName(m.intent)}});
      repair_.reset();
      return m;
    }
  }
  if (r.repeats_asked < kMaxRepeats) {
    ++r.repeats_asked;
    Ask(ImpasseType::kUnclearSpeech, u.repeat_reason, now, out);
    return std::nullopt;
  }
  AskTargeted(now, out);
  return std::nullopt;
}

bool IrlAgent::AnswersPending(const language::ParsedUtterance& u) const {
  if (!pending_) return false;
  using language::Intent;
  switch (pending_->type) {
    case ImpasseType::kUnknownGoal:
      return u.intent == Intent::kGoalStatement;
    case ImpasseType::kUnknownProcedureStep: {
      // A known skill with as many arguments as it has parameters ("pickup screwdriver").
      const memory::SkillRecord* s = procedural_.Find(u.verb);
      const std::size_t args = u.objects.size() + (u.location.empty() ? 0 : 1);
      return u.intent == Intent::kCommand && s && u.verb != pending_->about && args == s->params.size();
    }
    case ImpasseType::kUnknownObject:
      return std::find(u.objects.begin(), u.objects.end(), pending_->about) != u.objects.end();
    case ImpasseType::kMissingAffordance:
    case ImpasseType::kUncertainPrediction:
      return u.intent == Intent::kCommand || u.intent == Intent::kNo || u.intent == Intent::kYes;
    case ImpasseType::kUnknownHuman:
    case ImpasseType::kUnclearSpeech:
    case ImpasseType::kUnclearWord:
      return false;
  }
  return false;
}

void IrlAgent::AskTargeted(double now, io::AgentOutput& out) {
  SpeechRepair& r = *repair_;
  if (r.targeted_asked >= kMaxTargeted || r.merged.grades.empty()) {
    GiveUpUnderstanding(now, out);
    return;
  }
  ++r.targeted_asked;
  r.awaiting_targeted = true;
  r.slot = r.merged.FirstLost();
  const std::string about = r.slot >= 0 ? "after:" + r.merged.AnchorBefore(r.slot) : "confirm:" + r.merged.Text();
  Ask(ImpasseType::kUnclearWord, about, now, out);
}

void IrlAgent::GiveUpUnderstanding(double now, io::AgentOutput& out) {
  repair_.reset();
  Trace({{"speech", "given up"}});
  if (request_) {
    pending_.reset();
    FinishRequest(false, "Sorry, I cannot understand you. I stop " + ToString(*request_) + ".", now, out);
    return;
  }
  if (pending_ && pending_->type == ImpasseType::kUnknownHuman) {
    Say("Sorry, I cannot understand you.", "say", now, out);
    return;
  }
  pending_.reset();
  Say("Sorry, I cannot understand you. Please ask me again later.", "done", now, out);
}

}  // namespace irl::agent::cognition
