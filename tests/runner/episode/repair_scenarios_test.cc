// The repair scenarios end to end (scenarios/dialogue/mistakes_and_repair.json, stop_mid_motion.json,
// stop_at_full_speed.json, wrong_during_grasp.json, wrong_while_carried.json;
// docs/dialogue.md "Mistakes and repair"): the people's scripted mistakes are repaired, judged
// by the testbench from the world (grasp contacts, the objects handed over, the arm's joint
// speeds), with the oracle's questions and no wrong knowledge at the end.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/run_dialogue.h"

namespace irl::runner {
namespace {
using nlohmann::json;
using test_support::RunDialogue;

void ExpectRepaired(const EpisodeOutput& out, int mistakes) {
  const json& r = out.result;
  const json& m = r["metrics"];
  ASSERT_TRUE(m["success"].get<bool>()) << r["transcript"].dump(1);
  EXPECT_EQ(m["questions_asked"], m["questions_oracle_min"]) << r["questions"].dump(1);
  EXPECT_EQ(m["questions_by_type"], m["questions_oracle_min_by_type"]);
  EXPECT_EQ(m["mistakes_injected"], mistakes);
  EXPECT_EQ(m["mistakes_repaired"], mistakes) << r["mistakes"].dump(1);
  EXPECT_EQ(m["wrong_knowledge_at_end"], 0) << r["mistakes"].dump(1);
  EXPECT_TRUE(out.thresholds_met) << r["thresholds"].dump(1);
}

bool Asked(const json& r, const std::string& text) {
  for (const json& q : r["questions"]) {
    if (q["text"] == text) return true;
  }
  return false;
}

TEST(RepairScenarios, AStopHaltsTheArmWithinATenthOfASecondAndTheRequestGoesOn) {
  const EpisodeOutput out = RunDialogue("stop_mid_motion.json");
  const json& r = out.result;
  ExpectRepaired(out, 1);
  EXPECT_TRUE(Asked(r, "I stopped. Shall I continue?")) << r["questions"].dump(1);
  ASSERT_EQ(r["mistakes"].size(), 1u);
  const json& stop = r["mistakes"][0];
  EXPECT_EQ(stop["kind"], "stop");
  // Measured by the testbench from the joint speeds after the spoken "stop".
  EXPECT_LE(stop["halt_s"].get<double>(), 0.1);
  EXPECT_GT(stop["halt_s"].get<double>(), 0.0);
  EXPECT_LE(r["metrics"]["stop_halt_max_s"].get<double>(), 0.1);
  ASSERT_EQ(r["handovers"].size(), 1u);
  EXPECT_EQ(r["handovers"][0]["object"], "screwdriver_1");
}

// "stop" once a joint is faster than 1 rad/s (the arm at full speed, ground truth).
TEST(RepairScenarios, AStopAtFullSpeedHaltsTheArmWithinATenthOfASecond) {
  const EpisodeOutput out = RunDialogue("stop_at_full_speed.json");
  const json& r = out.result;
  ExpectRepaired(out, 1);
  ASSERT_EQ(r["mistakes"].size(), 1u);
  EXPECT_EQ(r["mistakes"][0]["kind"], "stop");
  EXPECT_GT(r["mistakes"][0]["halt_s"].get<double>(), 0.0);
  EXPECT_LE(r["metrics"]["stop_halt_max_s"].get<double>(), 0.1);
}

TEST(RepairScenarios, YouAreWrongDuringAGraspHaltsItAndTheGraspIsShownAgain) {
  const EpisodeOutput out = RunDialogue("wrong_during_grasp.json");
  const json& r = out.result;
  ExpectRepaired(out, 1);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["repair"], 1);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["missing_affordance"], 1);
  EXPECT_TRUE(Asked(r, "Sorry, I forget that. Please show me again where to take the screwdriver, and where not to."))
      << r["questions"].dump(1);
  ASSERT_EQ(r["mistakes"].size(), 1u);
  const json& m = r["mistakes"][0];
  EXPECT_EQ(m["kind"], "you_are_wrong");
  EXPECT_EQ(m["during_grasp"], true);
  // Measured by the testbench from the joint speeds after the words.
  EXPECT_GT(m["halt_s"].get<double>(), 0.0);
  EXPECT_LE(m["halt_s"].get<double>(), 0.1);
  EXPECT_EQ(m["request_achieved"], true);
  // The halted grasp never closed: the one grasp is the one after the lesson shown again.
  ASSERT_EQ(r["grasps"].size(), 1u);
  EXPECT_GT(r["grasps"][0]["time_s"].get<double>(), m["made_s"].get<double>());
  ASSERT_EQ(r["handovers"].size(), 1u);
  EXPECT_EQ(r["handovers"][0]["object"], "screwdriver_1");
}

