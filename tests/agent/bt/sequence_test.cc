#include "agent/bt/sequence.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/agent/bt/test_nodes.h"

namespace irl::agent::bt {
namespace {

using testing::ChildStatuses;
using testing::FlagCondition;
using testing::ScriptedAction;
constexpr Status kIdle = Status::kIdle;
constexpr Status kRunning = Status::kRunning;
constexpr Status kSuccess = Status::kSuccess;
constexpr Status kFailure = Status::kFailure;

TEST(SequenceTest, AllChildrenSucceedInOrderThenReset) {
  std::vector<std::string> log;
  Sequence seq("seq");
  seq.Emplace<FlagCondition>("a", true, &log);
  auto& b = seq.Emplace<ScriptedAction>("b", kSuccess, 0, &log);
  seq.Emplace<FlagCondition>("c", true, &log);
  EXPECT_EQ(seq.Tick(0.0), kSuccess);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(seq.status(), kSuccess);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kIdle, kIdle, kIdle}));  // reset on completion
  EXPECT_EQ(b.halts(), 0);  // b was not running: no OnHalted
  EXPECT_EQ(seq.Tick(0.1), kSuccess);
  EXPECT_EQ(log.size(), 6u);  // a new run from the first child
}

TEST(SequenceTest, FailsOnFirstFailureWithoutTickingTheRest) {
  std::vector<std::string> log;
  Sequence seq("seq");
  seq.Emplace<FlagCondition>("a", true, &log);
  auto& b = seq.Emplace<FlagCondition>("b", false, &log);
  seq.Emplace<FlagCondition>("c", true, &log);
  EXPECT_EQ(seq.Tick(0.0), kFailure);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kIdle, kIdle, kIdle}));
  b.set(true);
  EXPECT_EQ(seq.Tick(0.1), kSuccess);  // restarts at the first child after a failure
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "a", "b", "c"}));
}

TEST(SequenceTest, RemembersTheRunningChild) {
  std::vector<std::string> log;
  Sequence seq("seq");
  auto& a = seq.Emplace<FlagCondition>("a", true, &log);
  auto& b = seq.Emplace<ScriptedAction>("b", kSuccess, 2, &log);
  auto& c = seq.Emplace<ScriptedAction>("c", kSuccess, 0, &log);
  EXPECT_EQ(seq.Tick(0.0), kRunning);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kSuccess, kRunning, kIdle}));
  EXPECT_EQ(seq.current_child(), 1u);
  a.set(false);  // with memory, a finished step is not re-checked
  EXPECT_EQ(seq.Tick(0.1), kRunning);
  EXPECT_EQ(seq.Tick(0.2), kSuccess);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "b", "b", "c"}));
  EXPECT_EQ(a.ticks(), 1);
  EXPECT_EQ(b.starts(), 1);
  EXPECT_EQ(b.ticks(), 3);
  EXPECT_EQ(c.starts(), 1);
  EXPECT_EQ(seq.current_child(), 0u);
}

TEST(SequenceTest, RunningChildThatFailsFailsTheSequence) {
  Sequence seq("seq");
  seq.Emplace<FlagCondition>("a");
  seq.Emplace<ScriptedAction>("b", kFailure, 1);
  auto& c = seq.Emplace<ScriptedAction>("c");
  EXPECT_EQ(seq.Tick(0.0), kRunning);
  EXPECT_EQ(seq.Tick(0.1), kFailure);
  EXPECT_EQ(c.starts(), 0);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kIdle, kIdle, kIdle}));
}

