// IrlAgent's speech repair (thesis 6.2.1, bounded): what the agent does with a hearing it
// cannot understand. The failed hearings of one utterance are merged word by word
// (agent/language/hearing_merge.h); the policy, per utterance:
//
//   1. a hearing understood alone, or merged with the failed hearings before it, is taken;
//      so are its sure words alone when the agent awaits an answer and they make a complete
//      one (a goal statement to "what is the goal", a known skill to "what is the next step",
//      the awaited object's word to "point at", an authorised / prohibited area or the end
//      to a demonstration): "take it gift by the handle" is an authorised area, and so is
//      "it here by the handle" (its verb lost: a part named, no "not", shows where to take it);
//   2. else the agent asks to repeat ("Sorry, I did not understand. Can you repeat?"), at
//      most kMaxRepeats times;
//   3. then it asks a targeted question (impasse unclear_word): the first word it did not get
//      ("I did not get the word after 'give'. Can you say just that word?"), or, if it heard
//      every word but not surely, a confirmation ("Did you say 'give wrench'?"), at most
//      kMaxTargeted times;
//   4. then it gives up politely: the request (running, or the one being said) ends unachieved.
//
// Before all of it: a confident request with words outside the vocabulary is taken as it is
// (its new words are asked about, word_learning.cc) unless the context says they were misheard:
// one of them was denied before ("no, I said ..."), or its task is known and every object in
// view already has a word, so the word cannot name a new one, or it has more arguments than
// its task takes; an answer to a question about a
// word is parsed open (it may teach new words), and "no, I said ..." to such a question drops
// what was misheard (remembered: that word is never taken for a new one) and hears the rest as
// the request (at most kMaxWordDenials in a row).
//
// The dialogue context also weighs the STT confidence (ParserOptions): a hearing below
// min_confidence, but at least context_min_confidence, is taken when its words in the
// vocabulary make what the agent expects: a complete answer to the question just asked
// (AnswersPending), or, with no question, a complete request of known words (a known skill or
// task with all its arguments). The words outside the vocabulary around them are dropped. A
// take-back ("no, not there", "stop", "you are wrong", "that is not the ...": repair.cc) is
// never taken this way. Between the two thresholds also: a question alone ("why"; an
// explanation changes no knowledge), a reply to "please point at the X" of function words and
// at most one word outside the vocabulary with the fingertip on an object without a word (the
// pointing answers: PointingAnswers), and a complete request of a known task whose argument may
// name an object in view without a word (asked about as when confident: if it was misheard, the
// denial repeats the request). The other way round, a parse that does not make what is expected is
// not taken even when confident: an answer that is not a complete one to the question pending
// (a goal statement whose marker was lost, a goal of another object than the request's, a
// step without its argument, "putin"; a reply to "please point at the X" that holds a task
// word), and a request of a known task with fewer arguments than it takes ("give", its object
// dropped), are repaired like a hearing not understood (the question pending about who the
// person is excepted: it is answered at the keyboard). With no
// question pending, a late answer ("not here", "yes") is ignored (word_learning.cc).
//
// A hearing of object words alone ("wrench"), with no question pending, after a hearing of a
// known task's request without its object ("give", the object lost), is that request's missing
// part: the two are heard as one ("give wrench") when they make a complete request of known words.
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
  const double floor_conf = config_.parser.context_min_confidence;
  const language::UtteranceParser listening = ListeningParser();  // + the word of a pending pointing
  // What the dialogue expects: a complete answer to the question pending, else a complete request.
  const auto expected = [&](const language::ParsedUtterance& m) {
    if (m.intent == language::Intent::kRepeat) return false;
    return pending_ ? AnswersPending(m) : CompleteRequest(m) && m.unknown_words.empty();
  };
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
      misheard_.insert(pending_->about);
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
      if (u.intent != language::Intent::kRepeat && !(!pending_ && IncompleteRequest(u))) {
        Trace({{"understood", r.merged.Text()}, {"intent", language::IntentName(u.intent)}});
        repair_.reset();
        return u;
      }
      GiveUpUnderstanding(now, out);
      return std::nullopt;
    }
    if (s.confidence >= floor_conf) {  // the doubtful words make what is expected
      const std::string text = language::HeardText(r.merged, true);
      const language::ParsedUtterance c = open ? listening.ParseOpen(text, 1.0) : listening.Parse(text, 1.0);
      if (expected(c)) {
        Trace({{"understood", text}, {"intent", language::IntentName(c.intent)}, {"from", "context"}});
        repair_.reset();
        return c;
      }
    }
    AskTargeted(now, out);
    return std::nullopt;
  }
  language::ParsedUtterance u = open ? listening.ParseOpen(s.text, s.confidence) : listening.Parse(s);
  Trace({{"heard", s.text}, {"intent", language::IntentName(u.intent)}});
  const std::vector<std::string> heard_words = language::Lexicon::Words(s.text);
  std::string reason = u.repeat_reason;
  if (u.intent != language::Intent::kRepeat) {
    // Parsed, but not what is expected: no complete answer to the question pending ("putin"
    // as the next step, its location lost), or a known task's request with an argument lost.
    const bool question = u.intent == language::Intent::kWhy || u.intent == language::Intent::kWhat ||
                          u.intent == language::Intent::kHow;
    const bool partial = pending_ && pending_->type != ImpasseType::kUnknownHuman && !question && !AnswersPending(u);
    const bool incomplete = !pending_ && IncompleteRequest(u);
    if (!partial && !incomplete) {
      if (std::optional<language::ParsedUtterance> c = CompletedByObjects(u, listening)) u = *c;
      repair_.reset();
      return u;
    }
    reason = partial ? "no complete answer in the words heard" : "a request without all its arguments";
  } else {
    // A request with words outside the vocabulary: new words, or misheard ones (the questions
    // about them tell, word_learning.cc), unless the context says misheard. Confident: any
    // request. Below the threshold (not below the floor): only a complete request of a known
    // task whose new word may name an object in view that has no word yet ("give wrench", the
    // wrench not yet pointed at): the question about the word costs what a request to repeat
    // would when it was misheard (the denial repeats the request), and nothing more otherwise.
    const bool confident = s.confidence >= min_conf;
    if (!pending_ && s.confidence >= floor_conf) {
      language::ParsedUtterance o = listening.ParseOpen(s.text, confident ? s.confidence : 1.0);
      const bool request = !o.unknown_words.empty() && (o.intent == language::Intent::kCommand ||
                                                        (o.intent == language::Intent::kInformation && o.kind.empty()));
      const bool denied = std::any_of(o.unknown_words.begin(), o.unknown_words.end(),
                                      [&](const std::string& w) { return misheard_.count(w) > 0; });
      // With a known task: as many arguments as it takes (one more is a misheard word).
      const bool names_new_object = !o.verb.empty() && MayNameNewObject() && CompleteRequest(o);
      const bool may_be_new = confident ? o.verb.empty() || names_new_object
                                        : names_new_object && !MayBeTakeBack(heard_words);
      if (request && !denied && may_be_new) {
        Trace({{"understood", s.text}, {"intent", language::IntentName(o.intent)}, {"new_words", o.unknown_words}});
        repair_.reset();
        return o;
      }
      if (request && confident) reason = denied ? "a word denied before" : "a word outside the vocabulary, every object in view known";
    }
    // Heard below the confidence threshold: taken if its known words make what is expected, or
    // if they are a question alone ("why"): an explanation changes no knowledge, so a misheard
    // one costs nothing where a request to repeat costs a question.
    if (!confident && s.confidence >= floor_conf && !MayBeTakeBack(heard_words)) {
      const language::ParsedUtterance c = open ? listening.ParseOpen(s.text, 1.0) : listening.Parse(s.text, 1.0);
      const bool question_alone = (c.intent == language::Intent::kWhy || c.intent == language::Intent::kWhat ||
                                   c.intent == language::Intent::kHow) &&
                                  c.verb.empty() && c.objects.empty() && c.location.empty() && c.part.empty() &&
                                  c.kind.empty() && c.unknown_words.empty();
      if (expected(c) || question_alone) {
        Trace({{"understood", s.text}, {"intent", language::IntentName(c.intent)}, {"from", "context"}});
        repair_.reset();
        return c;
      }
    }
    // To "please point at the X", words that say nothing else, with the fingertip on an object
    // that has no word: the pointing is the answer.
    if (pending_ && pending_->type == ImpasseType::kUnknownObject && s.confidence >= floor_conf &&
        PointingAnswers(s.text)) {
      language::ParsedUtterance c = listening.Parse("this is the " + pending_->about, 1.0);
      c.text = s.text;
      Trace({{"understood", s.text}, {"intent", language::IntentName(c.intent)}, {"from", "pointing"},
             {"object", pending_->about}});
      repair_.reset();
      return c;
    }
  }
  if (!repair_) repair_.emplace(SpeechRepair{});
  SpeechRepair& r = *repair_;
  r.hearings.push_back({heard_words, s.confidence});
  r.merged = language::MergeHearings(listening.lexicon(), r.hearings, min_conf, floor_conf);
  // The sure words alone, then with the doubtful ones, may make what is expected.
  const bool repair_words = MayBeTakeBack(heard_words);
  for (const bool with_doubtful : {false, true}) {
    if (with_doubtful && repair_words) break;
    const std::string text = language::HeardText(r.merged, with_doubtful);
    if (text.empty()) continue;
    const language::ParsedUtterance m = open ? listening.ParseOpen(text, 1.0) : listening.Parse(text, 1.0);
    if (expected(m) && (pending_ || m.unknown_words.empty())) {
      Trace({{"understood", text}, {"intent", language::IntentName(m.intent)},
             {"from", with_doubtful ? "context" : "sure words"}});
      repair_.reset();
      return m;
    }
  }
  if (r.hearings.size() > 1 && r.merged.AllSure()) {
    language::ParsedUtterance m = parse_merged(r.merged.Text());
    if (m.intent != language::Intent::kRepeat && !(!pending_ && IncompleteRequest(m))) {
      Trace({{"understood", r.merged.Text()}, {"intent", language::IntentName(m.intent)}});
      repair_.reset();
      return m;
    }
  }
  if (r.repeats_asked < kMaxRepeats) {
    ++r.repeats_asked;
    Ask(ImpasseType::kUnclearSpeech, reason, now, out);
    return std::nullopt;
  }
  AskTargeted(now, out);
  return std::nullopt;
}

