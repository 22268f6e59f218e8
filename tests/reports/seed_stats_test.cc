// The per-seed summary of a protocol cell, checked on vectors computed by hand.
#include "reports/seed_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace irl::reports {
namespace {

TEST(SeedStats, ThreeSeedsGiveMeanExtremesAndTheStudentInterval) {
  // mean 0.9, sd 0.1, half-width 4.303 * 0.1 / sqrt(3) = 0.248434: [0.651566, 1] after clipping.
  const SeedSummary s = SummariseSeeds({0.9, 0.8, 1.0});
  EXPECT_EQ(s.seeds, 3);
  EXPECT_NEAR(s.mean, 0.9, 1e-12);
  EXPECT_EQ(s.min, 0.8);
  EXPECT_EQ(s.max, 1.0);
  EXPECT_NEAR(s.sd, 0.1, 1e-12);
  ASSERT_TRUE(s.ci95.has_value());
  EXPECT_NEAR(s.ci95->first, 0.9 - 4.303 * 0.1 / std::sqrt(3.0), 1e-9);
  EXPECT_EQ(s.ci95->second, 1.0);
}

TEST(SeedStats, IntervalInsideTheUnitRangeAndEqualSeeds) {
  // {0.25, 0.5}: mean 0.375, sd 0.176777, half 12.706 * 0.176777 / sqrt(2) = 1.58825 -> [0, 1].
  const SeedSummary wide = SummariseSeeds({0.25, 0.5});
  EXPECT_NEAR(wide.sd, 0.1767766953, 1e-9);
  EXPECT_EQ(wide.ci95->first, 0.0);
  EXPECT_EQ(wide.ci95->second, 1.0);
  // {0.5, 0.5, 0.5, 0.5}: no spread, the interval is the point.
  const SeedSummary same = SummariseSeeds({0.5, 0.5, 0.5, 0.5});
  EXPECT_EQ(same.sd, 0.0);
  EXPECT_EQ(same.ci95->first, 0.5);
  EXPECT_EQ(same.ci95->second, 0.5);
  // {0.4, 0.5, 0.6, 0.7, 0.8}: mean 0.6, sd 0.158114, half 2.776 * 0.158114 / sqrt(5) = 0.1962928.
  const SeedSummary five = SummariseSeeds({0.4, 0.5, 0.6, 0.7, 0.8});
  EXPECT_NEAR(five.ci95->first, 0.6 - 0.1962928, 1e-6);
  EXPECT_NEAR(five.ci95->second, 0.6 + 0.1962928, 1e-6);
}

TEST(SeedStats, OneSeedHasNoIntervalAndBadInputThrows) {
  const SeedSummary one = SummariseSeeds({0.75});
  EXPECT_EQ(one.mean, 0.75);
  EXPECT_EQ(one.sd, 0.0);
  EXPECT_FALSE(one.ci95.has_value());
  EXPECT_THROW(SummariseSeeds({}), std::invalid_argument);
  EXPECT_THROW(SummariseSeeds({0.5, 1.5}), std::invalid_argument);
  EXPECT_THROW(StudentT975(0), std::invalid_argument);
  EXPECT_EQ(StudentT975(2), 4.303);
  EXPECT_EQ(StudentT975(100), 1.96);
}

}  // namespace
}  // namespace irl::reports