TEST(SequenceTest, HaltStopsTheRunningChildAndForgetsThePosition) {
  Sequence seq("seq");
  auto& a = seq.Emplace<ScriptedAction>("a");
  auto& b = seq.Emplace<ScriptedAction>("b", kRunning);
  EXPECT_EQ(seq.Tick(1.0), kRunning);
  seq.Halt(1.5);
  EXPECT_EQ(seq.status(), kIdle);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kIdle, kIdle}));
  EXPECT_EQ(b.halts(), 1);
  EXPECT_DOUBLE_EQ(b.last_halt_s(), 1.5);
  EXPECT_EQ(a.halts(), 0);  // it had already succeeded
  EXPECT_EQ(seq.current_child(), 0u);
  EXPECT_EQ(seq.Tick(2.0), kRunning);
  EXPECT_EQ(a.starts(), 2);  // restarted from the first child
  EXPECT_EQ(b.starts(), 2);
  seq.Halt(2.5);
  seq.Halt(2.6);  // halting an idle node does nothing
  EXPECT_EQ(b.halts(), 2);
}

TEST(SequenceTest, EmptySequenceSucceeds) {
  Sequence seq("empty");
  EXPECT_EQ(seq.Tick(0.0), kSuccess);
  ReactiveSequence reactive("empty");
  EXPECT_EQ(reactive.Tick(0.0), kSuccess);
}

TEST(ReactiveSequenceTest, RechecksEarlierChildrenEveryTick) {
  std::vector<std::string> log;
  ReactiveSequence seq("skill");
  auto& pre = seq.Emplace<FlagCondition>("precondition", true, &log);
  auto& act = seq.Emplace<ScriptedAction>("act", kSuccess, 2, &log);
  EXPECT_EQ(seq.Tick(0.0), kRunning);
  EXPECT_EQ(seq.Tick(0.1), kRunning);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kSuccess, kRunning}));
  EXPECT_EQ(seq.Tick(0.2), kSuccess);
  EXPECT_EQ(log, (std::vector<std::string>{"precondition", "act", "precondition", "act",
                                           "precondition", "act"}));
  EXPECT_EQ(pre.ticks(), 3);
  EXPECT_EQ(act.starts(), 1);  // the running action was continued, not restarted
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kIdle, kIdle}));
}

TEST(ReactiveSequenceTest, FailingConditionHaltsTheRunningAction) {
  ReactiveSequence seq("skill");
  auto& pre = seq.Emplace<FlagCondition>("precondition");
  auto& act = seq.Emplace<ScriptedAction>("act", kRunning);
  EXPECT_EQ(seq.Tick(0.0), kRunning);
  pre.set(false);
  EXPECT_EQ(seq.Tick(0.1), kFailure);
  EXPECT_EQ(act.halts(), 1);
  EXPECT_DOUBLE_EQ(act.last_halt_s(), 0.1);
  EXPECT_EQ(act.status(), kIdle);
  pre.set(true);
  EXPECT_EQ(seq.Tick(0.2), kRunning);
  EXPECT_EQ(act.starts(), 2);  // a new run
}

TEST(ReactiveSequenceTest, EarlierChildRunningHaltsLaterRunningChild) {
  ReactiveSequence seq("seq");
  auto& a = seq.Emplace<ScriptedAction>("a", kSuccess);
  auto& b = seq.Emplace<ScriptedAction>("b", kRunning);
  EXPECT_EQ(seq.Tick(0.0), kRunning);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kSuccess, kRunning}));
  a.set_running_ticks(5);  // a's next run takes a while
  EXPECT_EQ(seq.Tick(0.1), kRunning);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kRunning, kIdle}));
  EXPECT_EQ(b.halts(), 1);
  EXPECT_EQ(a.starts(), 2);
}

TEST(ReactiveSequenceTest, HaltPropagates) {
  ReactiveSequence seq("seq");
  seq.Emplace<FlagCondition>("pre");
  auto& inner = seq.Emplace<Sequence>("inner");
  auto& act = inner.Emplace<ScriptedAction>("act", kRunning);
  EXPECT_EQ(seq.Tick(0.0), kRunning);
  EXPECT_EQ(inner.status(), kRunning);
  seq.Halt(0.5);
  EXPECT_EQ(act.halts(), 1);
  EXPECT_EQ(inner.status(), kIdle);
  EXPECT_EQ(ChildStatuses(seq), (std::vector<Status>{kIdle, kIdle}));
}

}  // namespace
}  // namespace irl::agent::bt
