// The tau histograms of the trust protocol's page (reports/html/tau_histograms.h): the bins on
// [0, 1], the fractions per class, and every method's plot on the same axes.
#include "reports/html/tau_histograms.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/reports/html/page_checks.h"

namespace irl::reports::html {
namespace {

using nlohmann::json;
using test::Count;
using test::Has;

TEST(TauHistograms, BinsCoverZeroToOneWithTheEdgesInTheUpperBin) {
  // 4 bins: [0, .25) [.25, .5) [.5, .75) [.75, 1]; below 0 -> bin 0, above 1 -> bin 3, NaN skipped.
  const ClassHistogram h = TauClassHistogram({0.0, 0.25, 0.49, 0.5, 1.0, -0.1, 1.5, NAN, 0.8},
                                             {false, false, true, true, true, false, false, true, false}, 4);
  ASSERT_EQ(h.edges, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(h.good, (std::vector<int>{2, 1, 0, 2}));   // 0.0, -0.1 | 0.25 | | 1.5, 0.8
  EXPECT_EQ(h.wrong, (std::vector<int>{0, 1, 1, 1}));  // | 0.49 | 0.5 | 1.0
  EXPECT_EQ(h.n_good, 5);
  EXPECT_EQ(h.n_wrong, 3);
  EXPECT_DOUBLE_EQ(h.fraction_good[0], 0.4);
  EXPECT_DOUBLE_EQ(h.fraction_wrong[3], 1.0 / 3.0);
  // A class with no decision has fractions 0, not NaN.
  const ClassHistogram g = TauClassHistogram({0.1, 0.9}, {false, false}, 2);
  EXPECT_EQ(g.fraction_wrong, (std::vector<double>{0.0, 0.0}));
  EXPECT_THROW(TauClassHistogram({0.1}, {true}, 0), std::invalid_argument);
  EXPECT_THROW(TauClassHistogram({0.1}, {}, 3), std::invalid_argument);
}

TEST(TauHistograms, OnePlotPerMethodOnTheSameAxes) {
  const json tp = {{"methods", {"a", "b_c"}},
                   {"decisions",
                    {{{"wrong", false}, {"tau", {{"a", 0.05}, {"b_c", 0.6}}}},
                     {{"wrong", false}, {"tau", {{"a", 0.07}, {"b_c", 0.2}}}},
                     {{"wrong", true}, {"tau", {{"a", 0.9}, {"b_c", 0.65}}}},
                     {{"wrong", "?"}, {"tau", {{"a", 0.5}}}}}}};
  const std::string s = SharedTauHistograms(tp, 10);
  EXPECT_TRUE(Has(s, "id=\"tau-histograms\""));
  EXPECT_TRUE(Has(s, "svg id=\"plot-tau-shared-a\""));
  EXPECT_TRUE(Has(s, "svg id=\"plot-tau-shared-b-c\""));
  EXPECT_TRUE(Has(s, "a: 2 good, 1 wrong"));  // the decision without a boolean label is skipped
  // Both plots: the same y range (0 to the largest fraction of any bin: 1, method a's two goods
  // share [0, 0.1)), so the same tick labels; a good and a wrong series each.
  EXPECT_EQ(Count(s, ">1</text>"), 4);   // the last tick, 1, of x and of y, on both
  EXPECT_EQ(Count(s, ">1.2</text>"), 0);  // and nothing above it
  EXPECT_EQ(Count(s, "data-name=\"good\""), 2);
  EXPECT_EQ(Count(s, "data-name=\"wrong\""), 2);
  EXPECT_EQ(SharedTauHistograms(tp, 10), s);  // deterministic
  EXPECT_EQ(SharedTauHistograms(json{{"methods", {"a"}}, {"decisions", json::array()}}), "");
  EXPECT_EQ(SharedTauHistograms(json::object()), "");
}

}  // namespace
}  // namespace irl::reports::html
