#include "agent/bt/tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "agent/bt/decorators.h"
#include "agent/bt/fallback.h"
#include "agent/bt/observer.h"
#include "agent/bt/sequence.h"
#include "tests/agent/bt/test_nodes.h"

namespace irl::agent::bt {
namespace {

using testing::FlagCondition;
using testing::ScriptedAction;

// "t path from->to" per change.
std::vector<std::string> Lines(const StatusRecorder& recorder) {
  std::vector<std::string> out;
  for (const auto& c : recorder.changes()) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f", c.time_s);
    out.push_back(std::string(t) + " " + c.path + " " + std::string(ToString(c.previous)) + "->" +
                  std::string(ToString(c.current)));
  }
  return out;
}

// give = ReactiveSequence(known_goal?, Sequence(pickup (2 ticks), putin (1 tick)))
std::unique_ptr<Node> MakeGive(FlagCondition** known, ScriptedAction** pickup,
                               ScriptedAction** putin) {
  auto root = std::make_unique<ReactiveSequence>("give");
  *known = &root->Emplace<FlagCondition>("known_goal");
  auto& steps = root->Emplace<Sequence>("steps");
  *pickup = &steps.Emplace<ScriptedAction>("pickup", Status::kSuccess, 1);
  *putin = &steps.Emplace<ScriptedAction>("putin", Status::kSuccess, 0);
  return root;
}

TEST(TreeTest, ObserversSeeEveryStatusChangeInOrder) {
  FlagCondition* known;
  ScriptedAction* pickup;
  ScriptedAction* putin;
  Tree tree(MakeGive(&known, &pickup, &putin));
  StatusRecorder recorder;
  tree.AddObserver(&recorder);
  EXPECT_EQ(tree.Tick(0.0), Status::kRunning);
  EXPECT_EQ(tree.Tick(0.5), Status::kSuccess);
  EXPECT_EQ(Lines(recorder), (std::vector<std::string>{
                                 "0.0 give/known_goal idle->success",
                                 "0.0 give/steps/pickup idle->running",
                                 "0.0 give/steps idle->running",
                                 "0.0 give idle->running",
                                 // known_goal stays success: no change reported
                                 "0.5 give/steps/pickup running->success",
                                 "0.5 give/steps/putin idle->success",
                                 "0.5 give/steps/pickup success->idle",  // steps completes
                                 "0.5 give/steps/putin success->idle",
                                 "0.5 give/steps running->success",
                                 "0.5 give/known_goal success->idle",  // give completes
                                 "0.5 give/steps success->idle",
                                 "0.5 give running->success",
                             }));
  const StatusChange& first = recorder.changes().front();
  EXPECT_EQ(first.name, "known_goal");
  EXPECT_EQ(first.type, "Flag");
  EXPECT_EQ(first.kind, NodeKind::kCondition);
  EXPECT_EQ(first.tick, 0u);
  EXPECT_EQ(recorder.changes().back().tick, 1u);
  EXPECT_EQ(tree.tick_count(), 2u);
  EXPECT_EQ(tree.status(), Status::kSuccess);
}

TEST(TreeTest, HaltIsReportedAtTheLastTickTime) {
  FlagCondition* known;
  ScriptedAction* pickup;
  ScriptedAction* putin;
  Tree tree(MakeGive(&known, &pickup, &putin));
  StatusRecorder recorder;
  EXPECT_EQ(tree.Tick(1.0), Status::kRunning);
  tree.AddObserver(&recorder);
  tree.Halt();
  EXPECT_EQ(pickup->halts(), 1);
  EXPECT_DOUBLE_EQ(pickup->last_halt_s(), 1.0);
  EXPECT_EQ(Lines(recorder), (std::vector<std::string>{
                                 "1.0 give/known_goal success->idle",
                                 "1.0 give/steps/pickup running->idle",
                                 "1.0 give/steps running->idle",
                                 "1.0 give running->idle",
                             }));
  recorder.Clear();
  tree.Halt(2.0);  // already idle: nothing to report
  EXPECT_TRUE(recorder.changes().empty());
}

TEST(TreeTest, FailingPreconditionHaltsTheRunningSkill) {
  FlagCondition* known;
  ScriptedAction* pickup;
  ScriptedAction* putin;
  Tree tree(MakeGive(&known, &pickup, &putin));
  StatusRecorder recorder;
  tree.AddObserver(&recorder);
  EXPECT_EQ(tree.Tick(0.0), Status::kRunning);
  recorder.Clear();
  known->set(false);
  EXPECT_EQ(tree.Tick(0.1), Status::kFailure);
  EXPECT_EQ(pickup->halts(), 1);
  EXPECT_EQ(Lines(recorder), (std::vector<std::string>{
                                 "0.1 give/known_goal success->failure",
                                 "0.1 give/known_goal failure->idle",
                                 "0.1 give/steps/pickup running->idle",
                                 "0.1 give/steps running->idle",
                                 "0.1 give running->failure",
                             }));
}

TEST(TreeTest, ObserverManagement) {
  Tree tree(std::make_unique<FlagCondition>("c"));
  std::vector<std::string> seen;
  FunctionObserver function([&seen](const StatusChange& c) { seen.push_back("f:" + c.path); });
  StatusRecorder recorder;
  tree.AddObserver(&function);
  tree.AddObserver(&recorder);
  EXPECT_THROW(tree.AddObserver(&recorder), std::invalid_argument);
  EXPECT_THROW(tree.AddObserver(nullptr), std::invalid_argument);
  tree.Tick(0.0);
  EXPECT_EQ(seen, (std::vector<std::string>{"f:c"}));
  EXPECT_EQ(recorder.changes().size(), 1u);
  tree.RemoveObserver(&function);
  static_cast<FlagCondition&>(tree.root()).set(false);
  tree.Tick(0.1);
  EXPECT_EQ(seen.size(), 1u);
  EXPECT_EQ(recorder.changes().size(), 2u);
  EXPECT_EQ(ToJson(recorder.changes()[1]),
            (nlohmann::json{{"time_s", 0.1}, {"tick", 1}, {"path", "c"}, {"type", "Flag"},
                            {"kind", "condition"}, {"from", "success"}, {"to", "failure"}}));
}

TEST(TreeTest, TimeMustBeFiniteAndMonotonic) {
  Tree tree(std::make_unique<FlagCondition>("c"));
  tree.Tick(1.0);
  tree.Tick(1.0);  // equal times are allowed (several ticks at one instant)
  EXPECT_THROW(tree.Tick(0.5), std::invalid_argument);
  EXPECT_THROW(tree.Tick(std::nan("")), std::invalid_argument);
  EXPECT_THROW(tree.Tick(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(tree.Halt(0.9), std::invalid_argument);
  EXPECT_EQ(tree.tick_count(), 2u);
  EXPECT_DOUBLE_EQ(*tree.last_time_s(), 1.0);
}

TEST(TreeTest, FindByPath) {
  FlagCondition* known;
  ScriptedAction* pickup;
  ScriptedAction* putin;
  Tree tree(MakeGive(&known, &pickup, &putin));
  EXPECT_EQ(tree.Find("give"), &tree.root());
  EXPECT_EQ(tree.Find("give/steps/putin"), putin);
  EXPECT_EQ(putin->path(), "give/steps/putin");
  EXPECT_EQ(tree.Find("give/steps/nothing"), nullptr);
  EXPECT_EQ(tree.Find("take/steps"), nullptr);
  EXPECT_EQ(tree.Find(""), nullptr);
  int nodes = 0;
  int max_depth = 0;
  ForEachNode(tree.root(), [&](const Node&, int depth) {
    ++nodes;
    max_depth = std::max(max_depth, depth);
  });
  EXPECT_EQ(nodes, 5);
  EXPECT_EQ(max_depth, 2);
}

TEST(TreeTest, GrowingAFallbackAfterAnImpasse) {
  // The IRL pattern: a failing condition is an impasse; after learning, a new branch is
  // added to the fallback and the tree resumes.
  auto root = std::make_unique<Fallback>("get_goal");
  auto* known = &root->Emplace<FlagCondition>("goal_known", false);
  auto* ask = &root->Emplace<ScriptedAction>("ask_goal", Status::kRunning);
  Tree tree(std::move(root));
  auto& fallback = static_cast<Fallback&>(tree.root());
  EXPECT_EQ(tree.Tick(0.0), Status::kRunning);
  EXPECT_THROW(fallback.AddChild(std::make_unique<FlagCondition>("x")), std::logic_error);
  EXPECT_THROW(fallback.RemoveChild(0), std::logic_error);
  tree.Halt();
  EXPECT_EQ(ask->halts(), 1);
  fallback.InsertChild(0, std::make_unique<FlagCondition>("learned_goal", true));
  EXPECT_THROW(fallback.AddChild(std::make_unique<FlagCondition>("goal_known")),
               std::invalid_argument);  // sibling names are unique
  EXPECT_EQ(tree.Tick(1.0), Status::kSuccess);
  EXPECT_EQ(known->ticks(), 1);
  EXPECT_EQ(tree.Find("get_goal/learned_goal")->path(), "get_goal/learned_goal");
  auto removed = fallback.RemoveChild(0);
  EXPECT_EQ(removed->parent(), nullptr);
  EXPECT_EQ(removed->path(), "learned_goal");
  EXPECT_EQ(fallback.child_count(), 2u);
}

TEST(TreeTest, ReplaceRootHaltsTheOldOne) {
  auto* old_action = new ScriptedAction("old", Status::kRunning);
  Tree tree{std::unique_ptr<Node>(old_action)};
  StatusRecorder recorder;
  tree.AddObserver(&recorder);
  tree.Tick(0.0);
  auto old = tree.ReplaceRoot(std::make_unique<FlagCondition>("new"));
  EXPECT_EQ(old_action->halts(), 1);
  EXPECT_EQ(tree.Tick(0.1), Status::kSuccess);
  EXPECT_EQ(Lines(recorder), (std::vector<std::string>{"0.0 old idle->running", "0.0 old running->idle",
                                                       "0.1 new idle->success"}));
  old->Tick(0.2);  // the released root is no longer observed
  EXPECT_EQ(recorder.changes().size(), 3u);
}

TEST(TreeTest, MovedTreeKeepsItsObservers) {
  StatusRecorder recorder;
  Tree a(std::make_unique<FlagCondition>("c"));
  a.AddObserver(&recorder);
  Tree b(std::move(a));
  b.Tick(0.0);
  EXPECT_EQ(recorder.changes().size(), 1u);
}

TEST(TreeTest, IdenticalTreesGiveIdenticalRecordings) {
  std::vector<nlohmann::json> runs;
  for (int run = 0; run < 2; ++run) {
    FlagCondition* known;
    ScriptedAction* pickup;
    ScriptedAction* putin;
    Tree tree(MakeGive(&known, &pickup, &putin));
    StatusRecorder recorder;
    tree.AddObserver(&recorder);
    for (int k = 0; k < 5; ++k) tree.Tick(0.1 * k);
    nlohmann::json all = nlohmann::json::array();
    for (const auto& c : recorder.changes()) all.push_back(ToJson(c));
    runs.push_back(all);
  }
  EXPECT_EQ(runs[0].dump(), runs[1].dump());
}

TEST(TreeTest, NullRootThrows) { EXPECT_THROW(Tree(nullptr), std::invalid_argument); }

}  // namespace
}  // namespace irl::agent::bt
