// Tests of agent/knowledge/goal.h: predicates and goals as text (ToString / ParseGoal), and
// the binding and generalisation of variables (thesis 3.1, 3.3).
#include "agent/knowledge/goal.h"

#include <gtest/gtest.h>

#include <string>

#include "agent/knowledge/human.h"
#include "agent/knowledge/skill_step.h"

namespace irl::agent::knowledge {
namespace {

SymbolicPredicate P(const std::string& name, std::vector<std::string> args) { return {name, std::move(args)}; }

TEST(Goal, ToStringJoinsArgumentsAndPredicates) {
  EXPECT_EQ(ToString(P("In", {"screwdriver", "hand"})), "In(screwdriver, hand)");
  EXPECT_EQ(ToString(P("Holds", {"?obj"})), "Holds(?obj)");
  Goal g{{P("In", {"?obj", "hand"}), P("On", {"cup", "table"})}};
  EXPECT_EQ(ToString(g), "In(?obj, hand) & On(cup, table)");
  EXPECT_EQ(ToString(Goal{}), "");
  EXPECT_TRUE(Goal{}.empty());
  EXPECT_FALSE(g.empty());
}

TEST(Goal, ParseGoalIsTheInverseOfToString) {
  const Goal g{{P("In", {"?obj", "hand"}), P("On", {"cup", "table"}), P("Near", {"a_1", "b2", "c"})}};
  const auto parsed = ParseGoal(ToString(g));
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(*parsed, g);
  EXPECT_EQ(ToString(*parsed), ToString(g));
}

TEST(Goal, ParseGoalToleratesSpacesAroundSymbols) {
  const auto g = ParseGoal("  In ( screwdriver ,hand )&On(cup,table)  ");
  ASSERT_TRUE(g.has_value());
  ASSERT_EQ(g->conjunction.size(), 2u);
  EXPECT_EQ(g->conjunction[0], P("In", {"screwdriver", "hand"}));
  EXPECT_EQ(g->conjunction[1], P("On", {"cup", "table"}));
}

TEST(Goal, ParseGoalRejectsMalformedText) {
  for (const char* bad : {"", "   ", "In", "In(", "In)", "(a)", "In()", "In(a,)", "In(,a)", "In(a b)",
                          "In(a) &", "& In(a)", "In(a) & & On(b)", "In(a))", "In((a)", "In(a)x", "In(a) On(b)",
                          "I n(a)", "In(a-b)", "In(a?)", "In(a, ?obj?)", "In(a)&"}) {
    EXPECT_FALSE(ParseGoal(bad).has_value()) << "accepted `" << bad << "`";
  }
}

TEST(Goal, BindReplacesBoundVariablesOnly) {
  const Goal g = *ParseGoal("In(?obj, hand) & Near(?obj, ?other)");
  const Goal b = Bind(g, {{"?obj", "screwdriver"}, {"?unused", "x"}});
  EXPECT_EQ(ToString(b), "In(screwdriver, hand) & Near(screwdriver, ?other)");
  // The original is not changed; an empty binding is the identity.
  EXPECT_EQ(ToString(g), "In(?obj, hand) & Near(?obj, ?other)");
  EXPECT_EQ(Bind(g, {}), g);
  // Only whole arguments are bound, not parts of symbols, and predicate names are left alone.
  const Goal h = *ParseGoal("In(?objects, hand)");
  EXPECT_EQ(Bind(h, {{"?obj", "x"}}), h);
  const Goal named = *ParseGoal("hand(hand)");
  EXPECT_EQ(ToString(Bind(named, {{"hand", "table"}})), "hand(table)");
}

TEST(Goal, GeneraliseIsTheInverseOfBind) {
  const Goal stated = *ParseGoal("In(screwdriver, hand)");
  const std::map<std::string, std::string> bindings{{"?obj", "screwdriver"}};
  const Goal general = Generalise(stated, bindings);
  EXPECT_EQ(ToString(general), "In(?obj, hand)");
  EXPECT_EQ(Bind(general, bindings), stated);
  // give(wrench) then reuses the generalised goal.
  EXPECT_EQ(ToString(Bind(general, {{"?obj", "wrench"}})), "In(wrench, hand)");
  // A value that does not occur leaves the goal as it is.
  EXPECT_EQ(Generalise(stated, {{"?obj", "wrench"}}), stated);
}

TEST(SkillStep, ToStringAndEquality) {
  const SkillStep a{"pickup", {"?obj"}};
  EXPECT_EQ(ToString(a), "pickup(?obj)");
  EXPECT_EQ(ToString(SkillStep{"putin", {"hand"}}), "putin(hand)");
  EXPECT_EQ(ToString(SkillStep{"move", {"a", "b"}}), "move(a, b)");
  EXPECT_EQ(a, (SkillStep{"pickup", {"?obj"}}));
  EXPECT_FALSE(a == (SkillStep{"pickup", {"hand"}}));
  EXPECT_FALSE(a == (SkillStep{"putin", {"?obj"}}));
}

TEST(Human, KeyAndCharacterised) {
  Human h;
  h.tag_id = 7;
  EXPECT_EQ(h.Key(), "human_7");
  EXPECT_FALSE(h.Characterised());
  h.name = "Bob";
  EXPECT_FALSE(h.Characterised()) << "a person without a dominant hand is not characterised";
  h.dominant_hand = "left";
  EXPECT_TRUE(h.Characterised());
  h.name.clear();
  EXPECT_FALSE(h.Characterised());
}

}  // namespace
}  // namespace irl::agent::knowledge
