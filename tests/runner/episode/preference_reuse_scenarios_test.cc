// Preference reuse end to end (scenarios/dialogue/four_people_two_preferences.json,
// docs/dialogue.md "Preference reuse"): four people, two grasp preferences of the wrench. The two
// later people demonstrate as the two earlier ones did; the robot reuses their networks instead
// of training new ones, asks exactly the oracle minimum, and a saved state keeps who uses whose.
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
}

}  // namespace
}  // namespace irl::runner
