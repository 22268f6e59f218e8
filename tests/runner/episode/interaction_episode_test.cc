// The thesis scenario end to end (thesis table 6.4): scenarios/thesis/give_h1_h2.json with
// the real agent, operators, rendering and physics; then the same knowledge reused from the
// saved agent state in a fresh episode (give_reuse_state.json), which must ask nothing.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "runner/episode/episode.h"
#include "runner/input/input_error.h"
#include "runner/input/scenario.h"
#include "tests/runner/recorded_hashes.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {
using nlohmann::json;

EpisodeOutput RunThesis(const std::string& file, const json& state = nullptr,
                        const std::optional<ScriptKnowledge>& taught = std::nullopt) {
  const Scenario sc = ReadScenario(std::string(irl::test_support::SourceDir()) + "/scenarios/thesis/" + file, irl::test_support::AssetsDir());
  RunOptions opt;
  opt.assets_dir = irl::test_support::AssetsDir();
  opt.record = true;
  opt.agent_state = state;
  opt.agent_state_file = "saved_state.json";
  opt.taught = taught;
  return RunEpisode(sc, opt);
}

// Questions asked while request `i` (0-based) was being served, by type.
std::map<std::string, int> QuestionsDuring(const json& result, std::size_t i) {
  const json& req = result["requests"][i];
  const double from = req["said_s"].get<double>();
  const double to = req["finished_s"].get<double>();
  std::map<std::string, int> out;
  for (const json& q : result["questions"]) {
    const double t = q["time_s"].get<double>();
    if (t >= from && t < to) ++out[q["type"].get<std::string>()];
  }
  return out;
}

