// TrustNet (trust_net.h): the weighted BCE of eq. A.2, deterministic training, risk appetite,
// learning a crafted failure rule, and the bytes (one intra-op thread).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "agent/learning/synthetic_shapes.h"
#include "agent/learning/trust_net.h"
#include "reports/trust_metrics.h"

namespace irl::agent::learning {
namespace {

TEST(WeightedBce, HandComputedExample) {
  // p = (0.8, 0.3, 0.6), y = (1, 0, 0):
  //   w_fail = 2: -(2 ln 0.8 + ln 0.7 + ln 0.4) / 3 = 0.5730842594804356
  //   plain BCE:  -(ln 0.8 + ln 0.7 + ln 0.4) / 3 = 0.49870307570903244
  //   w_fail = 2 and sample weights (0.5, 2, 1): -(0.5*2 ln 0.8 + 2 ln 0.7 + ln 0.4) / 3 = 0.6175947236886099
  const std::vector<double> p = {0.8, 0.3, 0.6};
  const std::vector<int> y = {1, 0, 0};
  EXPECT_NEAR(WeightedBce(p, y, 2.0, 1.0), 0.5730842594804356, 1e-7);
  EXPECT_NEAR(WeightedBce(p, y, 1.0, 1.0), 0.49870307570903244, 1e-7);
  EXPECT_NEAR(WeightedBce(p, y, 2.0, 1.0, {0.5, 2.0, 1.0}), 0.6175947236886099, 1e-7);
  // A certain right answer costs nothing, a certain wrong one is clamped at -ln(1e-12).
  EXPECT_NEAR(WeightedBce({1.0, 0.0}, {1, 0}, 1.0, 1.0), 0.0, 1e-12);
  EXPECT_NEAR(WeightedBce({0.0}, {1}, 1.0, 1.0), -std::log(1e-12), 1e-6);
}

TEST(WeightedBce, BadInputThrows) {
  EXPECT_THROW(WeightedBce({}, {}, 1, 1), std::invalid_argument);
  EXPECT_THROW(WeightedBce({0.5}, {1, 0}, 1, 1), std::invalid_argument);
  EXPECT_THROW(WeightedBce({1.5}, {1}, 1, 1), std::invalid_argument);
  EXPECT_THROW(WeightedBce({0.5}, {2}, 1, 1), std::invalid_argument);
  EXPECT_THROW(WeightedBce({0.5}, {1}, -1, 1), std::invalid_argument);
  EXPECT_THROW(WeightedBce({0.5}, {1}, 1, 1, {-1.0}), std::invalid_argument);
}

// A crafted calibration set: a bar at a random pose, G a bump of height v at a random object
// pixel (negative elsewhere); the decision is wrong iff v < 0.4 (a weak best pixel).
std::vector<TrustSample> Crafted(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TrustSample> out;
  for (int k = 0; k < n; ++k) {
    PlacedShape s;
    Primitive bar;
    bar.half = {14 + 6 * u(rng), 3 + 2 * u(rng)};
    s.primitives.push_back(bar);
    s.position = {28 + 8 * u(rng), 28 + 8 * u(rng)};
    s.yaw_rad = 6.28 * u(rng);
    TrustSample t;
    t.shape = Rasterize(s, 64).shape;
    std::vector<int> on;
    for (int i = 0; i < 64 * 64; ++i)
      if (t.shape.pixels[i]) on.push_back(i);
    const int at = on[static_cast<std::size_t>(u(rng) * on.size()) % on.size()];
    const double v = -0.2 + 1.2 * u(rng);
    t.map.size = 64;
    t.map.values.resize(64 * 64);
    for (int i = 0; i < 64 * 64; ++i) {
      const double d2 = std::pow(i % 64 - at % 64, 2) + std::pow(i / 64 - at / 64, 2);
      t.map.values[i] = static_cast<float>(-0.5 + (v + 0.5) * std::exp(-d2 / 18.0));
    }
    t.wrong = v < 0.4;
    out.push_back(std::move(t));
  }
  return out;
}

TrustNetOptions Quick(std::uint64_t seed, double gamma = 1.0) {
  TrustNetOptions o;
  o.epochs = 15;
  o.seed = seed;
  o.gamma = gamma;
  return o;
}

TEST(TrustNet, SameSeedSameWeightsDifferentSeedDifferentWeights) {
  const auto set = Crafted(96, 3);
  TrustNetReport rep;
  const TrustNet a = TrustNet::Train(set, Quick(5), &rep);
  const TrustNet b = TrustNet::Train(set, Quick(5));
  const TrustNet c = TrustNet::Train(set, Quick(6));
  const auto wa = a.Weights(), wb = b.Weights(), wc = c.Weights();
  ASSERT_EQ(wa.size(), wb.size());
  ASSERT_EQ(static_cast<int>(wa.size()), rep.parameters);
  EXPECT_EQ(std::memcmp(wa.data(), wb.data(), wa.size() * sizeof(float)), 0);
  EXPECT_EQ(a.Save(), b.Save());
  ASSERT_EQ(wa.size(), wc.size());
  EXPECT_NE(std::memcmp(wa.data(), wc.data(), wa.size() * sizeof(float)), 0);
  EXPECT_EQ(a.Predict(set[0].shape, set[0].map), b.Predict(set[0].shape, set[0].map));
  EXPECT_LT(rep.last_epoch_loss, rep.first_epoch_loss);
  EXPECT_EQ(rep.samples, 96);
  EXPECT_EQ(rep.steps, 15 * 3);  // 15 epochs of 96 samples in batches of 32
}

TEST(TrustNet, LearnsACraftedFailureRuleAndGammaRaisesTau) {
  const auto train = Crafted(256, 11), test = Crafted(128, 12);
  const TrustNet plain = TrustNet::Train(train, Quick(1, 1.0));
  const TrustNet cautious = TrustNet::Train(train, Quick(1, 100.0));
  EXPECT_DOUBLE_EQ(cautious.gamma(), 100.0);
  std::vector<reports::TrustDecision> d;
  double mean_plain = 0, mean_cautious = 0, min_fail_cautious = 1, min_fail_plain = 1;
  for (const auto& t : test) {
    const double tp = plain.Predict(t.shape, t.map), tc = cautious.Predict(t.shape, t.map);
    ASSERT_GE(tp, 0.0);
    ASSERT_LE(tp, 1.0);
    d.push_back({tp, t.wrong});
    mean_plain += tp / test.size();
    mean_cautious += tc / test.size();
    if (t.wrong) {
      min_fail_cautious = std::min(min_fail_cautious, tc);
      min_fail_plain = std::min(min_fail_plain, tp);
    }
  }
  const auto auroc = reports::Auroc(reports::FullRocCurve(d));
  ASSERT_TRUE(auroc.has_value());
  EXPECT_GT(*auroc, 0.9);
  // Risk appetite: a missed failure costs 100 times more, so tau rises overall and on failures.
  EXPECT_GT(mean_cautious, mean_plain + 0.1);
  EXPECT_GT(min_fail_cautious, min_fail_plain);
}

TEST(TrustNet, SaveLoadRoundTripAndBadBytesThrow) {
  const auto set = Crafted(64, 4);
  const TrustNet a = TrustNet::Train(set, Quick(9, 100.0));
  const std::string bytes = a.Save();
  const TrustNet b = TrustNet::Load(bytes);
  EXPECT_EQ(b.Save(), bytes);
  EXPECT_EQ(b.input_size(), 64);
  EXPECT_DOUBLE_EQ(b.gamma(), 100.0);
  for (const auto& t : set) EXPECT_EQ(a.Predict(t.shape, t.map), b.Predict(t.shape, t.map));

  EXPECT_THROW(TrustNet::Load(""), std::runtime_error);
  EXPECT_THROW(TrustNet::Load("IRLAFFORDANCE\n" + bytes.substr(12)), std::runtime_error);
  EXPECT_THROW(TrustNet::Load(bytes.substr(0, bytes.size() - 1)), std::runtime_error);
  EXPECT_THROW(TrustNet::Load(bytes + "x"), std::runtime_error);
  std::string version = bytes;
  version[12] = 9;
  EXPECT_THROW(TrustNet::Load(version), std::runtime_error);
  std::string corrupt = bytes;
  for (std::size_t i = 28; i < 60 && i < corrupt.size(); ++i) corrupt[i] = '\x5a';  // the archive's zip header
  EXPECT_THROW(TrustNet::Load(corrupt), std::runtime_error);
  EXPECT_FALSE(TrustNet().Valid());
  EXPECT_THROW(TrustNet().Predict(set[0].shape, set[0].map), std::logic_error);
}

TEST(TrustNet, BadTrainingInputThrows) {
  EXPECT_THROW(TrustNet::Train({}, Quick(1)), std::invalid_argument);
  auto set = Crafted(4, 1);
  TrustNetOptions o = Quick(1);
  o.gamma = 0;
  EXPECT_THROW(TrustNet::Train(set, o), std::invalid_argument);
  set[1].map.values.pop_back();
  EXPECT_THROW(TrustNet::Train(set, Quick(1)), std::invalid_argument);
  const TrustNet net = TrustNet::Train(Crafted(8, 1), Quick(1));
  ShapeImage small;
  small.size = 32;
  small.pixels.assign(32 * 32, 0);
  GraspMap m;
  m.size = 32;
  m.values.assign(32 * 32, 0.0f);
  EXPECT_THROW(net.Predict(small, m), std::invalid_argument);
}

// The same bars, a failure iff the object is tall (a height the shape and the map cannot show):
// the network sees it only through the sensed heights of its gripper frame.
std::vector<TrustSample> TallFails(int n, std::uint64_t seed) {
  std::vector<TrustSample> out = Crafted(n, seed);
  std::mt19937_64 rng(seed + 1000);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (TrustSample& t : out) {
    const bool tall = u(rng) < 0.5;
    SensedHeights h;
    h.height_m.assign(t.shape.pixels.size(), 0.0f);
    h.missing.assign(t.shape.pixels.size(), 0.0f);
    for (std::size_t i = 0; i < h.height_m.size(); ++i)
      if (t.shape.pixels[i]) h.height_m[i] = tall ? 0.08f : 0.02f;
    t.sensed = std::move(h);
    t.wrong = tall;
  }
  return out;
}

TEST(TrustNet, SeesHeightsOnlyWhenTrainedWithThem) {
  const auto train = TallFails(128, 21), test = TallFails(64, 22);
  const TrustNet net = TrustNet::Train(train, Quick(2));
  EXPECT_TRUE(net.trained_with_heights());
  std::vector<reports::TrustDecision> d;
  for (const auto& t : test) d.push_back({net.Predict(t.shape, t.map, nullptr, &*t.sensed), t.wrong});
  const auto auroc = reports::Auroc(reports::FullRocCurve(d));
  ASSERT_TRUE(auroc.has_value());
  EXPECT_GT(*auroc, 0.95);
  const TrustNet loaded = TrustNet::Load(net.Save());
  EXPECT_TRUE(loaded.trained_with_heights());
  EXPECT_EQ(loaded.PredictLogit(test[0].shape, test[0].map, nullptr, &*test[0].sensed),
            net.PredictLogit(test[0].shape, test[0].map, nullptr, &*test[0].sensed));
  // Trained without heights, a network ignores them.
  const auto flat = Crafted(64, 23);
  const TrustNet plain = TrustNet::Train(flat, Quick(3));
  EXPECT_FALSE(plain.trained_with_heights());
  EXPECT_FALSE(TrustNet::Load(plain.Save()).trained_with_heights());
  EXPECT_EQ(plain.PredictLogit(test[0].shape, test[0].map, nullptr, &*test[0].sensed),
            plain.PredictLogit(test[0].shape, test[0].map));
}

}  // namespace
}  // namespace irl::agent::learning
