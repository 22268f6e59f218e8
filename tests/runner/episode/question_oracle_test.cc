// Tests of runner/episode/question_oracle.h: the minimum number of questions a scenario's unknowns
// require, from hand-built interaction specs (each request's meaning is data of its step) and the
// testbench's initial knowledge (DESIGN.md §6).
#include "runner/episode/question_oracle.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace irl::runner {
namespace {
using operators::ScriptStep;

operators::OperatorSpec Op(const std::string& id, int tag, bool teaches_give) {
  operators::OperatorSpec op;
  op.id = id;
  op.tag_id = tag;
  op.name = id == "h1" ? "Alice" : "Bob";
  op.dominant_hand = id == "h1" ? "right" : "left";
  if (teaches_give) op.teaching["give"] = {"the goal is {object} in hand", {"pickup {object}", "putin hand"}, ""};
  return op;
}

ScriptStep Arrive(const std::string& who) { return {who, ScriptStep::Kind::kArrive, "", 1.0, false}; }
ScriptStep Leave(const std::string& who) { return {who, ScriptStep::Kind::kLeave, "", 1.0, false}; }
// A request whose meaning is its script step's data: the words are what is said, and the oracle
// reads only `task` and `objects`.
ScriptStep Say(const std::string& who, const std::string& task, const std::vector<std::string>& objects) {
  ScriptStep s{who, ScriptStep::Kind::kSay, "words the oracle does not read", 1.0, false};
  s.task = task;
  s.objects = objects;
  return s;
}
ScriptStep Why(const std::string& who) {
  ScriptStep s{who, ScriptStep::Kind::kSay, "why", 1.0, false};
  s.asks_explanation = true;
  return s;
}

// Thesis table 6.4: H1 known, H2 not; give, the screwdriver and the wrench unknown.
operators::InteractionSpec Table64() {
  operators::InteractionSpec spec;
  spec.operators = {Op("h1", 1, true), Op("h2", 2, false)};
  spec.known_humans = {{1, "Alice", "right"}};
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), Say("h1", "give", {"wrench"}), Why("h1"),
                 Leave("h1"), Arrive("h2"), Say("h2", "give", {"wrench"})};
  return spec;
}

ScriptKnowledge AliceKnown() { return PriorKnowledge(Table64()); }

TEST(QuestionOracle, PriorKnowledgeIsTheScenariosAgentSection) {
  const ScriptKnowledge k = AliceKnown();
  EXPECT_EQ(k.humans, std::set<int>{1});
  EXPECT_EQ(k.task_steps, (std::map<std::string, std::size_t>{{"pickup", 0}, {"putin", 0}}));
  EXPECT_EQ(k.tasks_with_pickup, std::set<std::string>{"pickup"});
  EXPECT_TRUE(k.objects.empty());
  EXPECT_TRUE(k.grasps.empty());
}

TEST(QuestionOracle, WhatTheScriptTaughtIsTheNextInitialKnowledge) {
  const OracleCount first = OracleMinimumQuestions(Table64(), AliceKnown());
  EXPECT_EQ(first.taught.humans, (std::set<int>{1, 2}));
  EXPECT_EQ(first.taught.task_steps.at("give"), 2u);
  EXPECT_EQ(first.taught.tasks_with_pickup, (std::set<std::string>{"pickup", "give"}));
  EXPECT_EQ(first.taught.objects, (std::set<std::string>{"screwdriver", "wrench"}));
  EXPECT_EQ(first.taught.grasps, (std::set<std::pair<int, std::string>>{{1, "screwdriver"}, {1, "wrench"}, {2, "wrench"}}));
  // The same script again from what it taught asks nothing, and teaches nothing new.
  const OracleCount again = OracleMinimumQuestions(Table64(), Union(AliceKnown(), first.taught));
  EXPECT_EQ(again.total, 0);
  EXPECT_EQ(ScriptKnowledgeText(again.taught), ScriptKnowledgeText(first.taught));
}

TEST(QuestionOracle, ThesisTable64IsNine) {
  const OracleCount c = OracleMinimumQuestions(Table64(), AliceKnown());
  EXPECT_EQ(c.total, 9);
  EXPECT_EQ(c.by_type, (std::map<std::string, int>{{"unknown_word", 1},
                                                   {"unknown_procedure_step", 2},
                                                   {"unknown_object", 2},
                                                   {"missing_affordance", 3},
                                                   {"unknown_human", 1}}));
}

TEST(QuestionOracle, AKnownPersonIsNotAsked) {
  ScriptKnowledge k = AliceKnown();
  k.humans.insert(2);
  const OracleCount c = OracleMinimumQuestions(Table64(), k);
  EXPECT_EQ(c.total, 8);
  EXPECT_EQ(c.by_type.count("unknown_human"), 0u);
  // Nobody known: both are asked.
  operators::InteractionSpec nobody = Table64();
  nobody.known_humans.clear();
  EXPECT_EQ(OracleMinimumQuestions(nobody, PriorKnowledge(nobody)).by_type.at("unknown_human"), 2);
}

