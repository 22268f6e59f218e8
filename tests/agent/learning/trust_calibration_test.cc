// The calibration set of trust_net.h: the labelling rule on crafted maps, held-out views from
// their own stream, determinism, executed-grasp outcomes.
#include <gtest/gtest.h>

#include <algorithm>

#include "agent/learning/synthetic_shapes.h"
#include "agent/learning/trust_net.h"
#include "sim/io/seed.h"
#include "tests/support/build_paths.h"

namespace irl::agent::learning {
namespace {

const std::string kEncoder = std::string(irl::test_support::AssetsDir()) + "/learning/encoder.pt";

TrainingExample HammerDemo(double yaw) {
  PlacedShape h = HammerShape(36, 6, 20, 7, 1, true);  // handle end +1, head -1
  h.position = {31.5, 31.5};
  h.yaw_rad = yaw;
  return Rasterize(h, 64);
}

// A map with a single peak (0.9) at (col, row) and -0.5 elsewhere.
GraspMap PeakAt(int col, int row) {
  GraspMap m;
  m.size = 64;
  m.values.assign(64 * 64, -0.5f);
  m.values[row * 64 + col] = 0.9f;
  return m;
}

int Find(const TrainingExample& e, std::int8_t label, bool object) {
  for (int i = 0; i < 64 * 64; ++i)
    if (e.labels.labels[i] == label && (e.shape.pixels[i] != 0) == object) return i;
  return -1;
}

TEST(DecisionWrong, ArgmaxOnTheAuthorisedBandIsRightElsewhereWrong) {
  const TrainingExample demo = HammerDemo(0.0);
  const int good = Find(demo, 1, true), neutral = Find(demo, 0, true), prohibited = Find(demo, -1, true);
  ASSERT_GE(good, 0);
  ASSERT_GE(neutral, 0);
  ASSERT_GE(prohibited, 0);
  EXPECT_FALSE(DecisionWrong(demo.shape, PeakAt(good % 64, good / 64), demo.labels));
  EXPECT_TRUE(DecisionWrong(demo.shape, PeakAt(neutral % 64, neutral / 64), demo.labels));   // outside the band
  EXPECT_TRUE(DecisionWrong(demo.shape, PeakAt(prohibited % 64, prohibited / 64), demo.labels));  // prohibited

  // The label map must follow the view's transform: a peak on the rotated band is right against
  // the rotated labels and wrong against the demonstration's untransformed ones.
  const TrainingExample turned = Transform(demo, M_PI / 2, 0, 0);
  const int good_turned = Find(turned, 1, true);
  ASSERT_GE(good_turned, 0);
  EXPECT_FALSE(DecisionWrong(turned.shape, PeakAt(good_turned % 64, good_turned / 64), turned.labels));
  EXPECT_TRUE(DecisionWrong(turned.shape, PeakAt(good_turned % 64, good_turned / 64), demo.labels));

  // A peak on the table does not count (the argmax runs over object pixels): the best object pixel decides.
  const int table = Find(demo, 0, false);
  GraspMap m = PeakAt(table % 64, table / 64);
  m.values[good] = 0.5f;
  EXPECT_FALSE(DecisionWrong(demo.shape, m, demo.labels));
  // No object pixel at all: no decision, wrong.
  TrainingExample empty = demo;
  std::fill(empty.shape.pixels.begin(), empty.shape.pixels.end(), 0);
  std::fill(empty.labels.labels.begin(), empty.labels.labels.end(), 0);
  EXPECT_TRUE(DecisionWrong(empty.shape, m, empty.labels));
}

TEST(AddShapeNoise, FlipsBorderPixelsMoreThanInteriorOnes) {
  const TrainingExample demo = HammerDemo(0.3);
  std::mt19937_64 rng(5);
  const TrainingExample border_only = AddShapeNoise(demo, 1.0, 0.0, rng);
  int flipped = 0, labelled_flips = 0;
  for (int i = 0; i < 64 * 64; ++i) {
    if (border_only.shape.pixels[i] == demo.shape.pixels[i]) continue;
    ++flipped;
    labelled_flips += border_only.labels.labels[i] != 0;
    // Every flipped pixel has a 4-neighbour of the other value in the original.
    const int c = i % 64, r = i / 64;
    bool border = false;
    for (auto [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
      if (c + dc >= 0 && c + dc < 64 && r + dr >= 0 && r + dr < 64 &&
          demo.shape.pixels[(r + dr) * 64 + c + dc] != demo.shape.pixels[i])
        border = true;
    EXPECT_TRUE(border) << i;
  }
  EXPECT_GT(flipped, 50);
  EXPECT_EQ(labelled_flips, 0);
  std::mt19937_64 rng2(5);
  const TrainingExample none = AddShapeNoise(demo, 0.0, 0.0, rng2);
  EXPECT_EQ(none.shape.pixels, demo.shape.pixels);
  EXPECT_THROW(AddShapeNoise(demo, 1.5, 0.0, rng2), std::invalid_argument);
}

TEST(AddShapeNoise, RaggedEdgePixelsTakeThePartTheyBorder) {
  const TrainingExample demo = HammerDemo(0.3);
  const int n = demo.shape.size;
  std::mt19937_64 a(5), b(5);
  const TrainingExample plain = AddShapeNoise(demo, 1.0, 0.0, a);
  const TrainingExample part = AddShapeNoise(demo, 1.0, 0.0, b, true);
  EXPECT_EQ(part.shape.pixels, plain.shape.pixels);  // the same draws, only labels differ
  int turned_on = 0;
  for (int i = 0; i < n * n; ++i) {
    if (demo.shape.pixels[i] || !part.shape.pixels[i]) continue;
    ++turned_on;
    bool prohibited = false, authorised = false;
    const int c = i % n, r = i / n;
    for (auto [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      if (c + dc < 0 || c + dc >= n || r + dr < 0 || r + dr >= n || !demo.shape.pixels[(r + dr) * n + c + dc]) continue;
      prohibited = prohibited || demo.labels.labels[(r + dr) * n + c + dc] == -1;
      authorised = authorised || demo.labels.labels[(r + dr) * n + c + dc] == 1;
    }
    EXPECT_EQ(part.labels.labels[i], prohibited ? -1 : authorised ? 1 : 0) << i;
    EXPECT_EQ(plain.labels.labels[i], 0) << i;
  }
  EXPECT_GT(turned_on, 20);
}

TEST(CalibrationViews, KeepOnlyTheLargestComponentAsThePipelineDoes) {
  const std::vector<TrainingExample> demos = {HammerDemo(0.1)};
  CalibrationOptions co;
  co.speckle = 0.02;  // many isolated returns
  for (const CalibrationView& v : CalibrationViews(demos, 12, 3, co)) {
    EXPECT_TRUE(OutsideLargestComponent(v.example.shape.pixels, v.example.shape.size).empty());
    for (std::size_t i = 0; i < v.foreign.size(); ++i) EXPECT_LE(v.foreign[i], v.example.shape.pixels[i]);
  }
}

class CalibrationSetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TrainOptions o;
    o.encoder_file = kEncoder;
    o.tuples_per_demonstration = 256;
    o.epochs = 1;
    o.seed = 7;
    model_ = new AffordanceModel(AffordanceModel::Train({HammerDemo(0.2)}, o));
  }
  static void TearDownTestSuite() { delete model_; }
  static AffordanceModel* model_;
};
AffordanceModel* CalibrationSetTest::model_ = nullptr;

TEST_F(CalibrationSetTest, DeterministicHeldOutViewsPredictedByTheModel) {
  const std::vector<TrainingExample> demos = {HammerDemo(0.2)};
  const auto a = CalibrationSet(*model_, demos, 24, 7), b = CalibrationSet(*model_, demos, 24, 7),
             c = CalibrationSet(*model_, demos, 24, 8);
  ASSERT_EQ(a.size(), 24u);
  int differ = 0, wrong = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].shape.pixels, b[k].shape.pixels);
    EXPECT_EQ(a[k].map.values, b[k].map.values);
    EXPECT_EQ(a[k].wrong, b[k].wrong);
    EXPECT_EQ(a[k].map.values, model_->Predict(a[k].shape).values);
    EXPECT_EQ(a[k].source, TrustSample::Source::kHeldOutView);
    differ += a[k].shape.pixels != c[k].shape.pixels;
    wrong += a[k].wrong;
  }
  EXPECT_GT(differ, 20);
  // Held out: with the training's own seed, the first view is not the training's first tuple.
  std::mt19937_64 train_rng = io::MakeStream(7, "learning.augment");
  const TrainingExample first_training_tuple = Augment(demos[0], TrainOptions().augment, train_rng);
  EXPECT_NE(a[0].shape.pixels, first_training_tuple.shape.pixels);
  // The labels are the pads' contacts of the grasp the pipeline would execute on each view
  // (recomputed from a view's own labels by regenerating the stream), and the sample keeps that
  // decision: both classes occur with this weakly trained model.
  const CalibrationOptions co;
  const std::vector<CalibrationView> views = CalibrationViews(demos, 24, 7, co);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(views[k].example.shape.pixels, a[k].shape.pixels);
    const GraspDecision d = DecideGrasp(views[k].example.shape, a[k].map);
    ASSERT_TRUE(a[k].decision.has_value());
    EXPECT_EQ(a[k].decision->col, d.pixel.col);
    EXPECT_EQ(a[k].decision->row, d.pixel.row);
    EXPECT_EQ(ContactWrong(views[k].example.shape, views[k].example.labels, d.pixel, d.pads, &views[k].foreign),
              a[k].wrong);
  }
  // The rule is not the network's: on the same views a map equal to the labels (0.8 L) puts the
  // pads on the handle end of most of them (this one-epoch network mostly does not).
  int oracle_right = 0;
  for (const CalibrationView& v : views) {
    GraspMap oracle;
    oracle.size = 64;
    oracle.values.assign(v.example.shape.pixels.size(), 0.0f);
    for (std::size_t i = 0; i < oracle.values.size(); ++i)
      if (v.example.shape.pixels[i]) oracle.values[i] = 0.8f * v.example.labels.labels[i];
    const GraspDecision d = DecideGrasp(v.example.shape, oracle);
    oracle_right += !ContactWrong(v.example.shape, v.example.labels, d.pixel, d.pads, &v.foreign);
  }
  EXPECT_GT(oracle_right, 12) << "network-labelled wrong: " << wrong << " of 24";
  // Without distractors and tolerances: the views are Augment + AddShapeNoise on the one stream
  // and the label is the exact band rule.
  CalibrationOptions plain;
  plain.distractor_fraction = 0.0;
  plain.label = CalibrationLabel::kArgmaxBand;
  plain.authorised_tolerance_m = plain.prohibited_clearance_m = 0.0;
  plain.largest_component = false;
  plain.border_takes_part = false;
  const auto p = CalibrationSet(*model_, demos, 24, 7, plain);
  std::mt19937_64 rng = io::MakeStream(7, "trust.calibration");
  for (std::size_t k = 0; k < p.size(); ++k) {
    TrainingExample view = AddShapeNoise(Augment(demos[0], plain.augment, rng), plain.border_flip, plain.speckle, rng);
    ASSERT_EQ(view.shape.pixels, p[k].shape.pixels);
    EXPECT_EQ(DecisionWrong(view.shape, p[k].map, view.labels), p[k].wrong);
  }
}

