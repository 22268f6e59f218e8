// The domain vocabulary (thesis 6.2.1): the "predefined base of written words" against which
// recognised speech is checked. Each word has a part of speech (thesis 3.1: verbs -> tasks and
// actions, nouns -> objects and locations, prepositions -> relations) and a canonical lemma,
// so that paraphrases ("pick up", "put it in") map to the same symbols.
//
// The prior vocabulary is data: assets/agent/vocabulary.json (format below, read by
// Lexicon::FromJson), holding only function words, answers, question words and the prior
// knowledge of thesis table 6.2 (the skills pickup and putin, the locations they take, object
// parts and hand sides). The words people teach (task words from the goal they are taught with,
// object words from pointing, synonyms) live in the semantic memory and are added on top of it
// by the agent (agent/cognition/vocabulary.cc):
//
//   {"format": "irlbench-vocabulary", "version": 1, "description": "...",
//    "entries": [{"pos": "verb", "lemma": "pickup", "words": ["pickup", "pick up", ...]}, ...]}
//
// pos is a PartOfSpeechName; a function entry's lemma may be "" (each word is its own lemma).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::agent::language {

enum class PartOfSpeech {
  kVerb,         // a task or an action: give, pickup, putin, ...
  kNoun,         // an object or a location: screwdriver, hand, ...
  kPreposition,  // a relation: in, on, ...
  kYes,
  kNo,
  kQuestion,     // why, what, how
  kGoalMarker,   // "goal": introduces a goal statement
  kKind,         // "task", "object": the answer to "is it a task or an object?"
  kFunction,     // words that carry no symbol here: the, a, me, please, is, ...
};

const char* PartOfSpeechName(PartOfSpeech pos);
std::optional<PartOfSpeech> PartOfSpeechFromName(const std::string& name);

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
  // The vocabulary document (format above). Throws io::JsonInputError (sim/io/json_path.h:
  // the key path, what is wrong; `file` as given) on a malformed one.
  static Lexicon FromJson(const nlohmann::json& doc, const std::string& file = "");
  // Reads and parses the file; io::JsonInputError naming it if it cannot be read or is malformed.
  static Lexicon Load(const std::string& file);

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
