// Tests of runner/episode/question_oracle.h: the minimum number of questions a scenario's unknowns
// require, from hand-built interaction specs and initial knowledge (DESIGN.md §6).
#include "runner/episode/question_oracle.h"

#include <gtest/gtest.h>

#include <string>

namespace irl::runner {
namespace {
using nlohmann::json;
using operators::ScriptStep;

operators::OperatorSpec Op(const std::string& id, int tag, bool teaches_give) {
  operators::OperatorSpec op;
  op.id = id;
  op.tag_id = tag;
  op.name = id == "h1" ? "Alice" : "Bob";
  op.dominant_hand = id == "h1" ? "right" : "left";
  if (teaches_give) op.teaching["give"] = {"the goal is {object} in hand", {"pickup {object}", "putin hand"}};
  return op;
}

ScriptStep Arrive(const std::string& who) { return {who, ScriptStep::Kind::kArrive, "", 1.0, false}; }
ScriptStep Leave(const std::string& who) { return {who, ScriptStep::Kind::kLeave, "", 1.0, false}; }
ScriptStep Say(const std::string& who, const std::string& text) { return {who, ScriptStep::Kind::kSay, text, 1.0, false}; }

// Thesis table 6.4: H1 known, H2 not; give, the screwdriver and the wrench unknown.
operators::InteractionSpec Table64() {
  operators::InteractionSpec spec;
  spec.operators = {Op("h1", 1, true), Op("h2", 2, false)};
  spec.script = {Arrive("h1"), Say("h1", "give screwdriver"), Say("h1", "give wrench"), Say("h1", "why"),
                 Leave("h1"), Arrive("h2"), Say("h2", "give wrench")};
  return spec;
}

InitialKnowledge AliceKnown() {
  return InitialKnowledgeFrom({{"humans", {{{"human", "human_1"}, {"name", "Alice"}, {"dominant_hand", "right"}}}}});
}

TEST(QuestionOracle, InitialKnowledgeFromTheKnowledgeReport) {
  const json known = {
      {"humans",
       {{{"human", "human_1"}, {"name", "Alice"}, {"dominant_hand", "right"}},
        {{"human", "human_3"}, {"name", ""}, {"dominant_hand", ""}}}},  // seen, not characterised
      {"tasks",
       {{{"task", "give(?obj)"}, {"goal", "In(?obj, hand)"}, {"steps", {"pickup(?obj)", "putin(hand)"}}},
        {{"task", "fetch(?obj)"}, {"goal", ""}, {"steps", json::array()}}}},  // goal not learned
      {"objects", {"wrench"}},
      {"grasp_preferences", {{{"human", "human_1"}, {"object", "wrench"}}}}};
  const InitialKnowledge k = InitialKnowledgeFrom(known);
  EXPECT_EQ(k.humans, std::set<int>{1});
  EXPECT_EQ(k.task_steps.at("give"), 2u);
  EXPECT_EQ(k.task_steps.at("pickup"), 0u);
  EXPECT_EQ(k.task_steps.count("fetch"), 0u);
  EXPECT_EQ(k.tasks_with_pickup, (std::set<std::string>{"pickup", "give"}));
  EXPECT_EQ(k.objects, std::set<std::string>{"wrench"});
  EXPECT_EQ(k.grasps.count({"human_1", "wrench"}), 1u);
  const InitialKnowledge empty = InitialKnowledgeFrom(json::object());
  EXPECT_TRUE(empty.humans.empty());
  EXPECT_EQ(empty.task_steps.size(), 2u);
}

TEST(QuestionOracle, ThesisTable64IsNine) {
  const OracleCount c = OracleMinimumQuestions(Table64(), AliceKnown());
  EXPECT_EQ(c.total, 9);
  EXPECT_EQ(c.by_type, (std::map<std::string, int>{{"unknown_goal", 1},
                                                   {"unknown_procedure_step", 2},
                                                   {"unknown_object", 2},
                                                   {"missing_affordance", 3},
                                                   {"unknown_human", 1}}));
}

TEST(QuestionOracle, AKnownPersonIsNotAsked) {
  InitialKnowledge k = AliceKnown();
  k.humans.insert(2);
  const OracleCount c = OracleMinimumQuestions(Table64(), k);
  EXPECT_EQ(c.total, 8);
  EXPECT_EQ(c.by_type.count("unknown_human"), 0u);
  // Nobody known: both are asked.
  EXPECT_EQ(OracleMinimumQuestions(Table64(), InitialKnowledgeFrom(json::object())).by_type.at("unknown_human"), 2);
}

TEST(QuestionOracle, AReusedTaskAsksNeitherGoalNorSteps) {
  const InitialKnowledge k = InitialKnowledgeFrom(
      {{"humans", {{{"human", "human_1"}, {"name", "Alice"}, {"dominant_hand", "right"}}}},
       {"tasks", {{{"task", "give(?obj)"}, {"goal", "In(?obj, hand)"}, {"steps", {"pickup(?obj)", "putin(hand)"}}}}},
       {"objects", {"screwdriver", "wrench"}},
       {"grasp_preferences", {{{"human", "human_1"}, {"object", "screwdriver"}}, {{"human", "human_1"}, {"object", "wrench"}}}}});
  const OracleCount c = OracleMinimumQuestions(Table64(), k);
  // Only Bob: who he is and how he wants the wrench.
  EXPECT_EQ(c.total, 2);
  EXPECT_EQ(c.by_type, (std::map<std::string, int>{{"unknown_human", 1}, {"missing_affordance", 1}}));
}

TEST(QuestionOracle, ATaskWithoutPickupNeedsNoGrasp) {
  operators::InteractionSpec spec;
  operators::OperatorSpec op = Op("h1", 1, false);
  op.teaching["look"] = {"the goal is {object} in hand", {"putin hand"}};
  spec.operators = {op};
  spec.script = {Arrive("h1"), Say("h1", "look wrench"), Say("h1", "putin hand")};
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type, (std::map<std::string, int>{{"unknown_goal", 1}, {"unknown_procedure_step", 1},
                                                   {"unknown_object", 1}}));
  EXPECT_EQ(c.total, 3);
  // The prior pickup on its own needs the object and the grasp.
  spec.script = {Arrive("h1"), Say("h1", "pickup wrench")};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).by_type,
            (std::map<std::string, int>{{"unknown_object", 1}, {"missing_affordance", 1}}));
}

