#include "agent/language/lexicon.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/io/json_path.h"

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
    case PartOfSpeech::kKind: return "kind";
    case PartOfSpeech::kFunction: return "function";
  }
  return "function";
}

std::optional<PartOfSpeech> PartOfSpeechFromName(const std::string& name) {
  for (PartOfSpeech p : {PartOfSpeech::kVerb, PartOfSpeech::kNoun, PartOfSpeech::kPreposition, PartOfSpeech::kYes,
                         PartOfSpeech::kNo, PartOfSpeech::kQuestion, PartOfSpeech::kGoalMarker, PartOfSpeech::kKind,
                         PartOfSpeech::kFunction}) {
    if (name == PartOfSpeechName(p)) return p;
  }
  return std::nullopt;
}

Lexicon Lexicon::FromJson(const nlohmann::json& doc, const std::string& file) {
  const auto fail = [&](const std::string& path, const std::string& what) {
    throw io::JsonInputError(file, path, what);
  };
  const auto string_at = [&](const nlohmann::json& o, const std::string& key, const std::string& path) {
    if (!o.contains(key)) fail(io::JsonPathKey(path, key), "missing");
    if (!o[key].is_string()) fail(io::JsonPathKey(path, key), "expected a string");
    return o[key].get<std::string>();
  };
  const auto keys = [&](const nlohmann::json& o, std::initializer_list<const char*> allowed, const std::string& path) {
    if (!o.is_object()) fail(path, "expected an object");
    for (const auto& [k, v] : o.items()) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || k == a;
      if (!ok) fail(io::JsonPathKey(path, k), "unknown key");
    }
  };
  keys(doc, {"format", "version", "description", "entries"}, "");
  if (string_at(doc, "format", "") != "irlbench-vocabulary") fail("format", "expected \"irlbench-vocabulary\"");
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<long long>() != 1) {
    fail("version", "expected 1");
  }
  if (!doc.contains("entries") || !doc["entries"].is_array()) fail("entries", "expected an array");
  Lexicon l;
  const nlohmann::json& entries = doc["entries"];
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string path = io::JsonPathIndex("entries", i);
    const nlohmann::json& e = entries[i];
    keys(e, {"pos", "lemma", "words"}, path);
    const std::string pos_name = string_at(e, "pos", path);
    const std::optional<PartOfSpeech> pos = PartOfSpeechFromName(pos_name);
    if (!pos) fail(io::JsonPathKey(path, "pos"), "unknown part of speech \"" + pos_name + "\"");
    const std::string lemma = string_at(e, "lemma", path);
    if (lemma.empty() && *pos != PartOfSpeech::kFunction) fail(io::JsonPathKey(path, "lemma"), "empty");
    const std::string wpath = io::JsonPathKey(path, "words");
    if (!e.contains("words") || !e["words"].is_array() || e["words"].empty()) fail(wpath, "expected a non-empty array");
    for (std::size_t k = 0; k < e["words"].size(); ++k) {
      const nlohmann::json& w = e["words"][k];
      if (!w.is_string()) fail(io::JsonPathIndex(wpath, k), "expected a string");
      const std::string word = w.get<std::string>();
      std::string joined;
      for (const std::string& part : Words(word)) joined += (joined.empty() ? "" : " ") + part;
      if (joined.empty() || joined != word) {
        fail(io::JsonPathIndex(wpath, k), "expected lower-case words separated by single spaces, found \"" + word + "\"");
      }
      if (l.Find(word)) fail(io::JsonPathIndex(wpath, k), "\"" + word + "\" is listed twice");
      l.Add(word, *pos, lemma.empty() ? word : lemma);
    }
  }
  return l;
}

Lexicon Lexicon::Load(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw io::JsonInputError(file, "", "cannot be read");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw io::JsonInputError(file, "", std::string("not JSON: ") + e.what());
  }
  return FromJson(doc, file);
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