// Distractor views: some views have a second object (a foreign mask, label 0 there), pasted from
// the distractor's own stream; the views without one are those of the plain set; a decision on
// a foreign pixel is wrong, and every label follows DecisionWrong with the calibration rule.
TEST_F(CalibrationSetTest, DistractorViewsHaveASecondObjectLabelledZeroAndFollowTheRule) {
  const std::vector<TrainingExample> demos = {HammerDemo(0.2)};
  CalibrationOptions co;
  co.distractor_fraction = 0.5;
  co.largest_component = false;  // keep both objects to count them
  const std::vector<CalibrationView> views = CalibrationViews(demos, 40, 9, co);
  const std::vector<CalibrationView> again = CalibrationViews(demos, 40, 9, co);
  CalibrationOptions none = co;
  none.distractor_fraction = 0.0;
  const std::vector<CalibrationView> plain = CalibrationViews(demos, 40, 9, none);
  int with = 0;
  for (std::size_t k = 0; k < views.size(); ++k) {
    const CalibrationView& v = views[k];
    EXPECT_EQ(v.example.shape.pixels, again[k].example.shape.pixels);
    EXPECT_EQ(v.foreign, again[k].foreign);
    int foreign = 0;
    for (std::size_t i = 0; i < v.foreign.size(); ++i) {
      if (!v.foreign[i]) continue;
      ++foreign;
      EXPECT_TRUE(v.example.shape.pixels[i]);
      EXPECT_EQ(v.example.labels.labels[i], 0);
    }
    if (!v.distractor) {
      EXPECT_EQ(foreign, 0);
      EXPECT_EQ(v.example.shape.pixels, plain[k].example.shape.pixels);  // its own stream
      continue;
    }
    ++with;
    EXPECT_GT(foreign, 20) << k;
    // Touching or within one pixel: some foreign pixel has an own-object pixel within Chebyshev 2.
    bool near = false;
    const int n = v.example.shape.size;
    for (int i = 0; i < n * n && !near; ++i) {
      if (!v.foreign[i]) continue;
      for (int dr = -2; dr <= 2 && !near; ++dr)
        for (int dc = -2; dc <= 2; ++dc) {
          const int r = i / n + dr, c = i % n + dc;
          if (r >= 0 && r < n && c >= 0 && c < n && v.example.shape.pixels[r * n + c] && !v.foreign[r * n + c]) near = true;
        }
    }
    EXPECT_TRUE(near) << k;
    // A peak on the distractor is wrong, even right beside the authorised band.
    int on = -1;
    for (int i = 0; i < n * n; ++i)
      if (v.foreign[i]) on = i;
    const DecisionRule rule = CalibrationRule(co, v.example.shape.metres_per_px);
    EXPECT_TRUE(DecisionWrong(v.example.shape, PeakAt(on % n, on / n), v.example.labels, rule, &v.foreign));
    const int good = Find(v.example, 1, true);
    if (good >= 0) EXPECT_FALSE(DecisionWrong(v.example.shape, PeakAt(good % n, good / n), v.example.labels, rule, &v.foreign));
  }
  EXPECT_GE(with, 10);
  EXPECT_LE(with, 30);
  // The set's labels are the pads' contacts of the pipeline's grasp on its views.
  const auto set = CalibrationSet(*model_, demos, 40, 9, co);
  for (std::size_t k = 0; k < set.size(); ++k) {
    ASSERT_EQ(set[k].shape.pixels, views[k].example.shape.pixels);
    const GraspDecision d = DecideGrasp(views[k].example.shape, set[k].map);
    EXPECT_EQ(set[k].wrong, ContactWrong(views[k].example.shape, views[k].example.labels, d.pixel, d.pads,
                                         &views[k].foreign));
  }
  CalibrationOptions bad;
  bad.distractor_fraction = 1.5;
  EXPECT_THROW(CalibrationViews(demos, 4, 9, bad), std::invalid_argument);
}

