#include "agent/language/utterance_parser.h"

#include <cstdio>
#include <set>

namespace irl::agent::language {

const char* IntentName(Intent intent) {
  switch (intent) {
    case Intent::kCommand: return "command";
    case Intent::kGoalStatement: return "goal";
    case Intent::kYes: return "yes";
    case Intent::kNo: return "no";
    case Intent::kWhy: return "why";
    case Intent::kWhat: return "what";
    case Intent::kHow: return "how";
    case Intent::kInformation: return "information";
    case Intent::kRepeat: return "repeat";
  }
  return "repeat";
}

bool IsPartWord(const std::string& w) {
  static const std::set<std::string> parts = {"handle", "handles", "head", "shaft", "foot", "glass",
                                              "body", "thread", "tip", "end", "other end"};
  return parts.count(w) > 0;
}

bool IsLocationWord(const std::string& w) { return w == "hand" || w == "table" || w == "bin"; }

bool IsSideWord(const std::string& w) { return w == "left" || w == "right"; }

UtteranceParser::UtteranceParser(Lexicon lexicon, ParserOptions options)
    : lexicon_(std::move(lexicon)), options_(options) {}

ParsedUtterance UtteranceParser::Parse(const io::Speech& speech) const {
  return Parse(speech.text, speech.confidence);
}

ParsedUtterance UtteranceParser::Parse(const std::string& text, double confidence) const {
  return ParseTokens(text, confidence, false);
}

ParsedUtterance UtteranceParser::ParseOpen(const std::string& text, double confidence) const {
  return ParseTokens(text, confidence, true);
}

ParsedUtterance UtteranceParser::ParseTokens(const std::string& text, double confidence, bool open) const {
  ParsedUtterance p;
  p.text = text;
  p.confidence = confidence;
  if (!(confidence >= options_.min_confidence)) {  // also catches NaN
    char buf[96];
    std::snprintf(buf, sizeof(buf), "speech confidence %.2f below %.2f", confidence, options_.min_confidence);
    p.repeat_reason = buf;
    return p;
  }
  const std::vector<Token> tokens = lexicon_.Tokenize(text);
  for (const Token& t : tokens) {
    if (!t.entry) p.unknown_words.push_back(t.surface);
  }
  if (!p.unknown_words.empty() && !open) {
    p.repeat_reason = "word(s) outside the domain vocabulary:";
    for (const auto& w : p.unknown_words) p.repeat_reason += " '" + w + "'";
    return p;
  }
  bool goal = false, yes = false, no = false, after_by = false;
  std::string question;
  for (const Token& t : tokens) {
    if (!t.entry) {  // open: an unknown word is an object word where it stands
      p.objects.push_back(t.surface);
      continue;
    }
    const LexicalEntry& e = *t.entry;
    switch (e.pos) {
      case PartOfSpeech::kVerb:
        if (p.verb.empty()) p.verb = e.lemma;
        break;
      case PartOfSpeech::kNoun:
        if (IsPartWord(e.lemma) && (after_by || !p.objects.empty())) p.part = e.lemma;
        else if (IsSideWord(e.lemma)) p.side = e.lemma;
        else if (IsLocationWord(e.lemma)) p.location = e.lemma;
        else if (IsPartWord(e.lemma)) p.part = e.lemma;
        else p.objects.push_back(e.lemma);
        break;
      case PartOfSpeech::kPreposition:
        if (e.lemma == "by") {
          after_by = true;
        } else if (p.relation.empty()) {
          p.relation = e.lemma;
          if (!p.objects.empty()) p.goal_object = p.objects.back();
        }
        break;
      case PartOfSpeech::kYes: yes = true; break;
      case PartOfSpeech::kNo: no = true; break;
      case PartOfSpeech::kQuestion:
        if (question.empty()) question = e.lemma;
        break;
      case PartOfSpeech::kGoalMarker: goal = true; break;
      case PartOfSpeech::kKind:
        if (p.kind.empty()) p.kind = e.lemma;
        break;
      case PartOfSpeech::kFunction: break;
    }
  }
  if (!question.empty()) {
    p.intent = question == "why" ? Intent::kWhy : question == "what" ? Intent::kWhat : Intent::kHow;
  } else if (goal) {
    if (p.objects.empty() || p.relation.empty() || p.location.empty()) {
      p.intent = Intent::kRepeat;
      p.repeat_reason = "a goal needs an object, a relation and a location (\"the goal is screwdriver in hand\")";
    } else {
      p.intent = Intent::kGoalStatement;
      if (p.goal_object.empty()) p.goal_object = p.objects[0];
    }
  } else if (!p.verb.empty()) {
    p.intent = Intent::kCommand;
  } else if (yes != no) {
    p.intent = yes ? Intent::kYes : Intent::kNo;
  } else if (!p.objects.empty() || !p.part.empty() || !p.side.empty() || !p.location.empty() || !p.kind.empty()) {
    p.intent = Intent::kInformation;
  } else {
    p.intent = Intent::kRepeat;
    p.repeat_reason = tokens.empty() ? "nothing was said" : "no task, object or answer was recognised";
  }
  return p;
}

}  // namespace irl::agent::language
