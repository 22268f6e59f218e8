// Shape, label map, augmentation and loss of agent/learning/affordance_learner.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/synthetic_shapes.h"

namespace irl::agent::learning {
namespace {

// 32 x 32 crop, 1 mm per pixel, object = rectangle cols 4..27, rows 12..19.
ShapeImage Bar(int stride = 1, int origin_u = 0, int origin_v = 0) {
  ShapeImage s;
  s.size = 32;
  s.stride = stride;
  s.origin_u = origin_u;
  s.origin_v = origin_v;
  s.metres_per_px = 0.001;
  s.pixels.assign(32 * 32, 0);
  for (int r = 12; r <= 19; ++r)
    for (int c = 4; c <= 27; ++c) s.pixels[r * 32 + c] = 1;
  return s;
}

TEST(LabelMap, ObjectPixelsWithinRadiusOfTheFingertipSegment) {
  const ShapeImage s = Bar();
  FingertipGesture g;
  g.thumb_px = {10, 10};  // above the bar
  g.index_px = {10, 22};  // below it: the segment crosses the bar at column 10
  LabelOptions o;
  o.radius_m = 0.002;  // 2 px
  const LabelMap m = MakeLabelMap(s, {g}, o);
  EXPECT_EQ(m.Count(1), 5 * 8);  // columns 8..12, rows 12..19
  EXPECT_EQ(m.Count(-1), 0);
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 32; ++c) {
      const bool expect = s.at(c, r) && std::abs(c - 10) <= 2;
      EXPECT_EQ(m.at(c, r), expect ? 1 : 0) << c << "," << r;
    }
  // Table pixels inside the band (rows 10, 11, 20..22 at column 10) stay 0.
  EXPECT_EQ(m.at(10, 10), 0);
  EXPECT_EQ(m.at(10, 21), 0);
}

TEST(LabelMap, ProhibitedWinsOnOverlapAndSegmentEndsAreCapped) {
  const ShapeImage s = Bar();
  FingertipGesture a;
  a.thumb_px = {10, 10};
  a.index_px = {10, 22};
  FingertipGesture p;
  p.thumb_px = {13, 10};
  p.index_px = {13, 22};
  p.authorised = false;
  LabelOptions o;
  o.radius_m = 0.002;
  const LabelMap m = MakeLabelMap(s, {a, p}, o);
  EXPECT_EQ(m.at(8, 15), 1);
  EXPECT_EQ(m.at(10, 15), 1);   // |10 - 13| = 3 > 2: authorised only
  EXPECT_EQ(m.at(11, 15), -1);  // in both bands: prohibited
  EXPECT_EQ(m.at(15, 15), -1);
  EXPECT_EQ(m.at(16, 15), 0);
  // A short segment (both fingertips above the bar's top edge) labels only pixels within r of it.
  FingertipGesture q;
  q.thumb_px = {20, 8};
  q.index_px = {24, 8};
  o.radius_m = 0.0045;  // reaches rows <= 12
  const LabelMap m2 = MakeLabelMap(s, {q}, o);
  EXPECT_EQ(m2.at(22, 12), 1);
  EXPECT_EQ(m2.at(22, 13), 0);
  EXPECT_EQ(m2.at(17, 12), 0);  // beyond the segment's end: distance sqrt(9 + 16) = 5 > 4.5
}

TEST(LabelMap, FingertipsInFullImagePixelsAreMappedThroughTheCrop) {
  // Stride 3, origin (100, 50): crop pixel (c, r) has its centre at (101 + 3c, 51 + 3r).
  const ShapeImage s = Bar(3, 100, 50);
  EXPECT_NEAR(s.CropToImage(10, 15).x(), 131.0, 1e-12);
  EXPECT_NEAR(s.CropToImage(10, 15).y(), 96.0, 1e-12);
  EXPECT_NEAR(s.ImageToCrop(131, 96).x(), 10.0, 1e-12);
  FingertipGesture g;
  g.thumb_px = {131, 60};
  g.index_px = {131, 140};
  LabelOptions o;
  o.radius_m = 0.0015;  // 1.5 crop px
  const LabelMap m = MakeLabelMap(s, {g}, o);
  EXPECT_EQ(m.Count(1), 3 * 8);  // columns 9..11
  EXPECT_EQ(m.at(10, 16), 1);
  EXPECT_EQ(m.at(12, 16), 0);
}

Eigen::Vector2d Centroid(const std::vector<std::uint8_t>& on, int n) {
  Eigen::Vector2d c(0, 0);
  int k = 0;
  for (int i = 0; i < n * n; ++i)
    if (on[i]) {
      c += Eigen::Vector2d(i % n, i / n);
      ++k;
    }
  return c / k;
}

TrainingExample LabelledHammer() {
  PlacedShape h = HammerShape(36, 6, 20, 7, 1, true);
  h.position = {31.5, 31.5};
  return Rasterize(h, 64);
}

TEST(Augment, RotationAndTranslationMoveShapeAndLabelsTogether) {
  const TrainingExample ex = LabelledHammer();
  const int n = 64;
  auto mask = [&](const TrainingExample& t, int label) {
    std::vector<std::uint8_t> on(n * n);
    for (int i = 0; i < n * n; ++i) on[i] = label == 0 ? t.shape.pixels[i] : t.labels.labels[i] == label;
    return on;
  };
  const Eigen::Vector2d c((n - 1) / 2.0, (n - 1) / 2.0);
  for (double deg : {0.0, 30.0, 90.0, 135.0, 250.0}) {
    const double a = deg * M_PI / 180.0;
    const Eigen::Vector2d t(3.0, -2.0);
    const TrainingExample out = Transform(ex, a, t.x(), t.y());
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(a).toRotationMatrix();
    for (int label : {0, 1, -1}) {
      const Eigen::Vector2d before = Centroid(mask(ex, label), n), after = Centroid(mask(out, label), n);
      const Eigen::Vector2d expect = R * (before - c) + c + t;
      EXPECT_LT((after - expect).norm(), 0.75) << deg << " deg, label " << label;
    }
    EXPECT_NEAR(out.shape.ObjectPixels(), ex.shape.ObjectPixels(), 0.1 * ex.shape.ObjectPixels()) << deg;  // nearest neighbour
  }
  // The 180 degree rotation maps the handle end's labels onto the other side of the centre.
  const TrainingExample flipped = Transform(ex, M_PI, 0, 0);
  EXPECT_LT(Centroid(mask(ex, 1), n).x(), c.x());
  EXPECT_GT(Centroid(mask(flipped, 1), n).x(), c.x());
}

TEST(Augment, RandomAugmentationsKeepLabelsOnObjectPixelsAndAreSeeded) {
  const TrainingExample ex = LabelledHammer();
  AugmentOptions o;
  std::mt19937_64 rng(42), rng2(42);
  for (int k = 0; k < 100; ++k) {
    const TrainingExample a = Augment(ex, o, rng);
    const TrainingExample b = Augment(ex, o, rng2);
    ASSERT_EQ(a.shape.pixels, b.shape.pixels);
    ASSERT_EQ(a.labels.labels, b.labels.labels);
    for (std::size_t i = 0; i < a.shape.pixels.size(); ++i)
      ASSERT_TRUE(a.labels.labels[i] == 0 || a.shape.pixels[i] == 1) << "label on a table pixel, tuple " << k;
    EXPECT_GT(a.labels.Count(1), 0);
  }
  // Erasing alone (no rotation, no translation): 0..3 rectangles, so about 3 tuples in 4 lose
  // object pixels, and an erased pixel is erased in both I and L.
  AugmentOptions erase_only;
  erase_only.rotate = false;
  erase_only.max_translation_px = 0;
  int erased = 0;
  for (int k = 0; k < 100; ++k) {
    const TrainingExample a = Augment(ex, erase_only, rng);
    for (std::size_t i = 0; i < a.shape.pixels.size(); ++i) {
      ASSERT_LE(a.shape.pixels[i], ex.shape.pixels[i]);
      if (!a.shape.pixels[i]) ASSERT_EQ(a.labels.labels[i], 0);
      else ASSERT_EQ(a.labels.labels[i], ex.labels.labels[i]);
    }
    erased += a.shape.ObjectPixels() < ex.shape.ObjectPixels();
  }
  EXPECT_GT(erased, 55);
  EXPECT_LT(erased, 95);
  std::mt19937_64 other(43);
  EXPECT_NE(Augment(ex, o, other).shape.pixels, Augment(ex, o, rng).shape.pixels);
}

TEST(OutsideLargestComponent, DropsEverythingButTheLargest8ConnectedComponent) {
  // 6 x 6: a 3-pixel diagonal (8-connected: one component) at the top left, a 4-pixel square at
  // the bottom right, a lone pixel at the top right.
  const int n = 6;
  std::vector<std::uint8_t> m(n * n, 0);
  for (int i : {0, 7, 14}) m[i] = 1;
  for (int i : {27, 28, 33, 34}) m[i] = 1;
  m[5] = 1;
  const std::vector<int> out = OutsideLargestComponent(m, n);
  std::vector<int> expected;
  for (int i = 0; i < n * n; ++i)
    if (i != 27 && i != 28 && i != 33 && i != 34) expected.push_back(i);  // zero pixels included
  EXPECT_EQ(out, expected);
  // A tie keeps the first component in row-major order: drop the square's pixel 34 (3 vs 3).
  m[34] = 0;
  const std::vector<int> tie = OutsideLargestComponent(m, n);
  EXPECT_TRUE(std::find(tie.begin(), tie.end(), 0) == tie.end());
  EXPECT_TRUE(std::find(tie.begin(), tie.end(), 27) != tie.end());
  // One component or none: nothing to drop, not even the zero pixels.
  EXPECT_TRUE(OutsideLargestComponent(std::vector<std::uint8_t>(n * n, 0), n).empty());
  std::vector<std::uint8_t> one(n * n, 0);
  one[7] = one[8] = 1;
  EXPECT_TRUE(OutsideLargestComponent(one, n).empty());
  EXPECT_THROW(OutsideLargestComponent(one, 5), std::invalid_argument);
}

TEST(Loss, WeightedL2MatchesAHandComputedExample) {
  // pred, label: (0.5, 1), (-0.5, -1), (0, 0), (1, 0); N_1 = 1, N_-1 = 1, N_0 = 2; lambda1 = 2.
  // w = |pred| + 2 / N = 2.5, 2.5, 1, 2; e^2 = 0.25, 0.25, 0, 1 -> (0.625 + 0.625 + 0 + 2) / 4.
  const std::vector<float> pred = {0.5f, -0.5f, 0.0f, 1.0f};
  const std::vector<std::int8_t> label = {1, -1, 0, 0};
  EXPECT_NEAR(WeightedL2(pred, label, 2.0, true), 0.8125, 1e-6);
  EXPECT_NEAR(WeightedL2(pred, label, 2.0, false), 0.375, 1e-6);  // (0.25 + 0.25 + 0 + 1) / 4
  EXPECT_NEAR(WeightedL2(pred, label, 20.0, true), (0.25 * 20.5 * 2 + 0 + 1 * 11) / 4, 1e-5);
  EXPECT_THROW(WeightedL2(pred, {1, 0}, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::learning