std::optional<language::ParsedUtterance> IrlAgent::CompletedByObjects(const language::ParsedUtterance& u,
                                                                     const language::UtteranceParser& listening) {
  // Object words alone, no question pending, after a request heard without its object.
  if (pending_ || !repair_ || u.intent != language::Intent::kInformation || !u.verb.empty() || u.objects.empty() ||
      !u.kind.empty() || !u.unknown_words.empty() || !u.location.empty() || !u.part.empty()) {
    return std::nullopt;
  }
  for (auto h = repair_->hearings.rbegin(); h != repair_->hearings.rend(); ++h) {
    std::string before;
    for (const std::string& w : h->words) before += (before.empty() ? "" : " ") + w;
    if (!IncompleteRequest(listening.Parse(before, 1.0))) continue;
    const std::string text = before + " " + u.text;
    const language::ParsedUtterance m = listening.Parse(text, 1.0);
    if (!CompleteRequest(m) || !m.unknown_words.empty()) return std::nullopt;
    Trace({{"understood", text}, {"intent", language::IntentName(m.intent)}, {"from", "combined hearings"}});
    return m;
  }
  return std::nullopt;
}

bool IrlAgent::NamesAuthorisedPart(const language::ParsedUtterance& u) const {
  if (!pending_ || u.intent != language::Intent::kInformation || u.part.empty() || !u.location.empty() ||
      !u.kind.empty() || !u.unknown_words.empty()) {
    return false;
  }
  return std::all_of(u.objects.begin(), u.objects.end(), [&](const std::string& o) { return o == pending_->about; });
}