TEST(InteractionEpisode, ThesisGiveScenarioAsksExactlyWhatIsMissingAndReusesItFromSavedState) {
  const EpisodeOutput a = RunThesis("give_h1_h2.json");
  const json& r = a.result;
  const json& m = r["metrics"];
  ASSERT_TRUE(m["success"].get<bool>()) << r["transcript"].dump(1) << r["requests"].dump(1);
  EXPECT_TRUE(a.thresholds_met) << r["thresholds"].dump(1);
  // Every question is one the scenario's unknowns require, of the right type.
  EXPECT_EQ(m["questions_asked"], m["questions_oracle_min"]) << r["questions"].dump(1);
  EXPECT_EQ(m["questions_oracle_min"], 9);
  EXPECT_EQ(m["questions_by_type"], m["questions_oracle_min_by_type"]);
  // Table 6.4 step by step: H1's first request teaches everything about give; the second
  // only the wrench and H1's grasp of it; H2 is introduced (before the request) and then
  // teaches only their own grasp of the wrench.
  ASSERT_EQ(r["requests"].size(), 3u);
  EXPECT_EQ(QuestionsDuring(r, 0), (std::map<std::string, int>{{"missing_affordance", 1}, {"unknown_word", 1},
                                                               {"unknown_object", 1}, {"unknown_procedure_step", 2}}));
  const auto second = QuestionsDuring(r, 1);
  EXPECT_EQ(second, (std::map<std::string, int>{{"missing_affordance", 1}, {"unknown_object", 1}}));
  EXPECT_EQ(QuestionsDuring(r, 2), (std::map<std::string, int>{{"missing_affordance", 1}}));
  // Grasps where each person wants them, objects into each person's dominant hand.
  ASSERT_EQ(r["grasps"].size(), 3u);
  for (const json& g : r["grasps"]) {
    EXPECT_TRUE(g["in_authorised_area"].get<bool>()) << g.dump(1);
    EXPECT_FALSE(g["prohibited_contact"].get<bool>()) << g.dump(1);
  }
  EXPECT_EQ(r["grasps"][1]["parts_touched"], json::array({"head"}));    // H1: the wrench by the head
  EXPECT_EQ(r["grasps"][2]["parts_touched"], json::array({"handle"}));  // H2: by the handle
  ASSERT_EQ(r["handovers"].size(), 3u);
  const char* hands[] = {"right", "right", "left"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r["handovers"][i]["hand"], hands[i]);
    EXPECT_LE(r["handovers"][i]["error_m"].get<double>(), 0.05);
  }
  // The learned task is a tree: give(?obj) = pickup(?obj) then putin(hand); pickup has one
  // branch per person who taught a grasp, before the default branch.
  const json& known = r["knowledge"]["known"];
  ASSERT_EQ(known["tasks"].size(), 1u);
  EXPECT_EQ(known["tasks"][0]["goal"], "In(?obj, hand)");
  EXPECT_EQ(known["tasks"][0]["steps"], json::array({"pickup(?obj)", "putin(hand)"}));
  const json& branches = r["skills"]["pickup"]["children"][1]["children"][1]["children"];
  ASSERT_EQ(branches.size(), 3u) << r["skills"]["pickup"].dump(1);
  EXPECT_EQ(branches[0]["name"], "human_1");
  EXPECT_EQ(branches[1]["name"], "human_2");
  EXPECT_EQ(branches[2]["name"], "default");
  // The "why" asked during the second request is answered from the tree and the memories.
  bool explained = false;
  for (const json& t : r["transcript"]) {
    if (t.value("act", "") == "explain") {
      explained = true;
      EXPECT_NE(t["text"].get<std::string>().find("by the head because Alice showed me"), std::string::npos) << t;
    }
  }
  EXPECT_TRUE(explained);

  // Deterministic: the same result, recording and agent state as recorded, byte for byte, on
  // every machine (tests/runner/recorded_hashes.h; a second run in the same process would not
  // show drift across machines, and a run that differs from the last one fails here too).
  test_support::ExpectRecordedHash("give_h1_h2.result", a.result.dump());
  test_support::ExpectRecordedHash("give_h1_h2.recording", a.recording);
  test_support::ExpectRecordedHash("give_h1_h2.agent_state", a.agent_state.dump());

  // A fresh episode from the saved state: nothing to ask, the wrench moved and turned.
  // What the script taught (the oracle's ground truth beside the state): Bob, give with its two
  // steps, both objects and the three grasps.
  ASSERT_TRUE(a.taught);
  EXPECT_EQ(a.taught->humans, (std::set<int>{1, 2}));
  EXPECT_EQ(a.taught->task_steps.at("give"), 2u);
  EXPECT_EQ(a.taught->objects, (std::set<std::string>{"screwdriver", "wrench"}));
  EXPECT_EQ(a.taught->grasps,
            (std::set<std::pair<int, std::string>>{{1, "screwdriver"}, {1, "wrench"}, {2, "wrench"}}));
  const EpisodeOutput c = RunThesis("give_reuse_state.json", a.agent_state, a.taught);
  EXPECT_TRUE(c.result["metrics"]["success"].get<bool>()) << c.result["transcript"].dump(1);
  EXPECT_EQ(c.result["metrics"]["questions_asked"], 0) << c.result["questions"].dump(1);
  EXPECT_EQ(c.result["metrics"]["questions_oracle_min"], 0);
  EXPECT_EQ(c.result["grasps"][0]["parts_touched"], json::array({"head"}));
  EXPECT_EQ(c.result["grasps"][1]["parts_touched"], json::array({"handle"}));
  // A state without the testbench's record of what taught it: the oracle has no ground truth.
  EXPECT_THROW(RunThesis("give_reuse_state.json", a.agent_state), InputError);
  // Without the state the same scenario must learn everything again.
  const Scenario fresh = ReadScenario(std::string(irl::test_support::SourceDir()) + "/scenarios/thesis/give_reuse_state.json", irl::test_support::AssetsDir());
  EXPECT_GT(fresh.interaction->script.size(), 0u);
}

}  // namespace
}  // namespace irl::runner
