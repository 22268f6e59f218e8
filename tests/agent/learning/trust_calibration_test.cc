// The calibration set of trust_net.h: the labelling rule on crafted maps, held-out views from
// their own stream, determinism, executed-grasp outcomes.
#include <gtest/gtest.h>

#include <algorithm>

#include "agent/learning/synthetic_shapes.h"
#include "agent/learning/trust_net.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

const std::string kEncoder = std::string(IRL_ASSETS_DIR) + "/learning/encoder.pt";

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

class CalibrationSetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TrainOptions o;
    o.encoder_file = kEncoder;
    o.tuples = 256;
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
  // The labels are the decision rule on each view (recomputed from a view's own labels by
  // regenerating the stream): both classes occur with this weakly trained model.
  std::mt19937_64 rng = io::MakeStream(7, "trust.calibration");
  const CalibrationOptions co;
  for (std::size_t k = 0; k < a.size(); ++k) {
    TrainingExample view = AddShapeNoise(Augment(demos[0], co.augment, rng), co.border_flip, co.speckle, rng);
    ASSERT_EQ(view.shape.pixels, a[k].shape.pixels);
    EXPECT_EQ(DecisionWrong(view.shape, a[k].map, view.labels), a[k].wrong);
  }
  EXPECT_LT(wrong, 24);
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

}  // namespace
}  // namespace irl::agent::learning
