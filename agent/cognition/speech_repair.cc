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
// Before all of it: a confident request with words outside the vocabulary is taken as it is
// (its new words are asked about, word_learning.cc), an answer to a question about a word is
// parsed open (it may teach new words), and "no, I said ..." to such a question drops what
// was misheard and hears the rest as the request (at most kMaxWordDenials in a row).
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
constexpr int kMaxWordDenials = 3;  // "no, I said ..." in a row to questions about words, then give up

}  // namespace

std::optional<language::ParsedUtterance> IrlAgent::Understand(const io::Speech& s, double now, io::AgentOutput& out) {
  const double min_conf = config_.parser.min_confidence;
  const language::UtteranceParser listening = ListeningParser();  // + the word of a pending pointing
  // An answer that teaches a word may hold new words ("a task, the goal is screwdriver in hand").
  const bool open = pending_ && (pending_->type == ImpasseType::kUnknownWord || pending_->type == ImpasseType::kUnknownGoal);
  // Merged hearings of a request may hold new words heard alike twice (hearing_merge.h), and
  // those of an answer that teaches a word new words confirmed by the person.
  const auto parse_merged = [&](const std::string& text) {
    language::ParsedUtterance m = open ? listening.ParseOpen(text, 1.0) : listening.Parse(text, 1.0);
    if (m.intent != language::Intent::kRepeat || pending_) return m;
    language::ParsedUtterance o = listening.ParseOpen(text, 1.0);
    const bool request = o.intent == language::Intent::kCommand ||
                         (o.intent == language::Intent::kInformation && o.kind.empty());
    return request ? o : m;
  };
  // "no, I said give screwdriver" to a question about a word (word_learning.cc).
  const bool word_question = pending_ && (pending_->type == ImpasseType::kUnknownWord ||
                                          pending_->type == ImpasseType::kUnknownObject);
  if (word_question && !(repair_ && repair_->awaiting_targeted)) {
    if (const std::optional<std::string> rest = Denial(s.text)) {
      Trace({{"heard", s.text}, {"denies", pending_->about}});
      const bool cancel = pending_->type == ImpasseType::kUnknownObject;
      pending_.reset();
      held_.reset();
      repair_.reset();
      if (cancel) CancelRequest(now);
      if (++word_denials_ > kMaxWordDenials) {
        word_denials_ = 0;
        GiveUpUnderstanding(now, out);
        return std::nullopt;
      }
      io::Speech again = s;
      again.text = *rest;
      return Understand(again, now, out);
    }
  }
  if (repair_ && repair_->awaiting_targeted) {
    SpeechRepair& r = *repair_;
    r.awaiting_targeted = false;
    const std::vector<std::string> words = language::Lexicon::Words(s.text);
    const bool confident = s.confidence >= min_conf;
    Trace({{"heard", s.text}, {"reply_to", r.slot >= 0 ? "unclear_word" : "confirmation"}});
    if (r.slot >= 0) {
      // The one word: in the vocabulary, or any word in an answer that teaches words.
      if (words.size() == 1 && (listening.lexicon().KnowsWord(words[0]) || open)) {
        r.merged.words[static_cast<std::size_t>(r.slot)] = words[0];
        r.merged.grades[static_cast<std::size_t>(r.slot)] =
            confident ? language::SlotGrade::kSure : language::SlotGrade::kDoubtful;
      }
    } else {
      // A closed question: a yes or a no in the vocabulary counts whatever its confidence.
      const language::ParsedUtterance a = listening.Parse(s.text, 1.0);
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
      language::ParsedUtterance u = parse_merged(r.merged.Text());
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
  language::ParsedUtterance u = open ? listening.ParseOpen(s.text, s.confidence) : listening.Parse(s);
  Trace({{"heard", s.text}, {"intent", language::IntentName(u.intent)}});
  if (u.intent != language::Intent::kRepeat) {
    repair_.reset();
    return u;
  }
  // A confident request with words outside the vocabulary: new words, or misheard ones (the
  // questions about them tell, word_learning.cc).
  if (!pending_ && s.confidence >= min_conf && !u.unknown_words.empty()) {
    language::ParsedUtterance o = listening.ParseOpen(s.text, s.confidence);
    const bool request = o.intent == language::Intent::kCommand ||
                         (o.intent == language::Intent::kInformation && o.kind.empty());
    if (request) {
      Trace({{"understood", s.text}, {"intent", language::IntentName(o.intent)}, {"new_words", o.unknown_words}});
      repair_.reset();
      return o;
    }
  }
  if (!repair_) repair_.emplace(SpeechRepair{});
  SpeechRepair& r = *repair_;
  r.hearings.push_back({language::Lexicon::Words(s.text), s.confidence});
  r.merged = language::MergeHearings(listening.lexicon(), r.hearings, min_conf);
  if (pending_) {
    std::string sure;
    for (std::size_t i = 0; i < r.merged.words.size(); ++i) {
      if (r.merged.grades[i] == language::SlotGrade::kSure) sure += (sure.empty() ? "" : " ") + r.merged.words[i];
    }
    language::ParsedUtterance m = open ? listening.ParseOpen(sure, 1.0) : listening.Parse(sure, 1.0);
    if (AnswersPending(m)) {
      Trace({{"understood", sure}, {"intent", language::IntentName(m.intent)}, {"from", "sure words"}});
      repair_.reset();
      return m;
    }
  }
  if (r.hearings.size() > 1 && r.merged.AllSure()) {
    language::ParsedUtterance m = parse_merged(r.merged.Text());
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
    case ImpasseType::kUnknownWord:  // "a task, the goal is ...", the goal alone, "an object, ..."
      return (!u.kind.empty() && u.intent != Intent::kRepeat) || u.intent == Intent::kGoalStatement;
    case ImpasseType::kSynonym:
      return u.intent == Intent::kYes || u.intent == Intent::kNo;
    case ImpasseType::kContradiction: {  // "this is the wrench" (or the recognised word)
      const std::size_t eq = pending_->about.find('=');
      const std::string said = pending_->about.substr(0, eq), seen = pending_->about.substr(eq + 1);
      return std::find(u.objects.begin(), u.objects.end(), said) != u.objects.end() ||
             std::find(u.objects.begin(), u.objects.end(), seen) != u.objects.end();
    }
    case ImpasseType::kRepair:  // "Shall I continue?"
      return u.intent == Intent::kYes || u.intent == Intent::kNo;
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
  held_.reset();
  Say("Sorry, I cannot understand you. Please ask me again later.", "done", now, out);
}

}  // namespace irl::agent::cognition
