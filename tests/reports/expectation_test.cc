#include <gtest/gtest.h>

#include "reports/expectation.h"

namespace irl::reports {
namespace {

TEST(Expectation, BoundsAndBooleansAndNulls) {
  const nlohmann::json m = {{"success", true}, {"rate", 0.5}, {"missing_value", nullptr}};
  const auto r = CheckThresholds(m, {{"success", 1.0, 1.0}, {"rate", 0.6, std::nullopt},
                                     {"rate", std::nullopt, 0.5}, {"missing_value", 0.0, std::nullopt},
                                     {"absent", std::nullopt, 1.0}});
  ASSERT_EQ(r.size(), 5u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_FALSE(r[1].passed);
  EXPECT_NE(r[1].message.find("< min 0.6"), std::string::npos) << r[1].message;
  EXPECT_TRUE(r[2].passed);
  EXPECT_FALSE(r[3].passed);
  EXPECT_FALSE(r[4].passed);
}

}  // namespace
}  // namespace irl::reports