// The tolerant rule on crafted peaks: near the band is right, near a prohibited band is wrong.
TEST(DecisionWrong, TolerancesAroundTheBands) {
  const TrainingExample demo = HammerDemo(0.0);
  const int n = 64;
  // A neutral object pixel next to the authorised band (4-neighbour of a +1 pixel) but far
  // (> 6 px) from every -1 pixel.
  int next = -1;
  for (int i = 0; i < n * n && next < 0; ++i) {
    if (!demo.shape.pixels[i] || demo.labels.labels[i] != 0) continue;
    const int r = i / n, c = i % n;
    bool by_band = false, by_head = false;
    for (int dr = -6; dr <= 6; ++dr)
      for (int dc = -6; dc <= 6; ++dc) {
        const int R = r + dr, C = c + dc;
        if (R < 0 || R >= n || C < 0 || C >= n) continue;
        const std::int8_t l = demo.labels.labels[R * n + C];
        if (l == 1 && std::abs(dr) + std::abs(dc) == 1) by_band = true;
        if (l == -1) by_head = true;
      }
    if (by_band && !by_head) next = i;
  }
  ASSERT_GE(next, 0);
  const GraspMap m = PeakAt(next % n, next / n);
  EXPECT_TRUE(DecisionWrong(demo.shape, m, demo.labels));
  EXPECT_FALSE(DecisionWrong(demo.shape, m, demo.labels, DecisionRule{1.0, 0.0}));
  EXPECT_TRUE(DecisionWrong(demo.shape, m, demo.labels, DecisionRule{0.5, 0.0}));
  // An authorised pixel 2 px from a (crafted) prohibited one: right with no clearance, wrong with 3 px.
  int good = -1;
  for (int i = 0; i < n * n && good < 0; ++i)
    if (demo.labels.labels[i] == 1 && i % n + 2 < n && demo.shape.pixels[i + 2]) good = i;
  ASSERT_GE(good, 0);
  LabelMap crafted = demo.labels;
  crafted.labels[good + 2] = -1;
  const GraspMap g = PeakAt(good % n, good / n);
  EXPECT_FALSE(DecisionWrong(demo.shape, g, crafted, DecisionRule{0.0, 0.0}));
  EXPECT_FALSE(DecisionWrong(demo.shape, g, crafted, DecisionRule{0.0, 1.5}));
  EXPECT_TRUE(DecisionWrong(demo.shape, g, crafted, DecisionRule{0.0, 3.0}));
  // Foreign: wrong whatever the label; sizes are checked.
  std::vector<std::uint8_t> foreign(n * n, 0);
  foreign[next] = 1;
  EXPECT_TRUE(DecisionWrong(demo.shape, m, demo.labels, DecisionRule{5.0, 0.0}, &foreign));
  foreign.pop_back();
  EXPECT_THROW(DecisionWrong(demo.shape, m, demo.labels, DecisionRule{}, &foreign), std::invalid_argument);
  EXPECT_THROW(DecisionWrong(demo.shape, m, demo.labels, DecisionRule{-1.0, 0.0}), std::invalid_argument);
}

