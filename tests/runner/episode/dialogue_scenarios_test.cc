// The dialogue scenarios end to end (scenarios/dialogue/): speech the agent cannot understand
// ends the request politely after a bounded number of questions, never at the time limit.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "tests/support/run_dialogue.h"

namespace irl::runner {
namespace {
using nlohmann::json;

using test_support::RunDialogue;

TEST(DialogueScenarios, GarbledSpeechIsGivenUpAfterTwoRepeatsAndTheTargetedQuestions) {
  const EpisodeOutput out = RunDialogue("garbled_speech.json");
  const json& r = out.result;
  EXPECT_EQ(r["episode"]["end_reason"], "script_done");
  EXPECT_LT(r["metrics"]["sim_time_s"].get<double>(), 30.0);  // the limit is 120 s
  EXPECT_EQ(r["metrics"]["questions_by_type"]["unclear_speech"], 2);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["unclear_word"], 3);
  EXPECT_EQ(r["metrics"]["questions_asked"], 5);
  ASSERT_EQ(r["requests"].size(), 1u);
  EXPECT_TRUE(r["requests"][0]["finished"].get<bool>());
  EXPECT_FALSE(r["requests"][0]["achieved"].get<bool>());
  EXPECT_NE(r["requests"][0]["robot_said"].get<std::string>().find("cannot understand"), std::string::npos);
  EXPECT_TRUE(out.thresholds_met);  // the scenario expects exactly this outcome
}

}  // namespace
}  // namespace irl::runner
