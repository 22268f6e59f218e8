// The bootstrap AUROC interval (reports/trust_intervals.h) and the ranking key of a decision
// (TrustDecision::score), on the vectors of /work/shared/reference/trust-metrics-definitions.md.
#include "reports/trust_intervals.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace irl::reports {
namespace {

constexpr double kTol = 1e-9;

std::vector<TrustDecision> Decisions(const std::vector<double>& tau, const std::vector<int>& wrong) {
  std::vector<TrustDecision> d;
  for (std::size_t i = 0; i < tau.size(); ++i) d.push_back({tau[i], wrong.at(i) != 0});
  return d;
}

// V2 of the reference: AUROC 11/15, no ties.
std::vector<TrustDecision> V2() {
  return Decisions({.05, .15, .35, .45, .55, .65, .85, .95}, {0, 0, 1, 0, 0, 1, 0, 1});
}

TEST(TrustIntervals, PerfectAndConstantRankingsHaveDegenerateIntervals) {
  // V1 (perfect): every replicate is perfect.
  const AurocInterval v1 = BootstrapAuroc(Decisions({.1, .2, .3, .4, .6, .7, .8, .9}, {0, 0, 0, 0, 0, 1, 1, 1}), 500, 7);
  ASSERT_TRUE(v1.auroc && v1.lo && v1.hi);
  EXPECT_NEAR(*v1.auroc, 1.0, kTol);
  EXPECT_NEAR(*v1.lo, 1.0, kTol);
  EXPECT_NEAR(*v1.hi, 1.0, kTol);
  // Reversed: every replicate is 0.
  const AurocInterval rev = BootstrapAuroc(Decisions({.9, .8, .1}, {0, 0, 1}), 200, 7);
  EXPECT_NEAR(*rev.lo, 0.0, kTol);
  EXPECT_NEAR(*rev.hi, 0.0, kTol);
  // V6 (constant tau): every pair ties, every replicate is 1/2.
  const AurocInterval v6 = BootstrapAuroc(Decisions({.5, .5, .5, .5}, {0, 1, 0, 1}), 200, 7);
  EXPECT_NEAR(*v6.auroc, 0.5, kTol);
  EXPECT_NEAR(*v6.lo, 0.5, kTol);
  EXPECT_NEAR(*v6.hi, 0.5, kTol);
}

TEST(TrustIntervals, MixedRankingIntervalHoldsThePointAndIsSeeded) {
  const AurocInterval a = BootstrapAuroc(V2(), 2000, 11);
  ASSERT_TRUE(a.auroc && a.lo && a.hi);
  EXPECT_NEAR(*a.auroc, 11.0 / 15.0, kTol);
  EXPECT_LT(*a.lo, *a.auroc);
  EXPECT_GT(*a.hi, *a.auroc);
  EXPECT_GE(*a.lo, 0.0);
  EXPECT_LE(*a.hi, 1.0);
  // Replicate AUROCs are multiples of 1/(2 P N) = 1/30 and the quantiles interpolate between them.
  const AurocInterval same = BootstrapAuroc(V2(), 2000, 11);
  EXPECT_EQ(*same.lo, *a.lo);
  EXPECT_EQ(*same.hi, *a.hi);
  EXPECT_EQ(a.resamples, 2000);
  // A wider level gives a wider interval from the same replicates.
  const AurocInterval wide = BootstrapAuroc(V2(), 2000, 11, 0.99);
  EXPECT_LE(*wide.lo, *a.lo);
  EXPECT_GE(*wide.hi, *a.hi);
}

TEST(TrustIntervals, CrossClassTiesCountHalf) {
  // V3: the replicates' mean is close to the point AUROC (a tie counted 0 or 1 would shift it).
  const std::vector<TrustDecision> v3 = Decisions({.2, .2, .5, .5, .5, .8, .8, .8}, {0, 1, 0, 0, 1, 0, 1, 1});
  const AurocInterval a = BootstrapAuroc(v3, 4000, 3);
  EXPECT_NEAR(*a.auroc, 0.59375, kTol);
  EXPECT_LT(*a.lo, 0.59375);
  EXPECT_GT(*a.hi, 0.59375);
  EXPECT_NEAR(0.5 * (*a.lo + *a.hi), 0.59375, 0.08);
}

TEST(TrustIntervals, UndefinedAndBadInput) {
  const AurocInterval v5 = BootstrapAuroc(Decisions({.1, .3, .6, .9}, {0, 0, 0, 0}), 100, 1);
  EXPECT_FALSE(v5.auroc);
  EXPECT_FALSE(v5.lo);
  EXPECT_TRUE(IntervalJson(v5).is_null());
  const AurocInterval none = BootstrapAuroc(V2(), 0, 1);
  EXPECT_TRUE(none.auroc);
  EXPECT_FALSE(none.lo);
  EXPECT_THROW(BootstrapAuroc(V2(), -1, 1), std::invalid_argument);
  EXPECT_THROW(BootstrapAuroc(V2(), 10, 1, 1.0), std::invalid_argument);
  std::vector<TrustDecision> bad = V2();
  bad[0].score = std::nan("");
  EXPECT_THROW(BootstrapAuroc(bad, 10, 1), std::invalid_argument);
}

TEST(TrustDecisionScore, RankingMetricsOrderByScoreCalibrationByTau) {
  // V2 with scores = logit(tau): a monotone key, so every ranking metric is V2's.
  std::vector<TrustDecision> logit = V2();
  for (TrustDecision& d : logit) d.score = std::log(d.tau / (1.0 - d.tau));
  const TrustMetrics a = ComputeTrustMetrics(V2()), b = ComputeTrustMetrics(logit);
  EXPECT_NEAR(*b.auroc, 11.0 / 15.0, kTol);
  EXPECT_NEAR(*b.fpr_at_95_tpr, *a.fpr_at_95_tpr, kTol);
  EXPECT_NEAR(*b.ap_errors, 0.722222222222, 1e-9);
  EXPECT_NEAR(*b.aurc, *a.aurc, kTol);
  EXPECT_NEAR(*b.calibration.ece, *a.calibration.ece, kTol);
  // A saturated sigmoid: every tau is exactly 1, the logits still rank (V2's order).
  std::vector<TrustDecision> saturated = logit;
  for (TrustDecision& d : saturated) d.tau = 1.0;
  const TrustMetrics s = ComputeTrustMetrics(saturated);
  EXPECT_NEAR(*s.auroc, 11.0 / 15.0, kTol);
  EXPECT_NEAR(*s.brier, 5.0 / 8.0, kTol);  // tau = 1 for 5 successes: calibration uses tau
  EXPECT_EQ(s.at_threshold.tp + s.at_threshold.fp, 8);
  // Without the scores the same taus tie: AUROC 1/2.
  for (TrustDecision& d : saturated) d.score.reset();
  EXPECT_NEAR(*ComputeTrustMetrics(saturated).auroc, 0.5, kTol);
}

}  // namespace
}  // namespace irl::reports
