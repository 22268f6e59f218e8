// The trust methods of trust_uncertainty.h: the map-value baseline, the spread mapping on crafted
// maps, the weighted TrustNet ensemble, and MC dropout / deep ensemble tau rising on a shape the
// affordance network never saw.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/learning/synthetic_shapes.h"
#include "agent/learning/trust_uncertainty.h"
#include "tests/support/build_paths.h"

namespace irl::agent::learning {
namespace {

const std::string kEncoder = std::string(irl::test_support::AssetsDir()) + "/learning/encoder.pt";

TrainingExample Hammer(double yaw, Eigen::Vector2d offset = {0, 0}) {
  PlacedShape h = HammerShape(36, 6, 20, 7, 1, true);
  h.position = Eigen::Vector2d(31.5, 31.5) + offset;
  h.yaw_rad = yaw;
  return Rasterize(h, 64);
}

// Out of distribution for a hammer-trained network: a disc of radius 14 px (no handle, no head).
// (A plus-shaped cross of two hammer-like bars was tried too: MC dropout's tau did NOT rise on it,
// the network answers a bar with a bar's confident map, so it is not a check of "unseen".)
ShapeImage Disc(double, Eigen::Vector2d offset = {0, 0}) {
  PlacedShape s;
  Primitive p;
  p.kind = Primitive::Kind::kDisc;
  p.half = {14, 14};
  s.primitives = {p};
  s.position = Eigen::Vector2d(31.5, 31.5) + offset;
  return Rasterize(s, 64).shape;
}

GraspMap Flat(float v) {
  GraspMap m;
  m.size = 64;
  m.values.assign(64 * 64, v);
  return m;
}

TEST(MapValue, TauIsHalfOneMinusTheBestValue) {
  const auto e = MakeMapValueEstimator();
  EXPECT_EQ(e->method(), TrustMethod::kMapValue);
  GraspPixel g;
  g.valid = true;
  g.value = 0.6f;
  EXPECT_NEAR(e->Estimate({}, {}, g).tau, 0.2, 1e-7);
  g.value = -1.0f;
  EXPECT_NEAR(e->Estimate({}, {}, g).tau, 1.0, 1e-7);
  g.valid = false;
  EXPECT_EQ(e->Estimate({}, {}, g).tau, 1.0);
}

TEST(SpreadEstimate, StdAtTheGraspPixelAndArgmaxDisagreement) {
  const ShapeImage shape = Hammer(0.0).shape;
  int on = -1;
  for (int i = 0; i < 64 * 64 && on < 0; ++i)
    if (shape.pixels[i]) on = i;
  GraspPixel g;
  g.valid = true;
  g.col = on % 64;
  g.row = on / 64;
  SpreadOptions o;
  // Identical maps peaking at g: s = 0, d = 0.
  GraspMap peak = Flat(-0.5f);
  peak.values[on] = 0.8f;
  TrustEstimate e = SpreadEstimate(TrustMethod::kMcDropout, shape, g, {peak, peak, peak, peak}, o);
  EXPECT_EQ(e.spread, 0.0);
  EXPECT_EQ(e.disagreement, 0.0);
  EXPECT_EQ(e.tau, 0.0);
  // Values at g of 0.8, 0.8, 0.2, 0.2 (s = 0.3); the two low maps peak at 0.9 at a far object pixel,
  // regret (0.9 - 0.2) / 2 = 0.35 each, d = 0.175: tau = 0.5 * min(1, 0.6) + 0.5 * 0.175 = 0.3875.
  int far = -1;
  for (int i = 64 * 64 - 1; i >= 0 && far < 0; --i)
    if (shape.pixels[i]) far = i;
  GraspMap low = Flat(-0.5f);
  low.values[on] = 0.2f;
  low.values[far] = 0.9f;
  e = SpreadEstimate(TrustMethod::kMcDropout, shape, g, {peak, peak, low, low}, o);
  EXPECT_NEAR(e.spread, 0.3, 1e-6);
  EXPECT_NEAR(e.disagreement, 0.175, 1e-6);
  EXPECT_NEAR(e.tau, 0.3875, 1e-6);
  g.valid = false;
  EXPECT_EQ(SpreadEstimate(TrustMethod::kMcDropout, shape, g, {peak}, o).tau, 1.0);
  EXPECT_THROW(SpreadEstimate(TrustMethod::kMcDropout, shape, g, {}, o), std::invalid_argument);
}

class TrainedMethods : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TrainOptions o;
    o.encoder_file = kEncoder;
    o.tuples_per_demonstration = 1000;
    o.epochs = 2;
    o.seed = 3;
    members_ = new std::vector<AffordanceModel>(TrainEnsemble({Hammer(0.0)}, o, 5));
  }
  static void TearDownTestSuite() { delete members_; }
  static std::vector<AffordanceModel>* members_;

