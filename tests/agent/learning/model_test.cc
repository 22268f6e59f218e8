// Training, prediction, determinism and model bytes of AffordanceModel (one intra-op thread).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/synthetic_shapes.h"
#include "tests/support/build_paths.h"

namespace irl::agent::learning {
namespace {

const std::string kEncoder = std::string(irl::test_support::AssetsDir()) + "/learning/encoder.pt";

// Hammer: handle 36 x 6 px along the object x axis, head bar 20 x 7 px at its +x end.
// handle_end_label on the handle's far third (-x end), the opposite label on the head.
constexpr double kHandle = 36;
PlacedShape Hammer(std::int8_t handle_end_label, double yaw, Eigen::Vector2d offset = {0, 0}) {
  PlacedShape h = HammerShape(kHandle, 6, 20, 7, handle_end_label, true);
  h.position = Eigen::Vector2d(31.5, 31.5) + offset;
  h.yaw_rad = yaw;
  return h;
}

// Object-frame x of crop pixel (col, row) of a placed shape.
double ObjectX(const PlacedShape& s, int col, int row) {
  const double dx = col - s.position.x(), dy = row - s.position.y();
  return std::cos(s.yaw_rad) * dx + std::sin(s.yaw_rad) * dy;
}

TrainOptions Fast(std::uint64_t seed) {
  TrainOptions o;
  o.encoder_file = kEncoder;
  o.tuples_per_demonstration = 256;
  o.epochs = 1;
  o.seed = seed;
  return o;
}

TEST(AffordanceModel, SameSeedSameWeightsDifferentSeedDifferentWeights) {
  const std::vector<TrainingExample> demo = {Rasterize(Hammer(1, 0.4), 64)};
  for (bool pretrained : {true, false}) {
    TrainOptions o = Fast(5);
    o.use_pretrained = pretrained;
    const AffordanceModel a = AffordanceModel::Train(demo, o);
    const AffordanceModel b = AffordanceModel::Train(demo, o);
    o.seed = 6;
    const AffordanceModel c = AffordanceModel::Train(demo, o);
    const std::vector<float> wa = a.Weights(), wb = b.Weights(), wc = c.Weights();
    ASSERT_EQ(wa.size(), wb.size());
    EXPECT_EQ(std::memcmp(wa.data(), wb.data(), wa.size() * sizeof(float)), 0) << "pretrained " << pretrained;
    EXPECT_EQ(a.Save(), b.Save());
    ASSERT_EQ(wa.size(), wc.size());
    EXPECT_NE(std::memcmp(wa.data(), wc.data(), wa.size() * sizeof(float)), 0) << "pretrained " << pretrained;
  }
}

TEST(AffordanceModel, FrozenEncoderStaysThePretrainedOneAndFinetuningMovesIt) {
  const std::vector<TrainingExample> demo = {Rasterize(Hammer(1, 0.4), 64)};
  TrainOptions o = Fast(3);
  TrainReport frozen_report, tuned_report;
  const std::vector<float> frozen = AffordanceModel::Train(demo, o, &frozen_report).Weights();
  o.finetune_encoder = true;
  const std::vector<float> tuned = AffordanceModel::Train(demo, o, &tuned_report).Weights();
  EXPECT_EQ(frozen_report.trainable_parameters, 6450);
  EXPECT_EQ(tuned_report.trainable_parameters, tuned_report.total_parameters);
  EXPECT_EQ(frozen_report.steps, 8);  // 256 tuples / batch 32, one epoch
  EXPECT_EQ(tuned_report.steps, 8);
  // The first layer (e1: 8 x 1 x 3 x 3 weights) is the encoder file's in the frozen model only.
  o.seed = 4;
  o.finetune_encoder = false;
  const std::vector<float> frozen2 = AffordanceModel::Train(demo, o).Weights();
  EXPECT_EQ(std::memcmp(frozen.data(), frozen2.data(), 72 * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(frozen.data(), tuned.data(), 72 * sizeof(float)), 0);
}

// Three demonstrations of the hammer (the first n of them) at different yaws.
std::vector<TrainingExample> Demos(std::size_t n) {
  std::vector<TrainingExample> d = {Rasterize(Hammer(1, 0.4), 64), Rasterize(Hammer(1, 2.3), 64),
                                    Rasterize(Hammer(1, 4.1, {2, -1}), 64)};
  d.resize(n);
  return d;
}

TEST(AffordanceModel, EveryEpochTrainsOnFreshTuples) {
  TrainOptions o = Fast(12);
  o.tuples_per_demonstration = 64;
  o.epochs = 3;
  TrainReport a, b;
  const AffordanceModel ma = AffordanceModel::Train(Demos(2), o, &a);
  const AffordanceModel mb = AffordanceModel::Train(Demos(2), o, &b);
  ASSERT_EQ(a.epoch_tuple_hashes.size(), 3u);
  EXPECT_NE(a.epoch_tuple_hashes[0], a.epoch_tuple_hashes[1]);
  EXPECT_NE(a.epoch_tuple_hashes[1], a.epoch_tuple_hashes[2]);
  EXPECT_NE(a.epoch_tuple_hashes[0], a.epoch_tuple_hashes[2]);
  // Drawn from the seed's stream: the same tuples and the same weights on a second run.
  EXPECT_EQ(a.epoch_tuple_hashes, b.epoch_tuple_hashes);
  const std::vector<float> wa = ma.Weights(), wb = mb.Weights();
  ASSERT_EQ(wa.size(), wb.size());
  EXPECT_EQ(std::memcmp(wa.data(), wb.data(), wa.size() * sizeof(float)), 0);
  o.seed = 13;
  TrainReport c;
  AffordanceModel::Train(Demos(2), o, &c);
  EXPECT_NE(c.epoch_tuple_hashes[0], a.epoch_tuple_hashes[0]);
}

TEST(AffordanceModel, TuplesAndStepsGrowWithTheDemonstrations) {
  TrainOptions o = Fast(14);
  o.tuples_per_demonstration = 64;
  o.epochs = 2;
  for (std::size_t n = 1; n <= 3; ++n) {
    TrainReport r;
    AffordanceModel::Train(Demos(n), o, &r);
    EXPECT_EQ(r.tuples, static_cast<int>(64 * 2 * n)) << n << " demonstration(s)";
    EXPECT_EQ(r.steps, static_cast<int>(2 * n * 2)) << n << " demonstration(s)";  // 64 n tuples / batch 32, 2 epochs
  }
}

TEST(AffordanceModel, AugmentEpochIsRoundRobinOverTheDemonstrations) {
  const std::vector<TrainingExample> demos = Demos(3);
  AugmentOptions ao;
  std::mt19937_64 a(77), b(77);
  const std::vector<TrainingExample> epoch = AugmentEpoch(demos, 4, ao, a);
  ASSERT_EQ(epoch.size(), 12u);
  for (std::size_t k = 0; k < epoch.size(); ++k) {
    const TrainingExample one = Augment(demos[k % 3], ao, b);
    EXPECT_EQ(epoch[k].shape.pixels, one.shape.pixels) << k;
    EXPECT_EQ(epoch[k].labels.labels, one.labels.labels) << k;
  }
  EXPECT_THROW(AugmentEpoch({}, 4, ao, a), std::invalid_argument);
  EXPECT_THROW(AugmentEpoch(demos, 0, ao, a), std::invalid_argument);
}

TEST(AffordanceModel, FrozenEncoderIsThePretrainedOneWhateverTheDataAndSeed) {
  // Encoder layers e1..e4 (weights and biases) come first in Weights(): 15 136 floats. Their
  // random initialisation depends on the seed, so equal encoders across seeds and data sets are
  // the encoder file's, untouched by several epochs of fresh tuples.
  constexpr std::size_t kEncoderFloats = 15136;
  TrainOptions o = Fast(15);
  o.tuples_per_demonstration = 64;
  o.epochs = 3;
  TrainReport r;
  const std::vector<float> one = AffordanceModel::Train(Demos(1), o, &r).Weights();
  EXPECT_EQ(static_cast<std::size_t>(r.total_parameters - r.trainable_parameters), kEncoderFloats);
  o.seed = 16;
  const std::vector<float> three = AffordanceModel::Train(Demos(3), o).Weights();
  ASSERT_EQ(one.size(), three.size());
  EXPECT_EQ(std::memcmp(one.data(), three.data(), kEncoderFloats * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(one.data() + kEncoderFloats, three.data() + kEncoderFloats,
                        (one.size() - kEncoderFloats) * sizeof(float)),
            0);
}

// Trains on ONE demonstration at yaw 0 and checks the argmax on 12 unseen poses.
int HitsOnTheDemonstratedEnd(std::int8_t handle_end_label, std::uint64_t seed) {
  const std::vector<TrainingExample> demo = {Rasterize(Hammer(handle_end_label, 0.0), 64)};
  TrainOptions o;
  o.encoder_file = kEncoder;
  o.seed = seed;
  TrainReport report;
  const AffordanceModel model = AffordanceModel::Train(demo, o, &report);
  EXPECT_LT(report.last_epoch_loss, report.first_epoch_loss);
  int hits = 0;
  for (int k = 0; k < 12; ++k) {
    const double yaw = (15.0 + 30.0 * k) * M_PI / 180.0;
    const PlacedShape pose = Hammer(0, yaw, {k % 3 - 1.0, k % 4 - 1.5});
    const TrainingExample test = Rasterize(pose, 64);
    const GraspPixel g = GraspFromMap(test.shape, model.Predict(test.shape));
    const double x = ObjectX(pose, g.col, g.row);
    // Handle end: the far third of the handle (x < -kHandle / 6); head: x > kHandle / 2 - 4.
    const bool hit = handle_end_label > 0 ? x < -kHandle / 6 : x > kHandle / 2 - 4;
    hits += hit;
  }
  return hits;
}

TEST(AffordanceModel, LearnsTheHandleEndFromOneDemonstration) {
  EXPECT_GE(HitsOnTheDemonstratedEnd(1, 21), 11);
}

TEST(AffordanceModel, LearnsTheHeadWhenThatIsWhatWasDemonstrated) {
  // The opposite of the pretraining rule for T shapes (stem end +1): the head learns it anyway.
  EXPECT_GE(HitsOnTheDemonstratedEnd(-1, 22), 11);
}

TEST(AffordanceModel, SaveLoadRoundTripAndBadBytes) {
  const std::vector<TrainingExample> demo = {Rasterize(Hammer(1, 0.4), 64)};
  const AffordanceModel a = AffordanceModel::Train(demo, Fast(9));
  const std::string bytes = a.Save();
  const AffordanceModel b = AffordanceModel::Load(bytes);
  EXPECT_EQ(a.Weights(), b.Weights());
  const ShapeImage probe = Rasterize(Hammer(0, 1.0), 64).shape;
  EXPECT_EQ(a.Predict(probe).values, b.Predict(probe).values);
  EXPECT_EQ(b.Save(), bytes);
  EXPECT_EQ(a.PredictMcDropout(probe, 4, 3).stddev, b.PredictMcDropout(probe, 4, 3).stddev);  // same rate

  auto expect_error = [](const std::string& bad, const std::string& what) {
    try {
      AffordanceModel::Load(bad);
      ADD_FAILURE() << "no exception for " << what;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("Load"), std::string::npos) << e.what();
    }
  };
  expect_error("", "empty");
  expect_error("hello world, not a model at all", "text");
  expect_error(bytes.substr(0, bytes.size() / 2), "truncated");
  std::string corrupt = bytes;
  for (std::size_t i = 40; i < corrupt.size(); i += 7) corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5a);
  expect_error(corrupt, "corrupt archive");
  std::string version = bytes;
  version[14] = 9;
  expect_error(version, "version");
  EXPECT_THROW(AffordanceModel().Predict(probe), std::logic_error);
  ShapeImage small = probe;
  small.size = 32;
  small.pixels.resize(32 * 32);
  EXPECT_THROW(a.Predict(small), std::invalid_argument);
}

TEST(AffordanceModel, McDropoutGivesSeededMeanAndSpread) {
  const std::vector<TrainingExample> demo = {Rasterize(Hammer(1, 0.0), 64)};
  const AffordanceModel m = AffordanceModel::Train(demo, Fast(2));
  const ShapeImage probe = Rasterize(Hammer(0, 0.7), 64).shape;
  const UncertainGraspMap u = m.PredictMcDropout(probe, 16, 1);
  const UncertainGraspMap v = m.PredictMcDropout(probe, 16, 1);
  const UncertainGraspMap w = m.PredictMcDropout(probe, 16, 2);
  EXPECT_EQ(u.mean.values, v.mean.values);
  EXPECT_EQ(u.stddev, v.stddev);
  EXPECT_NE(u.mean.values, w.mean.values);
  const GraspMap det = m.Predict(probe);
  double spread = 0, diff = 0;
  for (std::size_t i = 0; i < det.values.size(); ++i) {
    spread += u.stddev[i];
    diff += std::abs(u.mean.values[i] - det.values[i]);
  }
  EXPECT_GT(spread / det.values.size(), 1e-3);
  EXPECT_LT(diff / det.values.size(), 0.1);
  EXPECT_THROW(m.PredictMcDropout(probe, 0, 1), std::invalid_argument);
}

TEST(AffordanceModel, BadInputs) {
  const std::vector<TrainingExample> demo = {Rasterize(Hammer(1, 0.0), 64)};
  TrainOptions o = Fast(1);
  o.encoder_file = "/nonexistent/encoder.pt";
  EXPECT_THROW(AffordanceModel::Train(demo, o), std::runtime_error);
  o.encoder_file = std::string(irl::test_support::AssetsDir()) + "/objects/cup.json";  // not a weight archive
  EXPECT_THROW(AffordanceModel::Train(demo, o), std::runtime_error);
  EXPECT_THROW(AffordanceModel::Train({}, Fast(1)), std::invalid_argument);
  std::vector<TrainingExample> mixed = demo;
  mixed.push_back(Rasterize(Hammer(1, 0.0), 32));
  EXPECT_THROW(AffordanceModel::Train(mixed, Fast(1)), std::invalid_argument);
}

TEST(PretrainEncoder, DeterministicBytesThatTrainingAccepts) {
  PretrainOptions p;
  p.shapes = 160;
  p.epochs = 1;
  const std::string a = PretrainEncoder(p), b = PretrainEncoder(p);
  EXPECT_EQ(a, b);
  p.seed += 1;
  EXPECT_NE(PretrainEncoder(p), a);
  // The shipped encoder is what scripts/pretrain_encoder.sh writes: a small archive of the same form.
  std::ifstream in(kEncoder, std::ios::binary);
  ASSERT_TRUE(in) << kEncoder;
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str().size(), a.size());
  EXPECT_LT(s.str().size(), 500u * 1024u);
}

}  // namespace
}  // namespace irl::agent::learning
