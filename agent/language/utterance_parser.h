// Semantic analysis of operator speech (thesis 6.2.1, 3.1): a recognised utterance (text +
// STT confidence) becomes an intent with grounded-to-be symbols. Assumes simple sentences,
// as the thesis does: verbs, nouns and prepositions carry the meaning.
//
//   "give screwdriver", "can you hand me the screwdriver please" -> command give(screwdriver)
//   "the goal is screwdriver in hand"                            -> goal In(screwdriver, hand)
//   "pickup screwdriver", "pick up the screwdriver"              -> command pickup(screwdriver)
//   "putin hand", "put it in my hand"                            -> command putin(hand)
//   "yes" / "no" / "why" / "what" / "how"                        -> answers and questions
//   "a task, the goal is screwdriver in hand", "an object, this is the driver"
//                                                                -> a kind ("task" / "object")
//   a word outside the domain vocabulary, or a confidence below the threshold -> repeat
//
// ParseOpen reads a confident hearing whose words the vocabulary does not all know, for the
// words people teach: each unknown word is taken as a content word in its place (an object
// argument after a known verb, the object of a goal statement, or, with no known verb, a word
// whose kind the agent must ask: agent/cognition/word_learning.cc).
#pragma once

#include <string>
#include <vector>

#include "agent/language/lexicon.h"
#include "sim/io/types.h"

namespace irl::agent::language {

enum class Intent {
  kCommand,        // a verb: a task request or a procedure step (the IRL process decides)
  kGoalStatement,  // "the goal is <object> <relation> <location>"
  kYes,
  kNo,
  kWhy,
  kWhat,
  kHow,
  kInformation,    // nouns only: "the screwdriver", "right", "by the head"
  kRepeat,         // not understood: ask the operator to repeat
};

const char* IntentName(Intent intent);

struct ParsedUtterance {
  Intent intent = Intent::kRepeat;
  std::string verb;                  // lemma: give, pickup, putin, look, stop
  std::vector<std::string> objects;  // object lemmas in order
  // A goal statement's object: the object word just before the relation ("the goal is
  // screwdriver in hand"; "the goal crew screwdriver in hand": screwdriver), else the first.
  std::string goal_object;
  std::string relation;              // preposition lemma: in, on
  std::string location;              // hand, table
  std::string side;                  // left, right (a hand side or a dominant hand)
  std::string part;                  // an object part: "by the handle" -> handle
  std::string kind;                  // "task" or "object": the kind words of the answer
  std::vector<std::string> unknown_words;
  std::string repeat_reason;         // why kRepeat was chosen
  std::string text;                  // the utterance as heard
  double confidence = 1.0;
};

struct ParserOptions {
  double min_confidence = 0.6;  // below this the agent asks to repeat (STT confidence)
  // Below min_confidence but at least this, a hearing is still taken when its words in the
  // vocabulary make what the dialogue expects (a complete answer to the question just asked,
  // or a complete request of known words: agent/cognition/speech_repair.cc). Below it, never.
  double context_min_confidence = 0.4;
};

class UtteranceParser {
 public:
  explicit UtteranceParser(Lexicon lexicon, ParserOptions options = {});
  ParsedUtterance Parse(const io::Speech& speech) const;
  ParsedUtterance Parse(const std::string& text, double confidence = 1.0) const;
  // As Parse, but a word outside the vocabulary is kept as an object word where it stands
  // (listed in unknown_words too) instead of making the hearing a repeat. Low confidence still
  // asks to repeat.
  ParsedUtterance ParseOpen(const std::string& text, double confidence = 1.0) const;
  const Lexicon& lexicon() const { return lexicon_; }

 private:
  ParsedUtterance ParseTokens(const std::string& text, double confidence, bool open) const;
  Lexicon lexicon_;
  ParserOptions options_;
};

// Object parts and locations among the nouns of the workshop lexicon.
bool IsPartWord(const std::string& lemma);
bool IsLocationWord(const std::string& lemma);
bool IsSideWord(const std::string& lemma);

}  // namespace irl::agent::language
