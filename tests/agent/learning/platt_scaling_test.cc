// Platt scaling of a logit (agent/learning/platt_scaling.h) on hand-made vectors: the fit is the
// minimum of the written-out objective (its gradient vanishes, every nearby point is worse), a
// cautious predictor's logits on good decisions move down in order, a slope that would turn
// negative stops at min_slope, no sample is the identity.
#include "agent/learning/platt_scaling.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace irl::agent::learning {
namespace {

// The objective of the header, computed here independently.
double Objective(const std::vector<double>& z, const std::vector<bool>& y, double a, double b, double prior) {
  double np = 0, nn = 0;
  for (bool w : y) (w ? np : nn) += 1;
  double l = 0.5 * prior * ((a - 1) * (a - 1) + b * b);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double t = y[i] ? (np + 1) / (np + 2) : 1 / (nn + 2);
    const double p = 1 / (1 + std::exp(-(a * z[i] + b)));
    l -= t * std::log(p) + (1 - t) * std::log(1 - p);
  }
  return l;
}

TEST(PlattScaling, FitIsTheMinimumOfTheObjective) {
  const std::vector<double> z = {-3.0, -1.0, 0.5, 2.0, -0.5, 1.5, 4.0, 0.0};
  const std::vector<bool> y = {false, false, false, true, true, false, true, false};
  const PlattScaling f = FitPlatt(z, y);
  EXPECT_EQ(f.samples, 8);
  EXPECT_EQ(f.wrong, 3);
  EXPECT_GT(f.a, 0.05);
  const double at = Objective(z, y, f.a, f.b, 1.0), h = 1e-5;
  EXPECT_NEAR((Objective(z, y, f.a + h, f.b, 1.0) - Objective(z, y, f.a - h, f.b, 1.0)) / (2 * h), 0.0, 1e-6);
  EXPECT_NEAR((Objective(z, y, f.a, f.b + h, 1.0) - Objective(z, y, f.a, f.b - h, 1.0)) / (2 * h), 0.0, 1e-6);
  for (double da : {-0.05, 0.0, 0.05})
    for (double db : {-0.05, 0.0, 0.05})
      if (da != 0 || db != 0) EXPECT_LT(at, Objective(z, y, f.a + da, f.b + db, 1.0)) << da << " " << db;
  EXPECT_DOUBLE_EQ(f.Tau(2.0), 1 / (1 + std::exp(-(f.a * 2.0 + f.b))));
  // Deterministic; a stronger prior stays closer to the identity.
  EXPECT_EQ(FitPlatt(z, y).b, f.b);
  PlattOptions strong;
  strong.prior = 100.0;
  const PlattScaling s = FitPlatt(z, y, strong);
  EXPECT_LT(std::hypot(s.a - 1, s.b), std::hypot(f.a - 1, f.b));
}

TEST(PlattScaling, GoodPracticeLowersACautiousPredictorInOrder) {
  // Four good grasps the predictor was unsure of (tau 0.5 .. 0.9): tau falls for all, ranks kept.
  const std::vector<double> z = {0.0, 0.8, 1.5, 2.2};
  const PlattScaling f = FitPlatt(z, {false, false, false, false});
  EXPECT_EQ(f.wrong, 0);
  EXPECT_LT(f.b, 0.0);
  for (double v : z) EXPECT_LT(f.Tau(v), 1 / (1 + std::exp(-v)));
  EXPECT_LT(f.Tau(-1.0), f.Tau(0.0));
  EXPECT_LT(f.Tau(0.0), f.Tau(3.0));
}

TEST(PlattScaling, SlopeStaysPositiveAndEmptyIsTheIdentity) {
  // Anti-correlated: confident logits on the wrong ones would ask for a < 0.
  const PlattScaling f = FitPlatt({-4.0, -3.0, 3.0, 4.0}, {true, true, false, false});
  EXPECT_DOUBLE_EQ(f.a, 0.05);
  const PlattScaling id = FitPlatt({}, {});
  EXPECT_EQ(id.a, 1.0);
  EXPECT_EQ(id.b, 0.0);
  EXPECT_THROW(FitPlatt({1.0}, {}), std::invalid_argument);
  EXPECT_THROW(FitPlatt({NAN}, {true}), std::invalid_argument);
  PlattOptions bad;
  bad.prior = 0.0;
  EXPECT_THROW(FitPlatt({1.0}, {true}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::learning
