// Tests of agent/knowledge/object_appearance.h: the recognition distance and its scales
// (colour / 40 RMS per channel, height / 15 mm, length and width / 20 % with a 2 cm floor).
#include "agent/knowledge/object_appearance.h"

#include <gtest/gtest.h>

#include <cmath>

namespace irl::agent::knowledge {
namespace {

ObjectAppearance Screwdriver() {
  ObjectAppearance a;
  a.mean_rgb = {190, 60, 55};
  a.height_m = 0.025;
  a.length_m = 0.20;
  a.width_m = 0.03;
  return a;
}

TEST(ObjectAppearance, IdenticalIsZeroAndDistanceIsSymmetric) {
  const ObjectAppearance a = Screwdriver();
  EXPECT_EQ(AppearanceDistance(a, a), 0.0);
  ObjectAppearance b = a;
  b.mean_rgb = {100, 100, 100};
  b.height_m = 0.018;
  b.length_m = 0.16;
  b.width_m = 0.036;
  EXPECT_GT(AppearanceDistance(a, b), kRecognitionThreshold);
  EXPECT_DOUBLE_EQ(AppearanceDistance(a, b), AppearanceDistance(b, a));
}

TEST(ObjectAppearance, EachFeatureHasItsScale) {
  const ObjectAppearance a = Screwdriver();
  ObjectAppearance b = a;
  b.mean_rgb = {a.mean_rgb[0] + 40, a.mean_rgb[1] - 40, a.mean_rgb[2] + 40};  // RMS 40
  EXPECT_NEAR(AppearanceDistance(a, b), 1.0, 1e-12);
  b = a;
  b.mean_rgb[0] += 40.0 * std::sqrt(3.0);  // one channel, same RMS
  EXPECT_NEAR(AppearanceDistance(a, b), 1.0, 1e-12);
  b = a;
  b.height_m += 0.015;
  EXPECT_NEAR(AppearanceDistance(a, b), 1.0, 1e-12);
  b = a;
  b.length_m = 0.25;  // 20 % of the larger length (0.25) is 0.05
  EXPECT_NEAR(AppearanceDistance(a, b), 1.0, 1e-12);
  b = a;
  b.width_m = 0.05;  // 20 % of 0.05 is 0.01; the difference 0.02 is two scales
  EXPECT_NEAR(AppearanceDistance(a, b), 2.0, 1e-12);
}

TEST(ObjectAppearance, SmallSizesUseTheTwoCentimetreFloor) {
  ObjectAppearance a, b;
  a.width_m = 0.010;
  b.width_m = 0.014;  // 0.004 / (0.2 * 0.02)
  EXPECT_NEAR(AppearanceDistance(a, b), 1.0, 1e-12);
  a.width_m = b.width_m = 0.0;
  a.length_m = 0.0;
  b.length_m = 0.002;  // 0.002 / 0.004
  EXPECT_NEAR(AppearanceDistance(a, b), 0.5, 1e-12);
}

TEST(ObjectAppearance, FeaturesCombineAsAEuclideanNorm) {
  const ObjectAppearance a = Screwdriver();
  ObjectAppearance b = a;
  b.height_m += 0.015 * 3;           // 3
  b.mean_rgb[1] += 40.0 * 4 * std::sqrt(3.0);  // 4
  EXPECT_NEAR(AppearanceDistance(a, b), 5.0, 1e-9);
}

TEST(ObjectAppearance, ASlightlyDifferentViewIsRecognised) {
  const ObjectAppearance a = Screwdriver();
  ObjectAppearance b = a;
  b.mean_rgb = {185, 64, 58};
  b.height_m = 0.027;
  b.length_m = 0.195;
  b.width_m = 0.029;
  EXPECT_LT(AppearanceDistance(a, b), kRecognitionThreshold);
}

}  // namespace
}  // namespace irl::agent::knowledge
