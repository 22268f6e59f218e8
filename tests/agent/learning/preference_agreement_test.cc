// The agreement of a known preference's map with a new demonstration
// (agent/learning/preference_agreement.h), on a hand-made bar: the left half authorised, the
// right half prohibited.
#include <gtest/gtest.h>

#include <stdexcept>

#include "agent/learning/preference_agreement.h"

namespace irl::agent::learning {
namespace {

constexpr int kN = 16;

// Object = rows 6..9, cols 2..13; labels: cols 2..7 authorised, cols 8..13 prohibited.
struct Bar {
  ShapeImage shape;
  LabelMap labels;
  Bar() {
    shape.size = kN;
    shape.pixels.assign(kN * kN, 0);
    labels.size = kN;
    labels.labels.assign(kN * kN, 0);
    for (int r = 6; r <= 9; ++r) {
      for (int c = 2; c <= 13; ++c) {
        shape.pixels[r * kN + c] = 1;
        labels.labels[r * kN + c] = c <= 7 ? 1 : -1;
      }
    }
  }
};

// G = left on cols <= 7 of the object, right on the others, table -1.
GraspMap Map(float left, float right) {
  GraspMap g;
  g.size = kN;
  g.values.assign(kN * kN, -1.0f);
  for (int r = 6; r <= 9; ++r) {
    for (int c = 2; c <= 13; ++c) g.values[r * kN + c] = c <= 7 ? left : right;
  }
  return g;
}

TEST(PreferenceAgreement, TheSamePreferenceAgrees) {
  const Bar b;
  const PreferenceAgreement a = ComparePreference(Map(0.8f, -0.6f), b.shape, b.labels);
  EXPECT_EQ(a.authorised_px, 24);
  EXPECT_EQ(a.prohibited_px, 24);
  EXPECT_NEAR(a.authorised_mean, 0.8, 1e-6);
  EXPECT_NEAR(a.prohibited_mean, -0.6, 1e-6);
  EXPECT_NEAR(a.score, 0.7, 1e-6);
  EXPECT_TRUE(a.argmax_authorised);
  EXPECT_TRUE(a.agrees);
}

TEST(PreferenceAgreement, TheOppositePreferenceDisagrees) {
  const Bar b;
  const PreferenceAgreement a = ComparePreference(Map(-0.8f, 0.8f), b.shape, b.labels);
  EXPECT_NEAR(a.score, -0.8, 1e-6);
  EXPECT_FALSE(a.argmax_authorised);
  EXPECT_FALSE(a.agrees);
}

TEST(PreferenceAgreement, AWeakMapIsBelowTheThreshold) {
  const Bar b;
  // Right side up, but the contrast is too low: score 0.2 < 0.25.
  const PreferenceAgreement a = ComparePreference(Map(0.2f, -0.2f), b.shape, b.labels);
  EXPECT_NEAR(a.score, 0.2, 1e-6);
  EXPECT_TRUE(a.argmax_authorised);
  EXPECT_FALSE(a.agrees);
  EXPECT_TRUE(ComparePreference(Map(0.2f, -0.2f), b.shape, b.labels, 0.15).agrees);
  EXPECT_TRUE(ComparePreference(Map(0.25f, -0.25f), b.shape, b.labels).agrees) << "the threshold itself agrees";
}

TEST(PreferenceAgreement, AHighScoreWhoseGraspIsProhibitedDisagrees) {
  const Bar b;
  GraspMap g = Map(0.9f, -0.9f);
  g.values[8 * kN + 12] = 1.0f;  // the network's best pixel is on the prohibited half
  const PreferenceAgreement a = ComparePreference(g, b.shape, b.labels);
  EXPECT_GT(a.score, 0.85);
  EXPECT_FALSE(a.argmax_authorised);
  EXPECT_FALSE(a.agrees);
}

TEST(PreferenceAgreement, WithoutProhibitedPixelsTheAuthorisedMeanDecides) {
  Bar b;
  for (auto& l : b.labels.labels) l = l == -1 ? 0 : l;
  const PreferenceAgreement a = ComparePreference(Map(0.6f, 0.2f), b.shape, b.labels);
  EXPECT_EQ(a.prohibited_px, 0);
  EXPECT_NEAR(a.score, 0.6, 1e-6);
  EXPECT_TRUE(a.agrees);
}

TEST(PreferenceAgreement, NothingAuthorisedNeverAgrees) {
  Bar b;
  for (auto& l : b.labels.labels) l = l == 1 ? 0 : l;
  const PreferenceAgreement a = ComparePreference(Map(1.0f, -1.0f), b.shape, b.labels);
  EXPECT_EQ(a.authorised_px, 0);
  EXPECT_FALSE(a.agrees);
}

TEST(PreferenceAgreement, SizesMustMatch) {
  const Bar b;
  GraspMap g = Map(1.0f, -1.0f);
  g.size = 8;
  g.values.resize(64);
  EXPECT_THROW(ComparePreference(g, b.shape, b.labels), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::learning
