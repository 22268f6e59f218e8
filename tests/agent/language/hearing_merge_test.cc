// Merging the hearings of one utterance (agent/language/hearing_merge.h): sure, doubtful and
// lost positions, agreement of two low-confidence hearings, the anchor of a targeted question.
#include "agent/language/hearing_merge.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/agent/language/test_lexicon.h"

namespace irl::agent::language {
namespace {

constexpr double kMin = 0.6;

Hearing H(const std::string& text, double confidence) { return {Lexicon::Words(text), confidence}; }

TEST(HearingMerge, AConfidentHearingOfKnownWordsIsSure) {
  const MergedHearing m = MergeHearings(TaughtLexicon(), {H("give screwdriver", 0.9)}, kMin);
  EXPECT_TRUE(m.AllSure());
  EXPECT_EQ(m.Text(), "give screwdriver");
}

TEST(HearingMerge, AWordOutsideTheVocabularyIsLostAndAnotherHearingFillsIt) {
  const Lexicon l = TaughtLexicon();
  const MergedHearing one = MergeHearings(l, {H("give drive", 0.9)}, kMin);
  EXPECT_FALSE(one.AllSure());
  EXPECT_EQ(one.FirstLost(), 1);
  EXPECT_EQ(one.AnchorBefore(1), "give");
  const MergedHearing two = MergeHearings(l, {H("give drive", 0.9), H("river screwdriver", 0.8)}, kMin);
  EXPECT_TRUE(two.AllSure());
  EXPECT_EQ(two.Text(), "give screwdriver");
}

TEST(HearingMerge, TwoLowConfidenceHearingsThatAgreeAreSureOneAloneIsDoubtful) {
  const Lexicon l = TaughtLexicon();
  const MergedHearing one = MergeHearings(l, {H("pickup screwdriver", 0.5)}, kMin);
  EXPECT_EQ(one.FirstLost(), -1);
  EXPECT_FALSE(one.AllSure());
  EXPECT_EQ(one.grades[0], SlotGrade::kDoubtful);
  const MergedHearing two = MergeHearings(l, {H("pickup screwdriver", 0.5), H("pickup screwdriver", 0.55)}, kMin);
  EXPECT_TRUE(two.AllSure());
  // NaN confidence is doubtful, never sure.
  const MergedHearing nan = MergeHearings(l, {H("pickup screwdriver", std::nan(""))}, kMin);
  EXPECT_FALSE(nan.AllSure());
}

TEST(HearingMerge, AWordOutsideTheVocabularyHeardTwiceIsSure) {
  const Lexicon l = TaughtLexicon();
  // A new word (deliver) heard alike in two hearings is a word, not noise; heard once it is lost.
  const MergedHearing once = MergeHearings(l, {H("deliver wrench", 0.5)}, kMin);
  EXPECT_EQ(once.FirstLost(), 0);
  const MergedHearing twice = MergeHearings(l, {H("deliver wrench", 0.5), H("deliver wrench", 0.4)}, kMin);
  EXPECT_TRUE(twice.AllSure());
  EXPECT_EQ(twice.Text(), "deliver wrench");
  // Two different noise words at one position agree on nothing.
  EXPECT_EQ(MergeHearings(l, {H("crew wrench", 0.9), H("gift wrench", 0.9)}, kMin).FirstLost(), 0);
}

TEST(HearingMerge, OnlyHearingsAsLongAsTheLatestTakePart) {
  const Lexicon l = TaughtLexicon();
  // The first hearing lost a word: its positions do not line up with the latest one's.
  const MergedHearing m = MergeHearings(l, {H("give", 0.9), H("crew wrench", 0.9)}, kMin);
  EXPECT_EQ(m.FirstLost(), 0);
  EXPECT_EQ(m.AnchorBefore(0), "");
  EXPECT_EQ(m.Text(), "wrench");
}

TEST(HearingMerge, WordsOfMultiWordEntriesAreKnown) {
  const Lexicon l = TaughtLexicon();
  EXPECT_TRUE(l.KnowsWord("pick"));
  EXPECT_TRUE(l.KnowsWord("other"));  // of "other end"
  EXPECT_FALSE(l.KnowsWord("hammock"));
  EXPECT_FALSE(l.KnowsWord(""));
  EXPECT_EQ(Lexicon::Words("Give, the Wrench!"), (std::vector<std::string>{"give", "the", "wrench"}));
}

TEST(HearingMerge, BelowTheFloorAHearingGivesNoDoubtfulWord) {
  const Lexicon l = TaughtLexicon();
  const MergedHearing above = MergeHearings(l, {H("give crew", 0.5)}, kMin, 0.4);
  EXPECT_EQ(above.grades[0], SlotGrade::kDoubtful);
  EXPECT_EQ(above.grades[1], SlotGrade::kLost);
  const MergedHearing below = MergeHearings(l, {H("give crew", 0.3)}, kMin, 0.4);
  EXPECT_EQ(below.grades[0], SlotGrade::kLost);
  // Its words still vote: two hearings below the floor that agree are sure.
  const MergedHearing agree = MergeHearings(l, {H("give wrench", 0.3), H("give wrench", 0.35)}, kMin, 0.4);
  EXPECT_TRUE(agree.AllSure());
  // NaN is doubtful only without a floor.
  EXPECT_EQ(MergeHearings(l, {H("give", std::nan(""))}, kMin, 0.4).grades[0], SlotGrade::kLost);
  EXPECT_EQ(MergeHearings(l, {H("give", std::nan(""))}, kMin).grades[0], SlotGrade::kDoubtful);
}

TEST(HearingMerge, HeardTextTakesTheSureWordsThenTheDoubtfulOnes) {
  const Lexicon l = TaughtLexicon();
  // "give" sure in the first hearing, "screwdriver" doubtful in the second (below 0.6), "crew" lost.
  const MergedHearing m = MergeHearings(l, {H("give crew river", 0.9), H("drive screwdriver french", 0.5)}, kMin, 0.4);
  EXPECT_EQ(HeardText(m, false), "give");
  EXPECT_EQ(HeardText(m, true), "give screwdriver");
  EXPECT_EQ(HeardText(MergedHearing{}, true), "");
}

}  // namespace
}  // namespace irl::agent::language