// Said once the robot carries the object away (0.1 m above its rest, ground truth): halted, put
// back where it was taken, the grasp shown again, taken again and handed over.
TEST(RepairScenarios, YouAreWrongWhileCarriedPutsTheObjectBackAndTheGraspIsShownAgain) {
  const EpisodeOutput out = RunDialogue("wrong_while_carried.json");
  const json& r = out.result;
  ExpectRepaired(out, 1);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["repair"], 1);
  ASSERT_EQ(r["mistakes"].size(), 1u);
  const json& m = r["mistakes"][0];
  EXPECT_EQ(m["during_grasp"], true);
  EXPECT_LE(m["halt_s"].get<double>(), 0.1);
  EXPECT_EQ(m["request_achieved"], true);
  bool put_back = false;
  for (const json& t : r["transcript"]) {
    put_back = put_back || t["text"] == "I see, I stop, put the screwdriver back and forget how you showed me to take it.";
  }
  EXPECT_TRUE(put_back) << r["transcript"].dump(1);
  // Two grasps: the one carried when the words came, and the one after the lesson shown again,
  // of the screwdriver where the robot put it down.
  ASSERT_EQ(r["grasps"].size(), 2u);
  EXPECT_LT(r["grasps"][0]["time_s"].get<double>(), m["made_s"].get<double>());
  EXPECT_GT(r["grasps"][1]["time_s"].get<double>(), m["made_s"].get<double>());
  EXPECT_EQ(r["grasps"][1]["held"], true);
  ASSERT_EQ(r["handovers"].size(), 1u);
  EXPECT_EQ(r["handovers"][0]["object"], "screwdriver_1");
}

TEST(RepairScenarios, AWrongWordAWrongPartAndAYouAreWrongAreRepairedAndNothingWrongIsLeft) {
  const EpisodeOutput out = RunDialogue("mistakes_and_repair.json");
  const json& r = out.result;
  ExpectRepaired(out, 3);
  EXPECT_EQ(r["metrics"]["questions_by_type"]["repair"], 1);
  EXPECT_TRUE(Asked(r, "Sorry, I forget that. Please show me again where to take the wrench, and where not to."))
      << r["questions"].dump(1);
  bool corrected = false;  // the robot's reply to the correction, in the transcript
  for (const json& t : r["transcript"]) corrected = corrected || t["text"] == "I see: that is the screwdriver, not the wrench.";
  EXPECT_TRUE(corrected) << r["transcript"].dump(1);
  // "you are wrong": the wrench's grasp withdrawn, asked for again at the next wrench request.
  EXPECT_EQ(r["metrics"]["questions_by_type"]["missing_affordance"], 3);
  // She meant the screwdriver, then the wrench twice, then the screwdriver by its right word
  // (ground truth ids).
  ASSERT_EQ(r["handovers"].size(), 4u);
  EXPECT_EQ(r["handovers"][0]["object"], "screwdriver_1");
  EXPECT_EQ(r["handovers"][1]["object"], "wrench_1");
  EXPECT_EQ(r["handovers"][2]["object"], "wrench_1");
  EXPECT_EQ(r["handovers"][3]["object"], "screwdriver_1");
  // Every wrench grasp by the head, none touching the handle she showed by mistake.
  for (const json& g : r["grasps"]) {
    if (g["object"] != "wrench_1") continue;
    for (const json& p : g["parts_touched"]) EXPECT_NE(p, "handle") << g.dump();
  }
}

}  // namespace
}  // namespace irl::runner