TEST(QuestionOracle, AReusedTaskAsksNeitherGoalNorSteps) {
  ScriptKnowledge k = AliceKnown();
  k.task_steps["give"] = 2;
  k.tasks_with_pickup.insert("give");
  k.objects = {"screwdriver", "wrench"};
  k.grasps = {{1, "screwdriver"}, {1, "wrench"}};
  const OracleCount c = OracleMinimumQuestions(Table64(), k);
  // Only Bob: who he is and how he wants the wrench.
  EXPECT_EQ(c.total, 2);
  EXPECT_EQ(c.by_type, (std::map<std::string, int>{{"unknown_human", 1}, {"missing_affordance", 1}}));
}

TEST(QuestionOracle, ATaskWithoutPickupNeedsNoGrasp) {
  operators::InteractionSpec spec;
  operators::OperatorSpec op = Op("h1", 1, false);
  op.teaching["look"] = {"the goal is {object} in hand", {"putin hand"}, ""};
  spec.operators = {op};
  spec.script = {Arrive("h1"), Say("h1", "look", {"wrench"}), Say("h1", "putin", {})};
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type, (std::map<std::string, int>{{"unknown_word", 1}, {"unknown_procedure_step", 1},
                                                   {"unknown_object", 1}}));
  EXPECT_EQ(c.total, 3);
  // The prior pickup on its own needs the object and the grasp.
  spec.script = {Arrive("h1"), Say("h1", "pickup", {"wrench"})};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).by_type,
            (std::map<std::string, int>{{"unknown_object", 1}, {"missing_affordance", 1}}));
}

TEST(QuestionOracle, RepeatedRequestsCountOnce) {
  operators::InteractionSpec spec = Table64();
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), Say("h1", "give", {"screwdriver"}),
                 Leave("h1"),  Arrive("h1"),                       Say("h1", "give", {"screwdriver"}),
                 Why("h1")};
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.total, 5);  // the word give (and its goal), 2 steps, the screwdriver, Alice's grasp of it
  EXPECT_EQ(c.by_type.at("unknown_object"), 1);
  EXPECT_EQ(c.by_type.at("missing_affordance"), 1);
  // A person arriving twice is asked once.
  spec.script = {Arrive("h2"), Leave("h2"), Arrive("h2")};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).total, 1);
}

TEST(QuestionOracle, AnUntaughtTaskCountsItsWordAndItsGoal) {
  operators::InteractionSpec spec = Table64();
  spec.script = {Arrive("h2"), Say("h2", "give", {"wrench"})};  // Bob does not teach give
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type.at("unknown_word"), 1);
  EXPECT_EQ(c.by_type.at("unknown_goal"), 1);
  const auto n = [&](const char* type) { return c.by_type.count(type) ? c.by_type.at(type) : 0; };
  EXPECT_EQ(n("unknown_procedure_step"), 0);
  EXPECT_EQ(n("missing_affordance"), 0) << "a procedure without a pickup step needs no grasp";
  EXPECT_EQ(c.total, 4);  // Bob, the word, the goal, the wrench
}

TEST(QuestionOracle, ASynonymCostsItsWordAndOneQuestionNoSteps) {
  operators::InteractionSpec spec = Table64();
  spec.operators[0].teaching["deliver"].same_as = "give";
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), Say("h1", "deliver", {"wrench"})};
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type, (std::map<std::string, int>{{"unknown_word", 2},
                                                   {"synonym", 1},
                                                   {"unknown_procedure_step", 2},
                                                   {"unknown_object", 2},
                                                   {"missing_affordance", 2}}));
  EXPECT_EQ(c.taught.task_steps.at("deliver"), 2u);
  EXPECT_TRUE(c.taught.tasks_with_pickup.count("deliver"));
  EXPECT_EQ(c.taught.task_goals.at("deliver"), "the goal is {object} in hand");
  // Asked before give is known, deliver is a new task taught with give's goal and steps.
  spec.script = {Arrive("h1"), Say("h1", "deliver", {"wrench"})};
  const OracleCount first = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(first.by_type.count("synonym"), 0u);
  EXPECT_EQ(first.by_type.at("unknown_procedure_step"), 2);
  // Taught with give's goal but meant as another task: the question, then its own steps.
  spec.operators[0].teaching["deliver"] = {"the goal is {object} in hand", {"pickup {object}", "putin hand"}, ""};
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), Say("h1", "deliver", {"screwdriver"})};
  const OracleCount other = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(other.by_type.at("synonym"), 1);
  EXPECT_EQ(other.by_type.at("unknown_procedure_step"), 4);
  EXPECT_EQ(other.total, 9);  // 2 words, 1 synonym, 4 steps, the screwdriver's word and grasp
}

