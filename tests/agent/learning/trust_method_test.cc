#include "agent/learning/trust_method.h"

#include <gtest/gtest.h>

namespace irl::agent::learning {
namespace {

TEST(TrustMethod, EveryNameRoundTripsInReportOrder) {
  const std::vector<std::string> expected = {"map_value", "trustnet", "trustnet_weighted_ensemble", "mc_dropout",
                                             "ensemble", "contact_check", "trustnet_practice"};
  EXPECT_EQ(TrustMethodNames(), expected);
  ASSERT_EQ(AllTrustMethods().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(TrustMethodName(AllTrustMethods()[i]), expected[i]);
    EXPECT_EQ(TrustMethodFromName(expected[i]), AllTrustMethods()[i]);
  }
  EXPECT_FALSE(TrustMethodFromName("none").has_value());
  EXPECT_FALSE(TrustMethodFromName("trustnett").has_value());
}

}  // namespace
}  // namespace irl::agent::learning
