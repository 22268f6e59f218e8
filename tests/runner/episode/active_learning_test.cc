// The short active-learning scenario end to end (thesis 7.3.1):
// scenarios/active_learning/active_learning_short.json with the real agent, its TrustNet gate,
// the operator's demonstrations and the counterfactual labels. Checks the decision table and
// that labelling every decision on a copy of the state leaves the episode bit-identical to a
// run without labels. Prints the per-block table (CI logs show it).
//
// The default tier runs the labelled episode once and compares what labels must not change
// (recording, agent state, result without the labels) with the recorded hash of an unlabelled
// run (tests/data/determinism/active_learning_short_unlabelled.json, made by
// scripts/record_hashes.sh from RunShort(false)). ActiveLearningFull (label full) runs both
// episodes and compares them directly.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "reports/trust_metrics.h"
#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "sim/hash.h"
#include "tests/runner/recorded_hashes.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {
using nlohmann::json;

EpisodeOutput RunShort(bool counterfactual) {
  Scenario sc = ReadScenario(std::string(irl::test_support::SourceDir()) + "/scenarios/active_learning/active_learning_short.json",
                             irl::test_support::AssetsDir());
  sc.trust_report.counterfactual = counterfactual;
  RunOptions opt;
  opt.assets_dir = irl::test_support::AssetsDir();
  opt.record = true;
  return RunEpisode(sc, opt);
}

// result.json without what only the labels change.
json WithoutLabels(json r) {
  r.erase("decisions");
  r.erase("trust_decisions");
  for (auto it = r["metrics"].begin(); it != r["metrics"].end();) {
    if (it.key().rfind("trust", 0) == 0) it = r["metrics"].erase(it);
    else ++it;
  }
  r.erase("thresholds");
  r.erase("outcome");  // the scenario's bounds on missed alarms need the labels
  return r;
}

// What the labels must leave unchanged, as one text: the recording's hash, the agent state and
// result.json without the labels.
std::string UnlabelledPart(const EpisodeOutput& e) {
  return sim::HashHex(sim::Fnv1a64(e.recording.data(), e.recording.size())) + "\n" + e.agent_state.dump() + "\n" +
         WithoutLabels(e.result).dump();
}

bool Recording() {
  const char* record = std::getenv("IRL_RECORD_HASHES");
  return record != nullptr && std::string(record) == "1";
}

