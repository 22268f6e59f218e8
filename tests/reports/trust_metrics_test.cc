// The failure-prediction metrics against every test vector of
// /work/shared/reference/trust-metrics-definitions.md (section 3: M = 4, t = 0.5, beta = 0.25),
// to 1e-9, with the expected values written as the exact fractions the reference derives by
// hand; plus the edge cases of its section 2.
#include "reports/trust_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace irl::reports {
namespace {

using nlohmann::json;

constexpr double kTol = 1e-9;

std::vector<TrustDecision> Decisions(const std::vector<double>& tau, const std::vector<int>& wrong) {
  std::vector<TrustDecision> d;
  for (std::size_t i = 0; i < tau.size(); ++i) d.push_back({tau[i], wrong.at(i) != 0});
  return d;
}

// The options of the reference's vectors.
TrustMetricsOptions ReferenceOptions() {
  TrustMetricsOptions o;
  o.threshold = 0.5;
  o.beta = 0.25;
  o.bins = 4;
  return o;
}

// AURC* = r + (1 - r) ln(1 - r).
double AurcStar(double r) { return r + (1.0 - r) * std::log(1.0 - r); }

// The full ROC curve as (FPR, TPR) pairs.
std::vector<std::pair<double, double>> RocPairs(const TrustMetrics& m) {
  std::vector<std::pair<double, double>> out;
  for (const RocPoint& p : m.roc.points) out.emplace_back(*m.roc.Fpr(p), *m.roc.Tpr(p));
  return out;
}

void ExpectRoc(const TrustMetrics& m, const std::vector<double>& fpr, const std::vector<double>& tpr) {
  const auto pairs = RocPairs(m);
  ASSERT_EQ(pairs.size(), fpr.size());
  for (std::size_t i = 0; i < fpr.size(); ++i) {
    EXPECT_NEAR(pairs[i].first, fpr[i], kTol) << "point " << i;
    EXPECT_NEAR(pairs[i].second, tpr[i], kTol) << "point " << i;
  }
}

void ExpectTable(const Contingency& c, int tp, int fp, int tn, int fn) {
  EXPECT_EQ(c.tp, tp);
  EXPECT_EQ(c.fp, fp);
  EXPECT_EQ(c.tn, tn);
  EXPECT_EQ(c.fn, fn);
}

void ExpectRiskCoverage(const TrustMetrics& m, const std::vector<double>& coverage,
                        const std::vector<double>& risk) {
  ASSERT_EQ(m.risk_coverage.size(), coverage.size());
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    EXPECT_NEAR(m.risk_coverage[i].coverage, coverage[i], kTol) << "point " << i;
    EXPECT_NEAR(m.risk_coverage[i].risk, risk[i], kTol) << "point " << i;
  }
}