bool IrlAgent::AnswersPending(const language::ParsedUtterance& u) const {
  if (!pending_) return false;
  using language::Intent;
  switch (pending_->type) {
    case ImpasseType::kUnknownGoal:  // the goal of the request's object ("the goal is screwdriver in hand")
      return u.intent == Intent::kGoalStatement &&
             (!request_ || request_->args.empty() || u.goal_object == request_->args[0]);
    case ImpasseType::kUnknownProcedureStep: {
      // A known skill with as many arguments as it has parameters ("pickup screwdriver").
      const memory::SkillRecord* s = procedural_.Find(u.verb);
      const std::size_t args = u.objects.size() + (u.location.empty() ? 0 : 1);
      return u.intent == Intent::kCommand && s && u.verb != pending_->about && args == s->params.size();
    }
    case ImpasseType::kUnknownObject:  // "this is the wrench": the word, and no request in it
      return u.verb.empty() && std::find(u.objects.begin(), u.objects.end(), pending_->about) != u.objects.end();
    case ImpasseType::kMissingAffordance:
    case ImpasseType::kUncertainPrediction:
      return u.intent == Intent::kCommand || u.intent == Intent::kNo || u.intent == Intent::kYes ||
             NamesAuthorisedPart(u);
    case ImpasseType::kUnknownWord: {  // "a task, the goal is ...", the goal alone, "a task", "an object, ..."
      if (u.intent == Intent::kGoalStatement) return true;
      if (u.intent == Intent::kRepeat || u.kind.empty()) return false;
      // "a task" with words of a goal that do not make one: its goal was misheard.
      const bool goal_words = !u.relation.empty() || !u.location.empty() || !u.objects.empty();
      return u.kind != "task" || !goal_words;
    }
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

namespace {

// The arguments of a command as HearRequest takes them: its objects, else its location.
std::size_t RequestArgs(const language::ParsedUtterance& u) {
  return !u.objects.empty() ? u.objects.size() : u.location.empty() ? 0 : 1;
}

}  // namespace

bool IrlAgent::CompleteRequest(const language::ParsedUtterance& u) const {
  if (u.intent != language::Intent::kCommand || u.verb.empty()) return false;
  const memory::SkillRecord* s = procedural_.Find(u.verb);
  return s && RequestArgs(u) == s->params.size();
}

bool IrlAgent::IncompleteRequest(const language::ParsedUtterance& u) const {
  if (u.intent != language::Intent::kCommand || u.verb.empty()) return false;
  const memory::SkillRecord* s = procedural_.Find(u.verb);
  return s && RequestArgs(u) < s->params.size();
}

bool IrlAgent::PointingAnswers(const std::string& text) const {
  const SceneObject* o = PointedObject();
  if (!o || !o->word.empty() || MayBeTakeBack(language::Lexicon::Words(text))) return false;
  int function_words = 0, unknown = 0;
  for (const language::Token& t : parser_.lexicon().Tokenize(text)) {
    if (!t.entry) ++unknown;
    else if (t.entry->pos == language::PartOfSpeech::kFunction) ++function_words;
    else return false;  // a word that says something else: a task, an object, an answer
  }
  return function_words > 0 && unknown <= 1;
}

bool IrlAgent::MayNameNewObject() const {
  if (scene_.empty()) return true;  // nothing seen yet: it may be anything
  return std::any_of(scene_.begin(), scene_.end(), [](const SceneObject& o) { return o.word.empty(); });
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