TEST(QuestionOracle, PointingAtAKnownObjectForANewWordIsOneContradiction) {
  operators::InteractionSpec spec = Table64();
  ScriptStep wrong = Say("h1", "give", {"wrench"});
  wrong.points_at = "screwdriver";
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), wrong};
  const OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type.at("contradiction"), 1);
  EXPECT_EQ(c.by_type.at("unknown_object"), 2);
  EXPECT_EQ(c.total, 8);  // give, 2 steps, 2 object words, 2 grasps, the contradiction
  // Before the screwdriver is known the robot cannot see a contradiction: none is counted.
  ScriptStep first = Say("h1", "give", {"wrench"});
  first.points_at = "screwdriver";
  spec.script = {Arrive("h1"), first, Say("h1", "give", {"screwdriver"})};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).by_type.count("contradiction"), 0u);
  // The object of the request already known: nobody is asked to point, no contradiction.
  ScriptStep known = Say("h1", "give", {"wrench"});
  known.points_at = "screwdriver";
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), Say("h1", "give", {"wrench"}), known};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).by_type.count("contradiction"), 0u);
}

// The repairs (operators/scripted_mistakes.cc): a wrong part costs one repair question (the
// demonstration asked again) where its grasp is asked; a stop one ("Shall I continue?"); a wrong
// word teaches the robot that word, and its correction makes it unknown again while what was
// taught under it belongs to the object meant.
TEST(QuestionOracle, RepairQuestionsComeFromTheScript) {
  operators::InteractionSpec spec = Table64();
  ScriptStep part = Say("h1", "give", {"screwdriver"});
  part.wrong_part = "shaft";
  ScriptStep stop{"h1", ScriptStep::Kind::kStop, "", 10.0, true};
  spec.script = {Arrive("h1"), part, stop};
  OracleCount c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type.at("repair"), 2);
  EXPECT_EQ(c.total, 7);  // give, 2 steps, the screwdriver, its grasp, two repairs
  // A wrong part where no grasp is shown (already known): no repair.
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), part};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).by_type.count("repair"), 0u);

  ScriptStep word = Say("h1", "give", {"screwdriver"});
  word.wrong_word = "wrench";
  ScriptStep correction{"h1", ScriptStep::Kind::kSay, "that is not the wrench, it is the screwdriver", 1.0, false};
  correction.corrects = "wrench";
  correction.corrected_to = "screwdriver";
  spec.script = {Arrive("h1"), word, correction, Say("h1", "give", {"wrench"}), Say("h1", "give", {"screwdriver"})};
  c = OracleMinimumQuestions(spec, AliceKnown());
  // give 1 + 2 steps; "wrench" taught (object, grasp), then the wrench itself (object, grasp);
  // the screwdriver known from the correction, with its grasp: nothing more.
  EXPECT_EQ(c.by_type.at("unknown_object"), 2);
  EXPECT_EQ(c.by_type.at("missing_affordance"), 2);
  EXPECT_EQ(c.total, 7);
  EXPECT_EQ(c.taught.objects, (std::set<std::string>{"screwdriver", "wrench"}));
  EXPECT_TRUE(c.taught.grasps.count({1, "screwdriver"}));
  // Without the correction, the later wrench request is not asked about (the robot thinks it knows it).
  spec.script = {Arrive("h1"), word, Say("h1", "give", {"wrench"})};
  EXPECT_EQ(OracleMinimumQuestions(spec, AliceKnown()).total, 5);
  // "you are wrong": the last lesson (the screwdriver's grasp) is asked again when next needed.
  ScriptStep wrong{"h1", ScriptStep::Kind::kSay, "you are wrong", 1.0, false};
  wrong.you_are_wrong = true;
  spec.script = {Arrive("h1"), Say("h1", "give", {"screwdriver"}), wrong, Say("h1", "give", {"screwdriver"})};
  c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type.at("missing_affordance"), 2);
  EXPECT_EQ(c.by_type.at("unknown_object"), 1);
  EXPECT_EQ(c.total, 6);
  // Said during the grasp (concurrent): the grasp is asked again at once (a repair) and shown
  // again, so the next request asks nothing about it.
  wrong.concurrent = true;
  spec.script[2] = wrong;
  c = OracleMinimumQuestions(spec, AliceKnown());
  EXPECT_EQ(c.by_type.at("missing_affordance"), 1);
  EXPECT_EQ(c.by_type.at("repair"), 1);
  EXPECT_EQ(c.total, 6);
  EXPECT_TRUE(c.taught.grasps.count({1, "screwdriver"}));
}

}  // namespace
}  // namespace irl::runner