TEST(QuestionOracle, RepeatedRequestsCountOnce) {
  operators::InteractionSpec spec = Table64();
  spec.script = {Arrive("h1"),          Say("h1", "give screwdriver"), Say("h1", "give screwdriver"),
                 Leave("h1"),           Arrive("h1"),                  Say("h1", "give screwdriver"),
                 Say("h1", "why")};
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.total, 5);  // goal, 2 steps, the screwdriver, Alice's grasp of it
  EXPECT_EQ(c.by_type.at("unknown_object"), 1);
  EXPECT_EQ(c.by_type.at("missing_affordance"), 1);
  // A person arriving twice is asked once.
  spec.script = {Arrive("h2"), Leave("h2"), Arrive("h2")};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).total, 1);
}

TEST(QuestionOracle, AnUntaughtTaskCountsOnlyItsGoal) {
  operators::InteractionSpec spec = Table64();
  spec.script = {Arrive("h2"), Say("h2", "give wrench")};  // Bob does not teach give
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type.at("unknown_goal"), 1);
  const auto n = [&](const char* type) { return c.by_type.count(type) ? c.by_type.at(type) : 0; };
  EXPECT_EQ(n("unknown_procedure_step"), 0);
  EXPECT_EQ(n("missing_affordance"), 0) << "a procedure without a pickup step needs no grasp";
  EXPECT_EQ(c.total, 3);  // Bob, the goal, the wrench
}

}  // namespace
}  // namespace irl::runner
