// The domain vocabulary (thesis 6.2.1): the "predefined base of written words" against which
// recognised speech is checked. A word outside it, or a low STT confidence, makes the agent
// ask the operator to repeat. Each word has a part of speech (thesis 3.1: verbs -> tasks and
// actions, nouns -> objects and locations, prepositions -> relations) and a canonical lemma,
// so that paraphrases ("hand me", "pick up", "put it in") map to the same symbols.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace irl::agent::language {

enum class PartOfSpeech {
  kVerb,         // a task or an action: give, pickup, putin, ...
  kNoun,         // an object or a location: screwdriver, hand, ...
  kPreposition,  // a relation: in, on, ...
  kYes,
  kNo,
  kQuestion,     // why, what, how
  kGoalMarker,   // "goal": introduces a goal statement
  kFunction,     // words that carry no symbol here: the, a, me, please, is, ...
};

const char* PartOfSpeechName(PartOfSpeech pos);

struct LexicalEntry {
  PartOfSpeech pos = PartOfSpeech::kFunction;
  std::string lemma;  // canonical symbol, e.g. "pickup" for "pick up", "hand" for "hands"
};

// A token of an utterance after lexical analysis.
struct Token {
  std::string surface;  // as heard (lower case), e.g. "pick up"
  std::optional<LexicalEntry> entry;  // empty: outside the domain vocabulary
};

class Lexicon {
 public:
  // The workshop domain of the thesis: tasks, the tool library, body parts, relations.
  static Lexicon Workshop();

  void Add(const std::string& word, PartOfSpeech pos, const std::string& lemma);
  // Multi-word entries ("pick up", "hand me", "put in") are matched longest first.
  std::optional<LexicalEntry> Find(const std::string& word) const;
  // Lower-cases, strips punctuation and splits on spaces.
  static std::vector<std::string> Words(const std::string& text);
  // The word is an entry or one word of a multi-word entry ("pick" of "pick up").
  bool KnowsWord(const std::string& word) const;
  // Words(), then matches multi-word entries.
  std::vector<Token> Tokenize(const std::string& text) const;
  std::vector<std::string> Lemmas(PartOfSpeech pos) const;  // sorted, unique

 private:
  std::map<std::string, LexicalEntry> entries_;
  std::size_t max_words_ = 1;  // longest entry, in words
};

}  // namespace irl::agent::language
