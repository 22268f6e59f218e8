// Combining the hearings of one utterance (thesis 6.2.1, with a bound on repeats). When the
// agent did not understand an utterance it asks to repeat; the repeats are further hearings
// of the same words, each with its own STT errors and confidence. The words of the hearings
// are aligned position by position (only hearings with as many words as the latest one take
// part: a dropped word shifts the positions) and each position is graded:
//
//   sure      an in-vocabulary word heard in a hearing with confidence >= the threshold, or
//             the same word heard in two hearings (two recognitions agree; a word outside the
//             vocabulary heard twice is a new word, whose kind the agent then asks about);
//   doubtful  an in-vocabulary word heard once, below the confidence threshold;
//   lost      no hearing has an in-vocabulary word there.
//
// All positions sure: the merged words are understood. Otherwise the dialogue (dialogue.cc)
// asks to repeat, at most twice, then asks a targeted question: the word after the last
// sure word before the first lost position ("I did not get the word after 'give'"), or, with
// no lost position, a confirmation of the merged words ("Did you say 'give wrench'?").
#pragma once

#include <string>
#include <vector>

#include "agent/language/lexicon.h"

namespace irl::agent::language {

struct Hearing {
  std::vector<std::string> words;  // lower case, punctuation stripped (Lexicon::Words)
  double confidence = 1.0;         // STT confidence of the whole hearing
};

enum class SlotGrade { kSure, kDoubtful, kLost };

struct MergedHearing {
  std::vector<std::string> words;   // best word per position ("" where lost)
  std::vector<SlotGrade> grades;
  bool AllSure() const;
  int FirstLost() const;            // -1 if none
  // The last sure word before position `slot` ("" if none: the word asked for is the first).
  std::string AnchorBefore(int slot) const;
  std::string Text() const;         // the words joined by spaces (lost positions skipped)
};

// Merges the hearings (oldest first; the latest sets the number of positions). A hearing
// with a confidence below `min_confidence` (or NaN) counts as doubtful; one below
// `floor_confidence` gives no doubtful word (its words still count in the votes; NaN gives
// doubtful words only with a floor of 0).
MergedHearing MergeHearings(const Lexicon& lexicon, const std::vector<Hearing>& hearings, double min_confidence,
                            double floor_confidence = 0.0);

// The words of the merged hearing that are sure or doubtful, in order ("" if none).
std::string HeardText(const MergedHearing& m, bool with_doubtful);

}  // namespace irl::agent::language
