// Tests of agent/cognition/trust_gate.h: the act-or-ask rule (ask iff tau >= tau_thresh, the rule of
// `irlbench metrics`), the piecewise-constant tau_thresh schedule, and the configuration checks.
#include "agent/cognition/trust_gate.h"

#include <gtest/gtest.h>

#include <limits>

namespace irl::agent::cognition {
namespace {

TrustConfig Schedule(std::vector<TrustScheduleStep> steps) {
  TrustConfig c;
  c.method = learning::TrustMethod::kTrustNet;
  c.schedule = std::move(steps);
  return c;
}

TEST(TrustGate, AsksIffTauReachesTheThreshold) {
  TrustGate gate(Schedule({{0, 0.3}}));
  const GateDecision below = gate.Decide(0.2999999);
  EXPECT_FALSE(below.ask);
  EXPECT_EQ(below.index, 0);
  EXPECT_DOUBLE_EQ(below.threshold, 0.3);
  const GateDecision at = gate.Decide(0.3);
  EXPECT_TRUE(at.ask) << "tau == tau_thresh is an alarm, as in reports/trust_metrics.h";
  EXPECT_EQ(at.index, 1);
  EXPECT_TRUE(gate.Decide(1.0).ask);
  EXPECT_FALSE(gate.Decide(0.0).ask);
  EXPECT_EQ(gate.decisions(), 4);
}

TEST(TrustGate, TheThresholdFollowsTheScheduleByDecisionNumber) {
  TrustGate gate(Schedule({{0, 0.1}, {3, 0.3}, {5, 0.6}}));
  const double expected[] = {0.1, 0.1, 0.1, 0.3, 0.3, 0.6, 0.6, 0.6};
  const double tau = 0.2;  // asked while tau_thresh is 0.1, acted on afterwards
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(gate.ThresholdAt(i), expected[i]) << i;
    const GateDecision d = gate.Decide(tau);
    EXPECT_EQ(d.index, i);
    EXPECT_DOUBLE_EQ(d.threshold, expected[i]);
    EXPECT_EQ(d.ask, i < 3) << i;
  }
}

TEST(TrustGate, ConfigurationChecksNameTheKey) {
  EXPECT_EQ(ValidateTrustConfig(TrustConfig{}), "");
  EXPECT_EQ(ValidateTrustConfig(Schedule({{0, 0.1}, {4, 0.5}})), "");
  TrustConfig c = Schedule({{1, 0.1}});
  EXPECT_NE(ValidateTrustConfig(c).find("schedule[0].from_decision"), std::string::npos);
  c = Schedule({{0, 0.1}, {0, 0.2}});
  EXPECT_NE(ValidateTrustConfig(c).find("schedule[1].from_decision"), std::string::npos);
  c = Schedule({{0, std::numeric_limits<double>::quiet_NaN()}});
  EXPECT_NE(ValidateTrustConfig(c).find("schedule[0].threshold"), std::string::npos);
  c = Schedule({});
  EXPECT_NE(ValidateTrustConfig(c).find("schedule"), std::string::npos);
  c = Schedule({{0, 0.5}});
  c.method = learning::TrustMethod::kMcDropout;  // protocols only
  EXPECT_NE(ValidateTrustConfig(c).find("method"), std::string::npos);
  c.method = learning::TrustMethod::kMapValue;
  c.calibration_views = 0;
  EXPECT_NE(ValidateTrustConfig(c).find("calibration_views"), std::string::npos);
}

TEST(TrustGate, NoMethodMeansNoDecisions) {
  EXPECT_FALSE(TrustConfig{}.Enabled());
  EXPECT_STREQ(TrustConfig{}.MethodName(), "none");
  EXPECT_TRUE(Schedule({{0, 0.5}}).Enabled());
  EXPECT_STREQ(Schedule({{0, 0.5}}).MethodName(), "trustnet");
}

TEST(TrustGate, HeightCheckFlagsAGraspFarFromEveryShownHeight) {
  const std::vector<double> shown = {0.0162, 0.0169};  // m above the table
  EXPECT_EQ(HeightRisk(0.0150, shown, 0.01), 0.0);      // 1.2 mm below the nearest
  EXPECT_EQ(HeightRisk(0.0268, shown, 0.01), 0.0);      // 9.9 mm above
  EXPECT_EQ(HeightRisk(0.0368, shown, 0.01), 1.0);      // a neighbour's height, 20 mm above
  EXPECT_EQ(HeightRisk(0.0050, {0.0300}, 0.01), 1.0);   // far below
  EXPECT_EQ(HeightRisk(0.0368, {}, 0.01), 0.0);         // nothing shown: no check
  EXPECT_EQ(HeightRisk(0.0368, shown, 0.0), 0.0);       // turned off
  TrustConfig c = Schedule({{0, 0.5}});
  c.height_tolerance_m = -0.001;
  EXPECT_NE(ValidateTrustConfig(c).find("height_tolerance_m"), std::string::npos);
}

TEST(TrustGate, AFileMayNameNoneOrAMethodTheAgentRuns) {
  EXPECT_EQ(AgentTrustMethodNames(),
            (std::vector<std::string>{"none", "map_value", "trustnet", "trustnet_weighted_ensemble", "contact_check"}));
}

}  // namespace
}  // namespace irl::agent::cognition
