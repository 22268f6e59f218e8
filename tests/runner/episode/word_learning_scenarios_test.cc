// The word-learning scenarios end to end (scenarios/dialogue/, docs/dialogue.md): a task word
// outside the prior vocabulary is asked about once and learned from the goal it is taught with;
// a second word taught with a known task's goal is asked about and learned as a synonym. Each
// asks exactly the oracle minimum, counted from the script (never from the agent's parser).
// A word said while pointing at an object recognised as another word is a contradiction: the
// robot asks which is meant and learns the word from the object meant only.
#include <gtest/gtest.h>

#include <string>

#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "tests/support/run_dialogue.h"

namespace irl::runner {
namespace {
using nlohmann::json;

using test_support::RunDialogue;

// The words of concept `label` of kind `kind` in the saved agent state.
json Words(const json& state, const std::string& kind, const std::string& label) {
  for (const json& c : state["semantic"]["concepts"]) {
    if (c["kind"] == kind && c["label"] == label) return c["words"];
  }
  return nullptr;
}

void ExpectOracleMinimum(const json& r) {
  const json& m = r["metrics"];
  ASSERT_TRUE(m["success"].get<bool>()) << r["transcript"].dump(1);
  EXPECT_EQ(m["questions_asked"], m["questions_oracle_min"]) << r["questions"].dump(1);
  EXPECT_EQ(m["questions_by_type"], m["questions_oracle_min_by_type"]);
}

TEST(WordLearningScenarios, ANewTaskWordIsAskedOnceAndLearnedFromItsGoal) {
  const EpisodeOutput out = RunDialogue("new_task_word.json");
  const json& r = out.result;
  ExpectOracleMinimum(r);
  EXPECT_TRUE(out.thresholds_met) << r["thresholds"].dump(1);
  EXPECT_EQ(r["metrics"]["questions_asked"], 9);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["unknown_word"], 1);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["unknown_goal"], 0);
  EXPECT_EQ(r["questions"][0]["text"], "I do not know 'deliver'. Is it a task or an object?");
  const json& tasks = r["knowledge"]["known"]["tasks"];
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks[0]["task"], "deliver(?obj)");
  EXPECT_EQ(tasks[0]["goal"], "In(?obj, hand)");
  EXPECT_EQ(tasks[0]["steps"], json::array({"pickup(?obj)", "putin(hand)"}));
  EXPECT_EQ(Words(out.agent_state, "task", "deliver"), json::array({"deliver"}));
  EXPECT_EQ(Words(out.agent_state, "object", "wrench"), json::array({"wrench"}));  // from pointing
  EXPECT_EQ(r["handovers"].size(), 3u);
}

TEST(WordLearningScenarios, AWordTaughtWithAKnownGoalIsAskedAboutAndLearnedAsASynonym) {
  const EpisodeOutput out = RunDialogue("task_synonym.json");
  const json& r = out.result;
  ExpectOracleMinimum(r);
  EXPECT_TRUE(out.thresholds_met) << r["thresholds"].dump(1);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["unknown_word"], 2);  // give, then deliver
  EXPECT_EQ(r["metrics"]["questions_by_type"]["synonym"], 1);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["unknown_procedure_step"], 2);  // give's, not deliver's
  bool asked = false;
  for (const json& q : r["questions"]) asked = asked || q["text"] == "Is deliver the same as give?";
  EXPECT_TRUE(asked) << r["questions"].dump(1);
  // One task, two words; the second request ran give's procedure.
  const json& tasks = r["knowledge"]["known"]["tasks"];
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks[0]["task"], "give(?obj)");
  EXPECT_EQ(Words(out.agent_state, "task", "give"), json::array({"give", "deliver"}));
  ASSERT_EQ(r["requests"].size(), 2u);
  EXPECT_TRUE(r["requests"][1]["achieved"].get<bool>());
  EXPECT_EQ(r["handovers"].size(), 2u);
}

TEST(WordLearningScenarios, SpeechAgainstPointingIsAskedAboutAndNothingWrongIsLearned) {
  const EpisodeOutput out = RunDialogue("contradiction.json");
  const json& r = out.result;
  ExpectOracleMinimum(r);
  EXPECT_TRUE(out.thresholds_met) << r["thresholds"].dump(1);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["contradiction"], 1);
  bool asked = false;
  for (const json& q : r["questions"]) {
    asked = asked || q["text"] == "You said the wrench, but you point at the screwdriver. Which one do you mean?";
  }
  EXPECT_TRUE(asked) << r["questions"].dump(1);
  // Each object word learned once, the wrench from the object meant: the wrench request
  // handed over the wrench (ground truth id), not the screwdriver the first pointing showed.
  int objects_learned = 0;
  for (const json& l : r["knowledge"]["learned_this_episode"]) objects_learned += l["kind"] == "object";
  EXPECT_EQ(objects_learned, 2);
  ASSERT_EQ(r["handovers"].size(), 2u);
  EXPECT_EQ(r["handovers"][0]["object"], "screwdriver_1");
  EXPECT_EQ(r["handovers"][1]["object"], "wrench_1");
}

}  // namespace
}  // namespace irl::runner