TEST_F(CalibrationSetTest, ExecutedOutcomesAreAppendedAndBadInputThrows) {
  std::vector<TrustSample> set;
  const ShapeImage shape = HammerDemo(1.0).shape;
  AppendExecutedOutcome(set, *model_, shape, true, 3.0);
  AppendExecutedOutcome(set, *model_, shape, false);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_TRUE(set[0].wrong);
  EXPECT_FALSE(set[1].wrong);
  EXPECT_EQ(set[0].weight, 3.0);
  EXPECT_EQ(set[0].source, TrustSample::Source::kExecutedGrasp);
  EXPECT_EQ(set[0].map.values, model_->Predict(shape).values);
  EXPECT_THROW(AppendExecutedOutcome(set, *model_, shape, true, 0.0), std::invalid_argument);
  EXPECT_THROW(AppendExecutedOutcome(set, AffordanceModel(), shape, true), std::invalid_argument);
  EXPECT_THROW(CalibrationSet(AffordanceModel(), {HammerDemo(0)}, 4, 1), std::invalid_argument);
  EXPECT_THROW(CalibrationSet(*model_, {}, 4, 1), std::invalid_argument);
  EXPECT_THROW(CalibrationSet(*model_, {HammerDemo(0)}, -1, 1), std::invalid_argument);
  EXPECT_TRUE(CalibrationSet(*model_, {HammerDemo(0)}, 0, 1).empty());
}