  // Mean tau of an estimator over 12 poses of a shape family.
  template <typename MakeShape>
  static double MeanTau(const TrustEstimator& e, MakeShape make) {
    double sum = 0;
    for (int k = 0; k < 12; ++k) {
      const ShapeImage s = make((15.0 + 30.0 * k) * M_PI / 180.0, Eigen::Vector2d(k % 3 - 1, k % 2));
      const GraspMap m = (*members_)[0].Predict(s);
      sum += e.Estimate(s, m, GraspFromMap(s, m)).tau;
    }
    return sum / 12;
  }
};
std::vector<AffordanceModel>* TrainedMethods::members_ = nullptr;

TEST_F(TrainedMethods, EnsembleMemberZeroIsThePlainTrainingAndMembersDiffer) {
  TrainOptions o;
  o.encoder_file = kEncoder;
  o.tuples_per_demonstration = 1000;
  o.epochs = 2;
  o.seed = 3;
  EXPECT_EQ(AffordanceModel::Train({Hammer(0.0)}, o).Weights(), (*members_)[0].Weights());
  EXPECT_NE((*members_)[1].Weights(), (*members_)[0].Weights());
  EXPECT_EQ(EnsembleMemberSeed(3, 0), 3u);
  EXPECT_NE(EnsembleMemberSeed(3, 1), EnsembleMemberSeed(3, 2));
}

TEST_F(TrainedMethods, McDropoutAndEnsembleTauRiseOnAnUnseenShape) {
  const auto mc = MakeMcDropoutEstimator((*members_)[0]);
  const auto ens = MakeEnsembleEstimator(*members_);
  auto hammer = [](double yaw, Eigen::Vector2d off) { return Hammer(yaw, off).shape; };
  auto disc = [](double yaw, Eigen::Vector2d off) { return Disc(yaw, off); };
  // Over 12 unseen poses of each: the hammer (the demonstrated object) vs the disc.
  const double mc_in = MeanTau(*mc, hammer), mc_out = MeanTau(*mc, disc);
  const double ens_in = MeanTau(*ens, hammer), ens_out = MeanTau(*ens, disc);
  RecordProperty("mc_in", std::to_string(mc_in));
  RecordProperty("mc_out", std::to_string(mc_out));
  RecordProperty("ens_in", std::to_string(ens_in));
  RecordProperty("ens_out", std::to_string(ens_out));
  std::printf("mc dropout tau: hammer %.3f, disc %.3f; ensemble tau: hammer %.3f, disc %.3f\n", mc_in, mc_out,
              ens_in, ens_out);
  // MC dropout's rise is the smaller one (measured with these options: tau 0.110 -> 0.125; the
  // ensemble's 0.273 -> 0.324).
  EXPECT_GT(mc_out, mc_in + 0.01);
  EXPECT_GT(ens_out, ens_in + 0.05);
  // Deterministic: the same decision gives the same tau.
  const ShapeImage s = Disc(0.0, {1, 2});
  const GraspMap m = (*members_)[0].Predict(s);
  const GraspPixel g = GraspFromMap(s, m);
  EXPECT_EQ(mc->Estimate(s, m, g).tau, mc->Estimate(s, m, g).tau);
  EXPECT_EQ(ens->Estimate(s, m, g).tau, ens->Estimate(s, m, g).tau);
}

TEST_F(TrainedMethods, WeightedTrustNetEnsembleIsTheMeanOfItsMembers) {
  const std::vector<TrainingExample> demos = {Hammer(0.0)};
  const auto cal = CalibrationSet((*members_)[0], demos, 64, 5);
  TrustNetOptions o;
  o.epochs = 5;
  const TrustNet a = TrustNet::Train(cal, o);
  o.gamma = 100;
  const TrustNet b = TrustNet::Train(cal, o);
  const auto single = MakeTrustNetEstimator(a);
  const auto both = MakeWeightedTrustNetEnsemble(a, b);
  EXPECT_EQ(both->method(), TrustMethod::kTrustNetWeightedEnsemble);
  const ShapeImage s = Disc(0.0, {-2, 1});
  const GraspMap m = (*members_)[0].Predict(s);
  const GraspPixel g = GraspFromMap(s, m);
  const TrustEstimate e = both->Estimate(s, m, g);
  EXPECT_EQ(e.member_tau[0], single->Estimate(s, m, g).tau);
  EXPECT_EQ(e.member_tau[1], b.Predict(s, m));
  EXPECT_DOUBLE_EQ(e.tau, 0.5 * (e.member_tau[0] + e.member_tau[1]));
  EXPECT_THROW(MakeTrustNetEstimator(TrustNet()), std::invalid_argument);
  EXPECT_THROW(MakeEnsembleEstimator({(*members_)[0]}), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::learning