// --- V1 (perfect) ---------------------------------------------------------------------------
TEST(TrustMetricsReference, V1Perfect) {
  const auto d = Decisions({.1, .2, .3, .4, .6, .7, .8, .9}, {0, 0, 0, 0, 0, 1, 1, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  EXPECT_EQ(m.n, 8);
  EXPECT_EQ(m.failures, 3);
  // Full ROC: (0,0),(0,1/3),(0,2/3),(0,1),(.2,1)...(1,1).
  ExpectRoc(m, {0, 0, 0, 0, .2, .4, .6, .8, 1}, {0, 1. / 3, 2. / 3, 1, 1, 1, 1, 1, 1});
  EXPECT_NEAR(*m.auroc, 1.0, kTol);
  EXPECT_NEAR(*m.fpr_at_95_tpr, 0.0, kTol);
  ASSERT_TRUE(m.at_beta_fpr);
  EXPECT_NEAR(m.at_beta_fpr->tpr, 1.0, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->threshold, .7, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->npv, 1.0, kTol);  // GS
  EXPECT_NEAR(*m.cn_fpr_at_95_tpr, 0.0, kTol);
  ExpectTable(m.at_threshold, 3, 1, 4, 0);
  EXPECT_NEAR(*m.at_threshold.acc, .875, kTol);
  EXPECT_NEAR(*m.at_threshold.npv, 1.0, kTol);
  // RC risks for k = 1..8: 0,0,0,0,0,1/6,2/7,3/8.
  ExpectRiskCoverage(m, {1. / 8, 2. / 8, 3. / 8, 4. / 8, 5. / 8, 6. / 8, 7. / 8, 1},
                     {0, 0, 0, 0, 0, 1. / 6, 2. / 7, 3. / 8});
  const double aurc = (1. / 6 + 2. / 7 + 3. / 8) / 8;
  EXPECT_NEAR(*m.aurc, aurc, kTol);
  EXPECT_NEAR(*m.aurc, .103423, 5e-7);  // the reference's rounding
  EXPECT_NEAR(*m.e_aurc, aurc - AurcStar(.375), kTol);
  EXPECT_NEAR(*m.e_aurc, .022175, 5e-7);
  // The exact discrete oracle gives 0 for a perfect ranking.
  EXPECT_NEAR(*m.e_aurc_optimal, 0.0, kTol);
  EXPECT_NEAR(*m.calibration.ece, .2, kTol);
  EXPECT_NEAR(*m.calibration.mce, .35, kTol);
  EXPECT_NEAR(*m.brier, .1, kTol);
  EXPECT_NEAR(*m.ap_errors, 1.0, kTol);
  EXPECT_NEAR(*m.ap_success, 1.0, kTol);
}

// --- V2 (mixed, no ties) --------------------------------------------------------------------
TEST(TrustMetricsReference, V2MixedNoTies) {
  const auto d = Decisions({.05, .15, .35, .45, .55, .65, .85, .95}, {0, 0, 1, 0, 0, 1, 0, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  EXPECT_NEAR(*m.auroc, 11. / 15, kTol);
  ExpectRoc(m, {0, 0, .2, .2, .4, .6, .6, .8, 1}, {0, 1. / 3, 1. / 3, 2. / 3, 2. / 3, 2. / 3, 1, 1, 1});
  EXPECT_NEAR(*m.fpr_at_95_tpr, .6, kTol);
  ASSERT_TRUE(m.at_beta_fpr);
  EXPECT_NEAR(m.at_beta_fpr->tpr, 2. / 3, kTol);
  EXPECT_NEAR(m.at_beta_fpr->fpr, .2, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->threshold, .65, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->npv, .8, kTol);
  EXPECT_NEAR(*m.cn_fpr_at_95_tpr, 2. / 3, kTol);
  ExpectTable(m.at_threshold, 2, 2, 3, 1);
  EXPECT_NEAR(*m.at_threshold.acc, .625, kTol);
  EXPECT_NEAR(*m.at_threshold.npv, .75, kTol);
  EXPECT_NEAR(*m.ap_errors, (1 + 2. / 3 + .5) / 3, kTol);
  EXPECT_NEAR(*m.ap_success, (1 + 1 + .75 + .8 + 5. / 7) / 5, kTol);
  ExpectRiskCoverage(m, {1. / 8, 2. / 8, 3. / 8, 4. / 8, 5. / 8, 6. / 8, 7. / 8, 1},
                     {0, 0, 1. / 3, 1. / 4, 1. / 5, 1. / 3, 2. / 7, 3. / 8});
  const double aurc = (1. / 3 + 1. / 4 + 1. / 5 + 1. / 3 + 2. / 7 + 3. / 8) / 8;
  EXPECT_NEAR(*m.aurc, aurc, kTol);
  EXPECT_NEAR(*m.aurc, .222173, 5e-7);
  EXPECT_NEAR(*m.e_aurc, aurc - AurcStar(.375), kTol);
  EXPECT_NEAR(*m.e_aurc, .140925, 5e-7);
  EXPECT_NEAR(*m.calibration.ece, .25 * (.1 + .1 + .1 + .4), kTol);
  EXPECT_NEAR(*m.calibration.ece, .175, kTol);
  EXPECT_NEAR(*m.calibration.mce, .4, kTol);
  EXPECT_NEAR(*m.brier, 1.8 / 8, kTol);
}

// --- V3 (cross-class ties) ------------------------------------------------------------------
TEST(TrustMetricsReference, V3CrossClassTies) {
  const auto d = Decisions({.2, .2, .5, .5, .5, .8, .8, .8}, {0, 1, 0, 0, 1, 0, 1, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  ExpectRoc(m, {0, .25, .75, 1}, {0, .5, .75, 1});
  EXPECT_NEAR(*m.auroc, (0.5 + 2 + 3.5 + 3.5) / 16, kTol);
  EXPECT_NEAR(*m.auroc, .59375, kTol);
  EXPECT_NEAR(*m.fpr_at_95_tpr, 1.0, kTol);
  ASSERT_TRUE(m.at_beta_fpr);
  EXPECT_NEAR(m.at_beta_fpr->tpr, .5, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->threshold, .8, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->npv, .6, kTol);
  EXPECT_NEAR(*m.cn_fpr_at_95_tpr, 1.0, kTol);
  ExpectTable(m.at_threshold, 3, 3, 1, 1);
  EXPECT_NEAR(*m.at_threshold.acc, .5, kTol);
  EXPECT_NEAR(*m.at_threshold.npv, .5, kTol);
  EXPECT_NEAR(*m.ap_errors, .5 * 2. / 3 + .25 * .5 + .25 * .5, kTol);
  EXPECT_NEAR(*m.ap_success, .25 * .5 + .5 * .6 + .25 * .5, kTol);
  ExpectRiskCoverage(m, {.25, .625, 1}, {.5, .4, .5});
  EXPECT_NEAR(*m.aurc, 2. / 8 * .5 + 3. / 8 * .4 + 3. / 8 * .5, kTol);
  EXPECT_NEAR(*m.aurc, .4625, kTol);
  EXPECT_NEAR(*m.e_aurc, .4625 - AurcStar(.5), kTol);
  EXPECT_NEAR(*m.e_aurc, .309074, 5e-7);
  EXPECT_NEAR(*m.calibration.ece, 2. / 8 * .3 + 3. / 8 * (1. / 6) + 3. / 8 * (2. / 15), kTol);
  EXPECT_NEAR(*m.calibration.ece, .1875, kTol);
  EXPECT_NEAR(*m.calibration.mce, .3, kTol);
  // tau = .5 is in Guo's bin 2 = (.25, .5] (torchmetrics would put it in bin 3).
  EXPECT_EQ(m.calibration.bins[1].count, 3);
  EXPECT_EQ(m.calibration.bins[2].count, 0);
  EXPECT_NEAR(*m.brier, .26875, kTol);
}

// --- V4 (bin edges) -------------------------------------------------------------------------
TEST(TrustMetricsReference, V4BinEdges) {
  const auto d = Decisions({0, 0, .25, .5, .5, .75, 1, 1}, {0, 1, 0, 1, 0, 1, 1, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  EXPECT_NEAR(*m.auroc, 12. / 15, kTol);
  EXPECT_NEAR(*m.fpr_at_95_tpr, 1.0, kTol);
  ASSERT_TRUE(m.at_beta_fpr);
  EXPECT_NEAR(m.at_beta_fpr->tpr, .6, kTol);
  EXPECT_NEAR(m.at_beta_fpr->fpr, 0.0, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->threshold, .75, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->npv, .6, kTol);
  EXPECT_NEAR(*m.cn_fpr_at_95_tpr, .4, kTol);
  ExpectTable(m.at_threshold, 4, 1, 2, 1);
  EXPECT_NEAR(*m.at_threshold.acc, .75, kTol);
  EXPECT_NEAR(*m.at_threshold.npv, 2. / 3, kTol);
  EXPECT_NEAR(*m.ap_errors, .885, kTol);
  EXPECT_NEAR(*m.ap_success, 1. / 6 + 2. / 9 + 1. / 5, kTol);
  EXPECT_NEAR(*m.ap_success, .588889, 5e-7);
  ExpectRiskCoverage(m, {.25, .375, .625, .75, 1}, {.5, 1. / 3, .4, .5, .625});
  const double aurc = (2 * .5 + 1 * (1. / 3) + 2 * .4 + 1 * .5 + 2 * .625) / 8;
  EXPECT_NEAR(*m.aurc, aurc, kTol);
  EXPECT_NEAR(*m.aurc, .485417, 5e-7);
  EXPECT_NEAR(*m.e_aurc, aurc - AurcStar(.625), kTol);
  EXPECT_NEAR(*m.e_aurc, .228228, 5e-7);
  // Guo's rule with tau = 0 in bin 1: {0, 0, .25} gap .25 (3/8) plus {.75} gap .25 (1/8).
  EXPECT_NEAR(*m.calibration.ece, .25 * 3 / 8 + .25 / 8, kTol);
  EXPECT_NEAR(*m.calibration.ece, .125, kTol);
  EXPECT_NEAR(*m.calibration.mce, .25, kTol);
  // Not the gpleiss (zeros dropped: .0625) nor the torchmetrics ([lo, hi): .1875) value.
  EXPECT_GT(std::fabs(*m.calibration.ece - .0625), 1e-3);
  EXPECT_GT(std::fabs(*m.calibration.ece - .1875), 1e-3);
  EXPECT_EQ(m.calibration.bins[0].count, 3);  // 0, 0, .25
  EXPECT_EQ(m.calibration.bins[1].count, 2);  // .5, .5
  EXPECT_EQ(m.calibration.bins[2].count, 1);  // .75
  EXPECT_EQ(m.calibration.bins[3].count, 2);  // 1, 1
  EXPECT_NEAR(*m.brier, 1.625 / 8, kTol);
}

// --- V5 / V5b (one class only) --------------------------------------------------------------
TEST(TrustMetricsReference, V5NoFailures) {
  const auto d = Decisions({.1, .3, .6, .9}, {0, 0, 0, 0});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  EXPECT_FALSE(m.auroc);
  EXPECT_FALSE(m.fpr_at_95_tpr);
  EXPECT_FALSE(m.at_beta_fpr);
  EXPECT_FALSE(m.cn_fpr_at_95_tpr);
  EXPECT_FALSE(m.ap_errors);
  EXPECT_NEAR(*m.at_threshold.acc, .5, kTol);
  EXPECT_NEAR(*m.at_threshold.npv, 1.0, kTol);
  EXPECT_FALSE(m.at_threshold.tpr);
  EXPECT_NEAR(*m.at_threshold.fpr, .5, kTol);
  EXPECT_NEAR(*m.aurc, 0.0, kTol);
  EXPECT_NEAR(*m.e_aurc, 0.0, kTol);
  EXPECT_NEAR(*m.calibration.ece, .25 * (.1 + .3 + .6 + .9), kTol);
  EXPECT_NEAR(*m.calibration.ece, .475, kTol);
  EXPECT_NEAR(*m.calibration.mce, .9, kTol);
  EXPECT_NEAR(*m.brier, .3175, kTol);
}

TEST(TrustMetricsReference, V5bOnlyFailures) {
  const auto d = Decisions({.1, .3, .6, .9}, {1, 1, 1, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  EXPECT_FALSE(m.auroc);
  EXPECT_FALSE(m.fpr_at_95_tpr);
  EXPECT_FALSE(m.at_beta_fpr);
  EXPECT_NEAR(*m.aurc, 1.0, kTol);
  EXPECT_NEAR(*m.e_aurc, 0.0, kTol);  // the proposed rule: (1 - r) ln(1 - r) = 0 at r = 1
  EXPECT_NEAR(*m.at_threshold.acc, .5, kTol);
  EXPECT_NEAR(*m.at_threshold.npv, 0.0, kTol);
  EXPECT_NEAR(*m.calibration.ece, .525, kTol);
  EXPECT_NEAR(*m.brier, .3675, kTol);
  EXPECT_NEAR(*m.ap_errors, 1.0, kTol);
  EXPECT_FALSE(m.ap_success);
}

// --- V6 (constant tau) ----------------------------------------------------------------------
TEST(TrustMetricsReference, V6ConstantTau) {
  const auto d = Decisions({.5, .5, .5, .5}, {0, 1, 0, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  ExpectRoc(m, {0, 1}, {0, 1});
  EXPECT_NEAR(*m.auroc, .5, kTol);
  EXPECT_NEAR(*m.fpr_at_95_tpr, 1.0, kTol);
  ASSERT_TRUE(m.at_beta_fpr);
  EXPECT_NEAR(m.at_beta_fpr->tpr, 0.0, kTol);  // the origin
  EXPECT_FALSE(m.at_beta_fpr->threshold);      // +inf: ask nobody
  EXPECT_NEAR(*m.at_beta_fpr->npv, .5, kTol);
  ExpectTable(m.at_threshold, 2, 2, 0, 0);  // all are asked
  EXPECT_NEAR(*m.at_threshold.acc, .5, kTol);
  EXPECT_FALSE(m.at_threshold.npv);  // nothing acted on
  ExpectRiskCoverage(m, {1}, {.5});   // a single RC point
  EXPECT_NEAR(*m.aurc, .5, kTol);
  EXPECT_NEAR(*m.e_aurc, .5 - AurcStar(.5), kTol);
  EXPECT_NEAR(*m.e_aurc, .346574, 5e-7);
  EXPECT_NEAR(*m.calibration.ece, 0.0, kTol);
  EXPECT_NEAR(*m.calibration.mce, 0.0, kTol);
  EXPECT_NEAR(*m.brier, .25, kTol);
  EXPECT_NEAR(*m.ap_errors, .5, kTol);
  EXPECT_NEAR(*m.ap_success, .5, kTol);
}

// --- Properties and edge cases --------------------------------------------------------------

// AUROC equals the Mann-Whitney count, computed directly.
TEST(TrustMetrics, AurocIsMannWhitney) {
  const auto d = Decisions({.3, .3, .1, .9, .9, .5, .7, .2, .7, .3, .5, .0},
                           {1, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0});
  double wins = 0;
  int p = 0, n = 0;
  for (const auto& a : d) {
    if (!a.wrong) continue;
    ++p;
    for (const auto& b : d) {
      if (b.wrong) continue;
      wins += a.tau > b.tau ? 1.0 : a.tau == b.tau ? 0.5 : 0.0;
    }
  }
  for (const auto& b : d) n += b.wrong ? 0 : 1;
  EXPECT_NEAR(*Auroc(FullRocCurve(d)), wins / (p * n), kTol);
}

// Every metric depends on the decisions, not on their order (ties are grouped).
TEST(TrustMetrics, OrderDoesNotMatter) {
  auto d = Decisions({.2, .2, .5, .5, .5, .8, .8, .8, 0, 1}, {0, 1, 0, 0, 1, 0, 1, 1, 1, 0});
  const std::string a = TrustMetricsJson(ComputeTrustMetrics(d)).dump();
  std::reverse(d.begin(), d.end());
  EXPECT_EQ(TrustMetricsJson(ComputeTrustMetrics(d)).dump(), a);
  std::rotate(d.begin(), d.begin() + 3, d.end());
  EXPECT_EQ(TrustMetricsJson(ComputeTrustMetrics(d)).dump(), a);
}

TEST(TrustMetrics, NoDecisionsGiveNullsNotNaN) {
  const TrustMetrics m = ComputeTrustMetrics({}, ReferenceOptions());
  EXPECT_EQ(m.n, 0);
  EXPECT_FALSE(m.auroc);
  EXPECT_FALSE(m.aurc);
  EXPECT_FALSE(m.e_aurc);
  EXPECT_FALSE(m.calibration.ece);
  EXPECT_FALSE(m.brier);
  EXPECT_FALSE(m.at_threshold.acc);
  EXPECT_FALSE(m.at_threshold.npv);
  const json j = TrustMetricsJson(m);
  for (const char* key : {"auroc", "aurc", "e_aurc", "fpr_at_95_tpr", "tpr_at_beta_fpr", "gs_at_beta_fpr",
                          "ece", "mce", "brier", "roc", "reliability"}) {
    EXPECT_TRUE(j.at(key).is_null()) << key;
  }
  EXPECT_TRUE(j.at("at_threshold").at("acc").is_null());
  EXPECT_EQ(j.at("n"), 0);
  EXPECT_EQ(j.at("risk_coverage"), json::array());
}

TEST(TrustMetrics, SingleDecision) {
  for (int wrong : {0, 1}) {
    const TrustMetrics m = ComputeTrustMetrics(Decisions({.7}, {wrong}), ReferenceOptions());
    EXPECT_FALSE(m.auroc) << wrong;
    EXPECT_FALSE(m.at_beta_fpr);
    EXPECT_NEAR(*m.aurc, wrong, kTol);
    EXPECT_NEAR(*m.e_aurc, 0.0, kTol);
    ExpectTable(m.at_threshold, wrong, 1 - wrong, 0, 0);
    EXPECT_FALSE(m.at_threshold.npv);
    EXPECT_NEAR(*m.at_threshold.acc, wrong, kTol);
    EXPECT_NEAR(*m.calibration.ece, wrong ? .3 : .7, kTol);
    EXPECT_NEAR(*m.brier, wrong ? .09 : .49, kTol);
  }
}

TEST(TrustMetrics, AllTiedMixedClasses) {
  const auto d = Decisions({.3, .3, .3, .3, .3}, {1, 0, 0, 0, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  ExpectRoc(m, {0, 1}, {0, 1});
  EXPECT_NEAR(*m.auroc, .5, kTol);
  EXPECT_NEAR(*m.fpr_at_95_tpr, 1.0, kTol);
  EXPECT_NEAR(m.at_beta_fpr->tpr, 0.0, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->npv, .6, kTol);  // nobody asked: 3 of 5 grasps succeed
  ExpectRiskCoverage(m, {1}, {.4});
  EXPECT_NEAR(*m.aurc, .4, kTol);
  // At t = .5 nobody is asked: NPV = the success rate, PPV undefined.
  ExpectTable(m.at_threshold, 0, 0, 3, 2);
  EXPECT_NEAR(*m.at_threshold.npv, .6, kTol);
  EXPECT_FALSE(m.at_threshold.ppv);
  EXPECT_NEAR(*m.calibration.ece, .1, kTol);
}

TEST(TrustMetrics, NothingActedOnAtALowThreshold) {
  const auto d = Decisions({.1, .4, .6, .9}, {0, 1, 0, 1});
  TrustMetricsOptions o = ReferenceOptions();
  o.threshold = 0.05;
  const TrustMetrics m = ComputeTrustMetrics(d, o);
  ExpectTable(m.at_threshold, 2, 2, 0, 0);
  EXPECT_FALSE(m.at_threshold.npv);
  EXPECT_NEAR(*m.at_threshold.tpr, 1.0, kTol);
  EXPECT_NEAR(*m.at_threshold.fpr, 1.0, kTol);
  EXPECT_TRUE(TrustMetricsJson(m)["at_threshold"]["npv"].is_null());
}

// The threshold is inclusive: tau == t is asked (sklearn's rule).
TEST(TrustMetrics, AskIffTauAtLeastThreshold) {
  const Contingency c = AtThreshold(Decisions({.5, .5, .49999}, {1, 0, 1}), .5);
  ExpectTable(c, 1, 1, 0, 1);
}

// FPR@95 uses the full curve: dropping collinear points could remove the admissible one.
TEST(TrustMetrics, OperatingPointsUseTheFullCurve) {
  // 20 failures and 20 successes: the 19th failure (TPR .95) comes right after the 1st success.
  std::vector<TrustDecision> d;
  for (int i = 0; i < 18; ++i) d.push_back({0.99 - 0.01 * i, true});
  d.push_back({0.80, false});
  d.push_back({0.79, true});
  d.push_back({0.78, true});
  for (int i = 1; i < 20; ++i) d.push_back({0.70 - 0.01 * i, false});
  const TrustMetrics m = ComputeTrustMetrics(d);
  EXPECT_NEAR(*m.fpr_at_95_tpr, 1. / 20, kTol);
  // beta = .15 of 20 successes = 3 false positives: all 20 failures are found by then.
  EXPECT_NEAR(m.at_beta_fpr->tpr, 1.0, kTol);
  EXPECT_NEAR(m.at_beta_fpr->fpr, 1. / 20, kTol);  // the lowest FPR with the highest TPR
  EXPECT_NEAR(*m.at_beta_fpr->threshold, .78, kTol);
  EXPECT_NEAR(*m.at_beta_fpr->npv, 1.0, kTol);
}

// tau outside [0, 1] is not a probability: ranking metrics stand, calibration is undefined.
TEST(TrustMetrics, TauOutsideTheUnitIntervalHasNoCalibration) {
  const auto d = Decisions({-2.0, 0.5, 3.0, 7.5}, {0, 0, 1, 1});
  const TrustMetrics m = ComputeTrustMetrics(d, ReferenceOptions());
  EXPECT_NEAR(*m.auroc, 1.0, kTol);
  EXPECT_NEAR(*m.aurc, (0 + 0 + 1. / 3 + 2. / 4) / 4, kTol);
  ExpectTable(m.at_threshold, 2, 1, 1, 0);
  EXPECT_FALSE(m.calibration.ece);
  EXPECT_FALSE(m.calibration.mce);
  EXPECT_FALSE(m.brier);
  const json j = TrustMetricsJson(m);
  EXPECT_TRUE(j["ece"].is_null());
  EXPECT_TRUE(j["reliability"].is_null());
  // The histogram spans the data: [-2, 7.5] in 4 bins.
  const auto edges = j["tau_histogram"]["edges"].get<std::vector<double>>();
  ASSERT_EQ(edges.size(), 5u);
  EXPECT_EQ(edges.front(), -2.0);
  EXPECT_EQ(edges.back(), 7.5);
  // Edges -2, .375, 2.75, 5.125, 7.5.
  EXPECT_EQ(j["tau_histogram"]["counts_right"], json({1, 1, 0, 0}));
  EXPECT_EQ(j["tau_histogram"]["counts_wrong"], json({0, 0, 1, 1}));
}

// Huge finite tau do not overflow the histogram edges.
TEST(TrustMetrics, ExtremeFiniteTau) {
  const double big = 1.7e308;
  const auto d = Decisions({-big, big, 0.0}, {0, 1, 0});
  const TrustMetrics m = ComputeTrustMetrics(d);
  EXPECT_NEAR(*m.auroc, 1.0, kTol);
  for (double e : m.histogram.edges) EXPECT_TRUE(std::isfinite(e));
  EXPECT_EQ(TrustMetricsJson(m).dump().find("NaN"), std::string::npos);
}

TEST(TrustMetrics, BinsAreLeftOpenRightClosedWithZeroInTheFirst) {
  const std::vector<double> e = CalibrationEdges(10);
  EXPECT_EQ(BinIndex(e, 0.0), 0);
  EXPECT_EQ(BinIndex(e, 0.1), 0);   // (0, .1]
  EXPECT_EQ(BinIndex(e, 0.1000001), 1);
  EXPECT_EQ(BinIndex(e, 0.3), 2);   // 0.3 * 10 is not exactly 3, but 0.3 == 3/10
  EXPECT_EQ(BinIndex(e, 0.7), 6);   // 0.7 * 10 > 7 in doubles; still bin (.6, .7]
  EXPECT_EQ(BinIndex(e, 1.0), 9);
  EXPECT_EQ(BinIndex(CalibrationEdges(1), 0.0), 0);
  EXPECT_EQ(BinIndex(CalibrationEdges(1), 1.0), 0);
}

TEST(TrustMetrics, OneBinEceIsTheGapOfTheMeans) {
  TrustMetricsOptions o;
  o.bins = 1;
  const TrustMetrics m = ComputeTrustMetrics(Decisions({.1, .2, .9}, {0, 1, 1}), o);
  EXPECT_NEAR(*m.calibration.ece, std::fabs(2. / 3 - 1.2 / 3), kTol);
  EXPECT_NEAR(*m.calibration.mce, *m.calibration.ece, kTol);
}

TEST(TrustMetrics, BadInputThrows) {
  EXPECT_THROW(ComputeTrustMetrics(Decisions({.1, NAN}, {0, 1})), std::invalid_argument);
  EXPECT_THROW(ComputeTrustMetrics(Decisions({INFINITY}, {0})), std::invalid_argument);
  EXPECT_THROW(FullRocCurve(Decisions({-INFINITY}, {0})), std::invalid_argument);
  TrustMetricsOptions o;
  o.bins = 0;
  EXPECT_THROW(ComputeTrustMetrics({}, o), std::invalid_argument);
  o = {};
  o.beta = 1.5;
  EXPECT_THROW(ComputeTrustMetrics({}, o), std::invalid_argument);
  o.beta = NAN;
  EXPECT_THROW(ComputeTrustMetrics({}, o), std::invalid_argument);
  o = {};
  o.threshold = NAN;
  EXPECT_THROW(ComputeTrustMetrics({}, o), std::invalid_argument);
}

// The JSON object: the keys of `irlbench metrics`, in the shape report.html plots.
TEST(TrustMetricsJson, KeysAndShapes) {
  const auto d = Decisions({.05, .15, .35, .45, .55, .65, .85, .95}, {0, 0, 1, 0, 0, 1, 0, 1});
  const json j = TrustMetricsJson(ComputeTrustMetrics(d, ReferenceOptions()));
  for (const char* key : {"n", "failures", "successes", "threshold", "beta", "bins", "auroc", "aurc", "e_aurc",
                          "fpr_at_95_tpr", "tpr_at_beta_fpr", "gs_at_beta_fpr", "threshold_at_beta_fpr", "ece",
                          "mce", "brier", "at_threshold", "roc", "roc_thresholds", "risk_coverage", "reliability",
                          "tau_histogram", "ap_errors", "ap_success", "cn_fpr_at_95_tpr", "aurc_optimal",
                          "e_aurc_optimal"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["n"], 8);
  EXPECT_EQ(j["failures"], 3);
  EXPECT_EQ(j["bins"], 4);
  EXPECT_DOUBLE_EQ(j["beta"].get<double>(), .25);
  for (const char* key : {"tp", "fp", "tn", "fn", "npv", "acc", "tpr", "fpr"}) {
    EXPECT_TRUE(j["at_threshold"].contains(key)) << key;
  }
  EXPECT_EQ(j["at_threshold"]["tp"], 2);
  EXPECT_NEAR(j["gs_at_beta_fpr"].get<double>(), .8, kTol);
  EXPECT_NEAR(j["threshold_at_beta_fpr"].get<double>(), .65, kTol);
  // roc: [[fpr, tpr], ...], the first point (0, 0) at +inf (null).
  ASSERT_EQ(j["roc"].size(), 9u);
  EXPECT_EQ(j["roc"][0], json({0.0, 0.0}));
  EXPECT_EQ(j["roc"][8], json({1.0, 1.0}));
  EXPECT_TRUE(j["roc_thresholds"][0].is_null());
  EXPECT_DOUBLE_EQ(j["roc_thresholds"][1].get<double>(), .95);
  ASSERT_EQ(j["reliability"].size(), 4u);
  EXPECT_EQ(j["reliability"][0]["count"], 2);
  EXPECT_NEAR(j["reliability"][0]["confidence"].get<double>(), .1, kTol);
  EXPECT_NEAR(j["reliability"][0]["accuracy"].get<double>(), 0.0, kTol);
  EXPECT_EQ(j["tau_histogram"]["edges"], json({0.0, .25, .5, .75, 1.0}));
  EXPECT_EQ(j["tau_histogram"]["counts_right"], json({2, 1, 1, 1}));
  EXPECT_EQ(j["tau_histogram"]["counts_wrong"], json({0, 1, 1, 1}));
  EXPECT_EQ(j["risk_coverage"].size(), 8u);
}

TEST(TrustMetricsJson, EmptyBinHasNullMeans) {
  const json j = TrustMetricsJson(ComputeTrustMetrics(Decisions({.1, .9}, {0, 1}), ReferenceOptions()));
  EXPECT_EQ(j["reliability"][1]["count"], 0);
  EXPECT_TRUE(j["reliability"][1]["confidence"].is_null());
  EXPECT_TRUE(j["reliability"][1]["accuracy"].is_null());
}

}  // namespace
}  // namespace irl::reports
