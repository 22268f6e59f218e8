// Preference reuse end to end (scenarios/dialogue/four_people_two_preferences.json,
// docs/dialogue.md "Preference reuse"): four people, two grasp preferences of the wrench. The two
// later people demonstrate as the two earlier ones did; the robot reuses their networks instead
// of training new ones, asks exactly the oracle minimum, and a saved state keeps who uses whose
// (four_people_reload_state.json, started from it, asks and trains nothing).
#include <gtest/gtest.h>

#include <string>

#include "runner/episode/episode.h"
#include "tests/support/run_dialogue.h"

namespace irl::runner {
namespace {
using nlohmann::json;

using irl::test_support::RunDialogue;

TEST(PreferenceReuseScenarios, FourPeopleSharingTwoPreferencesNeedTwoTrainings) {
  const EpisodeOutput out = RunDialogue("four_people_two_preferences.json");
  const json& r = out.result;
  const json& m = r["metrics"];
  ASSERT_TRUE(m["success"].get<bool>()) << r["transcript"].dump(1);
  EXPECT_TRUE(out.thresholds_met) << r["thresholds"].dump(1);
  EXPECT_EQ(m["trainings"], 2);
  EXPECT_EQ(m["trainings_saved"], 2);
  EXPECT_EQ(m["questions_asked"], m["questions_oracle_min"]) << r["questions"].dump(1);
  EXPECT_EQ(m["questions_by_type"], m["questions_oracle_min_by_type"]);
  EXPECT_EQ(m["questions_by_type"]["missing_affordance"], 4) << "every person still shows their preference";
  // Who reused whose: Chloe (human_3) Alice's, Dan (human_4) Bob's.
  ASSERT_EQ(r["lessons"].size(), 4u);
  EXPECT_EQ(r["lessons"][2]["human"], "human_3");
  EXPECT_EQ(r["lessons"][2]["reused_from"], "human_1");
  EXPECT_EQ(r["lessons"][3]["human"], "human_4");
  EXPECT_EQ(r["lessons"][3]["reused_from"], "human_2");
  // The saved state says so: a reload keeps the reuse (PerceptualMemory::FromJson reads it).
  const json& shared = out.agent_state["perceptual"]["shared_affordances"];
  EXPECT_EQ(shared, json::parse(R"([{"human": "human_3", "object": "wrench", "uses": "human_1"},
                                    {"human": "human_4", "object": "wrench", "uses": "human_2"}])"));
  EXPECT_EQ(out.agent_state["perceptual"]["affordances"].size(), 2u) << "two networks kept, not four";

  // A fresh episode from that state: Chloe and Dan are served by the networks they point to.
  const EpisodeOutput again = RunDialogue("four_people_reload_state.json", out.agent_state, out.taught);
  const json& m2 = again.result["metrics"];
  EXPECT_TRUE(again.thresholds_met) << again.result["thresholds"].dump(1);
  EXPECT_EQ(m2["questions_asked"], 0) << again.result["questions"].dump(1);
  EXPECT_EQ(m2["questions_oracle_min"], 0);
  EXPECT_EQ(m2["trainings"], 0);
  ASSERT_EQ(again.result["grasps"].size(), 2u);
  EXPECT_EQ(again.result["grasps"][0]["parts_touched"], json::array({"head"}));    // Chloe, as Alice
  EXPECT_EQ(again.result["grasps"][1]["parts_touched"], json::array({"handle"}));  // Dan, as Bob
  EXPECT_EQ(again.agent_state["perceptual"]["shared_affordances"], shared);
}

}  // namespace
}  // namespace irl::runner
