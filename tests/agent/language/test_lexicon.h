// The lexicons of the language tests: the prior vocabulary (assets/agent/vocabulary.json), and
// that vocabulary with the words give_h1_h2 teaches (give, screwdriver, wrench), as the agent
// adds them from its semantic memory.
#pragma once

#include "agent/language/lexicon.h"
#include "tests/support/build_paths.h"

namespace irl::agent::language {

inline Lexicon PriorLexicon() { return Lexicon::Load(irl::test_support::AssetsDir() + "/agent/vocabulary.json"); }

inline Lexicon TaughtLexicon() {
  Lexicon l = PriorLexicon();
  l.Add("give", PartOfSpeech::kVerb, "give");
  l.Add("screwdriver", PartOfSpeech::kNoun, "screwdriver");
  l.Add("wrench", PartOfSpeech::kNoun, "wrench");
  return l;
}

}  // namespace irl::agent::language
