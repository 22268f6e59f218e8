#include "agent/bt/fallback.h"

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

TEST(FallbackTest, FirstSuccessWinsWithoutTickingTheRest) {
  std::vector<std::string> log;
  Fallback fb("fb");
  fb.Emplace<FlagCondition>("a", false, &log);
  fb.Emplace<FlagCondition>("b", true, &log);
  fb.Emplace<FlagCondition>("c", true, &log);
  EXPECT_EQ(fb.Tick(0.0), kSuccess);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kIdle, kIdle, kIdle}));
}

TEST(FallbackTest, AllChildrenFail) {
  std::vector<std::string> log;
  Fallback fb("fb");
  fb.Emplace<FlagCondition>("a", false, &log);
  fb.Emplace<ScriptedAction>("b", kFailure, 0, &log);
  fb.Emplace<FlagCondition>("c", false, &log);
  EXPECT_EQ(fb.Tick(0.0), kFailure);
  EXPECT_EQ(log, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kIdle, kIdle, kIdle}));
  EXPECT_EQ(fb.Tick(0.1), kFailure);
  EXPECT_EQ(log.size(), 6u);
}

TEST(FallbackTest, RemembersTheRunningChild) {
  std::vector<std::string> log;
  Fallback fb("fb");
  auto& known = fb.Emplace<FlagCondition>("known", false, &log);
  auto& ask = fb.Emplace<ScriptedAction>("ask", kSuccess, 2, &log);
  fb.Emplace<ScriptedAction>("never", kSuccess, 0, &log);
  EXPECT_EQ(fb.Tick(0.0), kRunning);
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kFailure, kRunning, kIdle}));
  EXPECT_EQ(fb.current_child(), 1u);
  known.set(true);  // with memory, the failed child is not re-checked while ask runs
  EXPECT_EQ(fb.Tick(0.1), kRunning);
  EXPECT_EQ(fb.Tick(0.2), kSuccess);
  EXPECT_EQ(log, (std::vector<std::string>{"known", "ask", "ask", "ask"}));
  EXPECT_EQ(ask.starts(), 1);
  EXPECT_EQ(fb.current_child(), 0u);
  EXPECT_EQ(fb.Tick(0.3), kSuccess);  // a new run starts at the first child
  EXPECT_EQ(log.back(), "known");
}

TEST(FallbackTest, RunningChildThatFailsMovesOnToTheNext) {
  Fallback fb("fb");
  fb.Emplace<ScriptedAction>("a", kFailure, 1);
  auto& b = fb.Emplace<ScriptedAction>("b", kRunning);
  EXPECT_EQ(fb.Tick(0.0), kRunning);
  EXPECT_EQ(b.starts(), 0);
  EXPECT_EQ(fb.Tick(0.1), kRunning);  // a failed, b started in the same tick
  EXPECT_EQ(b.starts(), 1);
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kFailure, kRunning}));
}

TEST(FallbackTest, HaltStopsTheRunningChild) {
  Fallback fb("fb");
  fb.Emplace<FlagCondition>("a", false);
  auto& b = fb.Emplace<ScriptedAction>("b", kRunning);
  EXPECT_EQ(fb.Tick(0.0), kRunning);
  fb.Halt(0.4);
  EXPECT_EQ(b.halts(), 1);
  EXPECT_DOUBLE_EQ(b.last_halt_s(), 0.4);
  EXPECT_EQ(fb.status(), kIdle);
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kIdle, kIdle}));
  EXPECT_EQ(fb.current_child(), 0u);
}

TEST(FallbackTest, EmptyFallbackFails) {
  Fallback fb("empty");
  EXPECT_EQ(fb.Tick(0.0), kFailure);
  ReactiveFallback reactive("empty");
  EXPECT_EQ(reactive.Tick(0.0), kFailure);
}

TEST(ReactiveFallbackTest, HigherPriorityChildSucceedingHaltsTheRunningOne) {
  std::vector<std::string> log;
  ReactiveFallback fb("fb");
  auto& done = fb.Emplace<FlagCondition>("done", false, &log);
  auto& work = fb.Emplace<ScriptedAction>("work", kRunning, 0, &log);
  EXPECT_EQ(fb.Tick(0.0), kRunning);
  EXPECT_EQ(fb.Tick(0.1), kRunning);
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kFailure, kRunning}));
  EXPECT_EQ(log, (std::vector<std::string>{"done", "work", "done", "work"}));
  done.set(true);
  EXPECT_EQ(fb.Tick(0.2), kSuccess);
  EXPECT_EQ(work.halts(), 1);
  EXPECT_DOUBLE_EQ(work.last_halt_s(), 0.2);
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kIdle, kIdle}));
}

TEST(ReactiveFallbackTest, HigherPriorityChildRunningHaltsTheLowerOne) {
  ReactiveFallback fb("fb");
  auto& a = fb.Emplace<ScriptedAction>("a", kFailure);
  auto& b = fb.Emplace<ScriptedAction>("b", kRunning);
  EXPECT_EQ(fb.Tick(0.0), kRunning);
  a.set_running_ticks(3);
  EXPECT_EQ(fb.Tick(0.1), kRunning);
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kRunning, kIdle}));
  EXPECT_EQ(b.halts(), 1);
}

TEST(ReactiveFallbackTest, AllFail) {
  ReactiveFallback fb("fb");
  fb.Emplace<FlagCondition>("a", false);
  fb.Emplace<FlagCondition>("b", false);
  EXPECT_EQ(fb.Tick(0.0), kFailure);
  EXPECT_EQ(ChildStatuses(fb), (std::vector<Status>{kIdle, kIdle}));
}

}  // namespace
}  // namespace irl::agent::bt
