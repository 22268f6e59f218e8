// Tests of sim/io/check.h: a failed IRL_CHECK throws InternalError (a std::logic_error) whose
// message names the checkout-relative file, the line, the condition and the message.
#include "sim/io/check.h"

#include <string>

#include <gtest/gtest.h>

namespace irl::io {
namespace {

TEST(Check, PassingCheckDoesNotEvaluateItsMessage) {
  int evaluated = 0;
  const auto message = [&] {
    ++evaluated;
    return std::string("never");
  };
  IRL_CHECK(1 + 1 == 2, message());
  EXPECT_EQ(evaluated, 0);
}

TEST(Check, FailedCheckNamesFileLineConditionAndMessage) {
  const int line = __LINE__ + 2;
  try {
    IRL_CHECK(2 < 1, "two is not less than " + std::to_string(1));
    FAIL() << "IRL_CHECK did not throw";
  } catch (const InternalError& e) {
    EXPECT_EQ(std::string(e.what()),
              "tests/sim/io/check_test.cc:" + std::to_string(line) + ": check failed (2 < 1): two is not less than 1");
  }
  EXPECT_THROW(IRL_CHECK(false, ""), std::logic_error);
}

TEST(Check, PathsAreRelativeToTheCheckout) {
  EXPECT_EQ(InternalError::CheckoutRelative("/work/main/runner/protocols/protocol.cc"), "runner/protocols/protocol.cc");
  EXPECT_EQ(InternalError::CheckoutRelative("/home/a/wt/tests/sim/world_test.cc"), "tests/sim/world_test.cc");
  EXPECT_EQ(InternalError::CheckoutRelative("../agent/learning/shape.cc"), "agent/learning/shape.cc");
  EXPECT_EQ(InternalError::CheckoutRelative("x.cc"), "x.cc");
}

}  // namespace
}  // namespace irl::io
