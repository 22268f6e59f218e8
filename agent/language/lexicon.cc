#include "agent/language/lexicon.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace irl::agent::language {

const char* PartOfSpeechName(PartOfSpeech pos) {
  switch (pos) {
    case PartOfSpeech::kVerb: return "verb";
    case PartOfSpeech::kNoun: return "noun";
    case PartOfSpeech::kPreposition: return "preposition";
    case PartOfSpeech::kYes: return "yes";
    case PartOfSpeech::kNo: return "no";
    case PartOfSpeech::kQuestion: return "question";
    case PartOfSpeech::kGoalMarker: return "goal";
    case PartOfSpeech::kFunction: return "function";
  }
  return "function";
}

Lexicon Lexicon::Workshop() {
  Lexicon l;
  using P = PartOfSpeech;
  // Tasks and actions (table 6.2 prior skills, the "give" task, paraphrases).
  for (const char* w : {"give", "hand me", "hand over", "pass", "pass me", "bring", "bring me", "fetch"})
    l.Add(w, P::kVerb, "give");
  for (const char* w : {"pickup", "pick up", "pick", "grasp", "grab", "take", "lift"}) l.Add(w, P::kVerb, "pickup");
  for (const char* w : {"putin", "put in", "put", "place", "drop", "release"}) l.Add(w, P::kVerb, "putin");
  for (const char* w : {"point", "look", "show"}) l.Add(w, P::kVerb, "look");
  l.Add("stop", P::kVerb, "stop");
  // Objects of the library (nouns; an object word is known to the vocabulary even before the
  // agent has learned what the object looks like: that is an "unknown object" impasse, not a
  // request to repeat).
  for (const char* w : {"screwdriver", "screwdrivers", "screw driver"}) l.Add(w, P::kNoun, "screwdriver");
  for (const char* w : {"wrench", "wrenches", "socket wrench", "ratchet", "spanner"}) l.Add(w, P::kNoun, "wrench");
  for (const char* w : {"pliers", "plier", "pincers"}) l.Add(w, P::kNoun, "pliers");
  for (const char* w : {"bulb", "bulbs", "light bulb", "lightbulb", "lamp"}) l.Add(w, P::kNoun, "bulb");
  for (const char* w : {"cup", "cups", "mug"}) l.Add(w, P::kNoun, "cup");
  for (const char* w : {"screw", "screws", "bolt"}) l.Add(w, P::kNoun, "screw");
  for (const char* w : {"hammer", "box", "tool", "object", "thing"}) l.Add(w, P::kNoun, w);
  // Locations and parts.
  for (const char* w : {"hand", "hands", "palm"}) l.Add(w, P::kNoun, "hand");
  for (const char* w : {"table", "workspace", "bench"}) l.Add(w, P::kNoun, "table");
  for (const char* w : {"handle", "head", "shaft", "foot", "glass", "body", "thread", "handles", "tip", "end", "other end"})
    l.Add(w, P::kNoun, w);
  l.Add("left", P::kNoun, "left");
  l.Add("right", P::kNoun, "right");
  // Relations.
  for (const char* w : {"in", "into", "inside"}) l.Add(w, P::kPreposition, "in");
  for (const char* w : {"on", "onto"}) l.Add(w, P::kPreposition, "on");
  l.Add("by", P::kPreposition, "by");
  // Answers and questions.
  for (const char* w : {"yes", "yeah", "yep", "correct", "ok", "okay", "sure"}) l.Add(w, P::kYes, "yes");
  for (const char* w : {"no", "nope", "wrong", "not"}) l.Add(w, P::kNo, "no");
  for (const char* w : {"why", "what", "how"}) l.Add(w, P::kQuestion, w);
  l.Add("goal", P::kGoalMarker, "goal");
  for (const char* w : {"the", "a", "an", "me", "my", "to", "is", "it", "please", "can", "you", "could",
                        "would", "i", "want", "need", "this", "that", "here", "now", "then", "of",
                        "are", "doing", "do", "and", "up", "over", "should", "be", "its", "your", "with"})
    l.Add(w, P::kFunction, w);
  return l;
}

void Lexicon::Add(const std::string& word, PartOfSpeech pos, const std::string& lemma) {
  entries_[word] = LexicalEntry{pos, lemma};
  const auto words = static_cast<std::size_t>(std::count(word.begin(), word.end(), ' ') + 1);
  max_words_ = std::max(max_words_, words);
}

std::optional<LexicalEntry> Lexicon::Find(const std::string& word) const {
  const auto it = entries_.find(word);
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Lexicon::Words(const std::string& text) {
  std::string clean;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '\'' || c == '-') clean += static_cast<char>(std::tolower(c));
    else clean += ' ';
  }
  std::vector<std::string> words;
  std::istringstream in(clean);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool Lexicon::KnowsWord(const std::string& word) const {
  if (word.empty()) return false;
  if (entries_.count(word)) return true;
  for (const auto& [entry, e] : entries_) {
    std::istringstream in(entry);
    for (std::string w; in >> w;) {
      if (w == word) return true;
    }
  }
  return false;
}

std::vector<Token> Lexicon::Tokenize(const std::string& text) const {
  const std::vector<std::string> words = Words(text);
  std::vector<Token> tokens;
  for (std::size_t i = 0; i < words.size();) {
    std::size_t matched = 0;
    std::optional<LexicalEntry> entry;
    std::string surface;
    for (std::size_t n = std::min(max_words_, words.size() - i); n >= 1; --n) {
      std::string phrase = words[i];
      for (std::size_t k = 1; k < n; ++k) phrase += " " + words[i + k];
      if (auto e = Find(phrase)) {
        matched = n;
        entry = e;
        surface = phrase;
        break;
      }
    }
    if (matched == 0) {
      tokens.push_back({words[i], std::nullopt});
      ++i;
    } else {
      tokens.push_back({surface, entry});
      i += matched;
    }
  }
  return tokens;
}

std::vector<std::string> Lexicon::Lemmas(PartOfSpeech pos) const {
  std::set<std::string> s;
  for (const auto& [word, e] : entries_) {
    if (e.pos == pos) s.insert(e.lemma);
  }
  return {s.begin(), s.end()};
}

}  // namespace irl::agent::language
