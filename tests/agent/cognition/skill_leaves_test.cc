// Tests of agent/cognition/skill_leaves.h: every leaf type is registered, keeps its type, name and
// parameters (a JSON round trip), rejects unknown or non-string parameters, asks the context
// the question its type names, and runs an action with `first` on the first tick of a run
// only and tells the context when halted.
#include "agent/cognition/skill_leaves.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "agent/bt/node_registry.h"
#include "tests/agent/cognition/fake_skill_context.h"

namespace irl::agent::cognition {
namespace {
using nlohmann::json;
using testing::FakeSkillContext;

// A fake that counts the ticks of its Retreat and says running until told otherwise.
class SlowRetreat : public FakeSkillContext {
 public:
  int firsts = 0, runs = 0;
  bool done = false;
  bt::Status Retreat(double, bool first) override {
    (first ? firsts : runs) += 1;
    return done ? bt::Status::kSuccess : bt::Status::kRunning;
  }
};

TEST(SkillLeaves, EveryTypeIsRegisteredAndKeepsItsParameters) {
  FakeSkillContext ctx;
  bt::NodeRegistry registry;
  RegisterSkillLeaves(&registry, ctx);
  ASSERT_EQ(LeafTypes().size(), 17u);
  for (const LeafType& t : LeafTypes()) {
    json params = json::object();
    for (const std::string& k : t.keys) params[k] = "v_" + k;
    const std::unique_ptr<bt::Node> n = registry.Create(t.type, "n", params);
    EXPECT_EQ(n->type(), t.type);
    EXPECT_EQ(n->parameters(), params);
    EXPECT_EQ(n->kind(), t.action ? bt::NodeKind::kAction : bt::NodeKind::kCondition) << t.type;
  }
}

TEST(SkillLeaves, RejectsUnknownAndNonStringParameters) {
  FakeSkillContext ctx;
  bt::NodeRegistry registry;
  RegisterSkillLeaves(&registry, ctx);
  try {
    registry.Create("IsHolding", "h", {{"object", "cup"}, {"colour", "red"}});
    FAIL() << "no error";
  } catch (const bt::ParameterError& e) {
    EXPECT_EQ(e.key(), "colour");
    EXPECT_STREQ(e.what(), "unknown parameter");
  }
  try {
    registry.Create("IsHolding", "h", {{"object", 3}});
    FAIL() << "no error";
  } catch (const bt::ParameterError& e) {
    EXPECT_EQ(e.key(), "object");
    EXPECT_STREQ(e.what(), "expected a string");
  }
  EXPECT_THROW(registry.Create("Retreat", "r", nullptr), std::invalid_argument);
}

TEST(SkillLeaves, ConditionsAskTheContextWithTheirSymbols) {
  FakeSkillContext ctx;
  ctx.holding = "cup";
  ctx.affordances = {{"human_2", "cup"}};
  bt::NodeRegistry registry;
  RegisterSkillLeaves(&registry, ctx);
  EXPECT_EQ(registry.Create("IsHolding", "a", {{"object", "cup"}})->Tick(0.0), bt::Status::kSuccess);
  EXPECT_EQ(registry.Create("IsHolding", "b", {{"object", "pen"}})->Tick(0.0), bt::Status::kFailure);
  EXPECT_EQ(registry.Create("HasAffordance", "c", {{"human", "human_2"}, {"object", "cup"},
                                                   {"impasse", "missing_affordance"}})->Tick(0.0),
            bt::Status::kSuccess);
  // A missing symbol is asked as "".
  EXPECT_EQ(registry.Create("HasAffordance", "d", json::object())->Tick(0.0), bt::Status::kFailure);
  EXPECT_EQ(ctx.conditions.back(), R"(HasAffordance{"human":"","object":""})");
}

TEST(SkillLeaves, ActionsRunWithFirstOnceAndReportHalts) {
  SlowRetreat ctx;
  bt::NodeRegistry registry;
  RegisterSkillLeaves(&registry, ctx);
  const std::unique_ptr<bt::Node> n = registry.Create("Retreat", "r", json::object());
  EXPECT_EQ(n->Tick(0.0), bt::Status::kRunning);
  EXPECT_EQ(n->Tick(0.1), bt::Status::kRunning);
  n->Halt(0.2);
  EXPECT_EQ(ctx.halted, (std::vector<std::string>{"Retreat"}));
  EXPECT_EQ(n->Tick(0.3), bt::Status::kRunning);  // a new run
  ctx.done = true;
  EXPECT_EQ(n->Tick(0.4), bt::Status::kSuccess);
  EXPECT_EQ(ctx.firsts, 2);
  EXPECT_EQ(ctx.runs, 2);
}

}  // namespace
}  // namespace irl::agent::cognition