TEST(ActiveLearning, ShortScenarioDecidesAsksLearnsAndItsLabelsDoNotDisturbTheEpisode) {
  if (Recording()) {
    test_support::ExpectRecordedHash("active_learning_short_unlabelled", UnlabelledPart(RunShort(false)));
  }
  const EpisodeOutput a = RunShort(true);
  const json& r = a.result;
  const json& m = r["metrics"];
  ASSERT_TRUE(m["success"].get<bool>()) << r["requests"].dump(1) << r["transcript"].dump(1);
  ASSERT_TRUE(r.contains("decisions")) << r.dump(1).substr(0, 2000);
  const json& decisions = r["decisions"];
  ASSERT_GE(decisions.size(), 5u);

  // Every decision: tau in [0, 1], the schedule's threshold, asked iff tau >= threshold, a
  // counterfactual label from executing the grasp on a copy.
  std::vector<reports::TrustDecision> td;
  int asked = 0;
  for (const json& d : decisions) {
    const double tau = d["tau"].get<double>(), t = d["threshold"].get<double>();
    EXPECT_GE(tau, 0.0);
    EXPECT_LE(tau, 1.0);
    EXPECT_DOUBLE_EQ(t, d["index"].get<int>() < 3 ? 0.1 : 0.3) << d.dump();
    EXPECT_EQ(d["asked"].get<bool>(), tau >= t) << d.dump();
    ASSERT_TRUE(d["counterfactual"].is_object()) << d.dump();
    ASSERT_TRUE(d["wrong"].is_boolean()) << d.dump();
    EXPECT_EQ(d["wrong"].get<bool>(), !d["counterfactual"]["in_authorised_area"].get<bool>() ||
                                          d["counterfactual"]["prohibited_contact"].get<bool>());
    EXPECT_FALSE(d["case"].get<std::string>().empty());
    asked += d["asked"].get<bool>();
    td.push_back({tau, d["wrong"].get<bool>()});
    // An acted decision's real grasp agrees with its counterfactual label here.
    if (!d["asked"].get<bool>() && d["executed_right"].is_boolean()) {
      EXPECT_EQ(d["executed_right"].get<bool>(), !d["wrong"].get<bool>()) << d.dump();
    }
  }
  // Each "ask" is one uncertain-prediction question, answered by a demonstration and a retraining.
  EXPECT_EQ(m["questions_by_type"]["uncertain_prediction"].get<int>(), asked);
  int refined = 0;
  for (const json& l : r["knowledge"]["learned_this_episode"]) {
    if (l["kind"] == "affordance" && l["asked"] == "uncertain_prediction") {
      ++refined;
      EXPECT_TRUE(l["training"]["from_current_weights"].get<bool>());
      EXPECT_TRUE(l["training"].contains("calibration"));
    }
  }
  EXPECT_EQ(refined, asked);

  // metrics.trust.trustnet = `irlbench metrics` of the (tau, wrong) list at the last threshold.
  reports::TrustMetricsOptions mo;
  mo.threshold = decisions.back()["threshold"].get<double>();
  EXPECT_EQ(m["trust"]["trustnet"], reports::TrustMetricsJson(reports::ComputeTrustMetrics(td, mo)));
  EXPECT_EQ(m["trust_decisions"].get<int>(), static_cast<int>(decisions.size()));
  EXPECT_EQ(m["trust_asked"].get<int>(), asked);

  // The active-learning table.
  const json& blocks = r["trust_decisions"]["blocks"];
  ASSERT_EQ(blocks.size(), (decisions.size() + 2) / 3);
  int sum = 0;
  std::printf("\nactive learning (block = 3 decisions): questions, asked, TP, FP, TN, FN, NPV, ACC, tau_thresh\n");
  for (const json& b : blocks) {
    sum += b["decisions"].get<int>();
    EXPECT_EQ(b["tp"].get<int>() + b["fp"].get<int>() + b["tn"].get<int>() + b["fn"].get<int>(), b["decisions"].get<int>());
    std::printf("  block %d: %2d %2d %2d %2d %2d %2d %6s %6s %.2f-%.2f\n", b["block"].get<int>(), b["questions"].get<int>(),
                b["asked"].get<int>(), b["tp"].get<int>(), b["fp"].get<int>(), b["tn"].get<int>(), b["fn"].get<int>(),
                b["npv"].dump().c_str(), b["acc"].dump().c_str(), b["threshold_min"].get<double>(),
                b["threshold_max"].get<double>());
  }
  EXPECT_EQ(sum, static_cast<int>(decisions.size()));
  // Teaching happens in the first block (goal, steps, object, grasp); later blocks ask less, and
  // no decision the agent acted on is a missed alarm in the last block.
  EXPECT_LT(blocks.back()["questions"].get<int>(), blocks.front()["questions"].get<int>());
  EXPECT_EQ(blocks.back()["fn"].get<int>(), 0);

  // Labels on copies of the state leave the episode bit-identical to the recorded unlabelled run.
  if (!Recording()) test_support::ExpectRecordedHash("active_learning_short_unlabelled", UnlabelledPart(a));
}

// Both episodes, compared directly (label full).
TEST(ActiveLearningFull, LabelsOnCopiesLeaveTheEpisodeBitIdentical) {
  const EpisodeOutput a = RunShort(true);
  const EpisodeOutput b = RunShort(false);
  EXPECT_EQ(a.recording, b.recording) << "the recording changed when decisions were labelled";
  EXPECT_EQ(WithoutLabels(a.result), WithoutLabels(b.result));
  EXPECT_EQ(a.agent_state, b.agent_state);
  for (const json& d : b.result["decisions"]) {
    EXPECT_TRUE(d["counterfactual"].is_null());
    EXPECT_TRUE(d["wrong"].is_null());
  }
  EXPECT_TRUE(b.result["metrics"]["trust"]["trustnet"].is_null());
  EXPECT_TRUE(b.result["metrics"]["trust_missed_alarms"].is_null());
}

}  // namespace
}  // namespace irl::runner