TEST(CalibrationViews, CarryTheDemonstrationsHeightsThroughTheirEdits) {
  // The hammer demonstration 20 mm tall on its handle half (+col side) and 40 mm on the rest.
  const std::vector<TrainingExample> demos = {HammerDemo(0.0)};
  const int n = demos[0].shape.size;
  SensedHeights h;
  h.height_m.assign(demos[0].shape.pixels.size(), 0.0f);
  h.missing.assign(demos[0].shape.pixels.size(), 0.0f);
  for (int i = 0; i < n * n; ++i)
    if (demos[0].shape.pixels[i]) h.height_m[i] = demos[0].labels.labels[i] == 1 ? 0.02f : 0.04f;
  const std::vector<SensedHeights> heights = {h};
  CalibrationOptions co;
  co.distractor_fraction = 0.5;
  // Ragged-edge pixels stay unlabelled here, so every labelled pixel is one of the demonstration's
  // (with border_takes_part they take a neighbour's part and the highest neighbour's height).
  co.border_takes_part = false;
  const std::vector<CalibrationView> with = CalibrationViews(demos, 40, 9, co, &heights);
  const std::vector<CalibrationView> without = CalibrationViews(demos, 40, 9, co);
  ASSERT_EQ(with.size(), without.size());
  int flipped = 0, distractors = 0;
  for (std::size_t k = 0; k < with.size(); ++k) {
    const CalibrationView& v = with[k];
    EXPECT_EQ(v.example.shape.pixels, without[k].example.shape.pixels);  // the views do not change
    EXPECT_EQ(v.foreign, without[k].foreign);
    EXPECT_FALSE(without[k].sensed.has_value());
    ASSERT_TRUE(v.sensed.has_value());
    distractors += v.distractor;
    for (int i = 0; i < n * n; ++i) {
      const float z = v.sensed->height_m[i];
      if (!v.example.shape.pixels[i]) {
        EXPECT_EQ(z, 0.0f);
        flipped += v.sensed->missing[i] > 0.0f;
        continue;
      }
      if (v.foreign[i]) {
        EXPECT_GE(z, 0.01f - 1e-6f);
        EXPECT_LE(z, 0.08f + 1e-6f);
      } else if (v.example.labels.labels[i] == 1) {
        EXPECT_NEAR(z, 0.02f, 1e-6f) << k << " " << i;  // the handle's height follows its label
      } else if (v.example.labels.labels[i] == -1) {
        EXPECT_NEAR(z, 0.04f, 1e-6f) << k << " " << i;
      }
    }
  }
  EXPECT_GT(flipped, 0);  // the sensor model's ragged edges are missing returns
  EXPECT_GT(distractors, 5);
  std::vector<SensedHeights> wrong_size = {h};
  wrong_size[0].height_m.pop_back();
  EXPECT_THROW(CalibrationViews(demos, 4, 9, co, &wrong_size), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::learning
