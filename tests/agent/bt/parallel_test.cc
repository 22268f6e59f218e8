#include "agent/bt/parallel.h"

#include <gtest/gtest.h>

#include <stdexcept>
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

TEST(ParallelTest, TwoOfThreeSucceeds) {
  Parallel par("sense", 2, 1);
  auto& a = par.Emplace<ScriptedAction>("a", kSuccess, 0);
  auto& b = par.Emplace<ScriptedAction>("b", kSuccess, 2);
  auto& c = par.Emplace<ScriptedAction>("c", kRunning);
  EXPECT_EQ(par.Tick(0.0), kRunning);
  EXPECT_EQ(ChildStatuses(par), (std::vector<Status>{kSuccess, kRunning, kRunning}));
  EXPECT_EQ(par.success_count(), 1u);
  EXPECT_EQ(par.Tick(0.1), kRunning);
  EXPECT_EQ(par.Tick(0.2), kSuccess);  // b succeeded: 2 of 3
  EXPECT_EQ(a.ticks(), 1);             // a completed child is not ticked again
  EXPECT_EQ(b.ticks(), 3);
  EXPECT_EQ(c.ticks(), 2);             // the decision came before c's turn in the last tick
  EXPECT_EQ(c.halts(), 1);             // the still-running child is halted
  EXPECT_EQ(ChildStatuses(par), (std::vector<Status>{kIdle, kIdle, kIdle}));
  EXPECT_EQ(par.success_count(), 0u);
}

TEST(ParallelTest, OneFailureOfThreeFailsWithN1) {
  Parallel par("sense", 2, 1);
  auto& a = par.Emplace<ScriptedAction>("a", kRunning);
  par.Emplace<ScriptedAction>("b", kFailure, 1);
  auto& c = par.Emplace<ScriptedAction>("c", kSuccess, 5);
  EXPECT_EQ(par.Tick(0.0), kRunning);
  EXPECT_EQ(par.Tick(0.1), kFailure);
  EXPECT_EQ(a.halts(), 1);
  EXPECT_EQ(c.ticks(), 1);  // not ticked after b's failure decided
  EXPECT_EQ(c.halts(), 1);
  EXPECT_EQ(ChildStatuses(par), (std::vector<Status>{kIdle, kIdle, kIdle}));
}

TEST(ParallelTest, FailureThresholdTwo) {
  Parallel par("p", 1, 2);
  par.Emplace<FlagCondition>("a", false);
  par.Emplace<ScriptedAction>("b", kFailure, 1);
  par.Emplace<ScriptedAction>("c", kRunning);
  EXPECT_EQ(par.Tick(0.0), kRunning);  // one failure so far
  EXPECT_EQ(par.failure_count(), 1u);
  EXPECT_EQ(par.Tick(0.1), kFailure);  // the second
}

TEST(ParallelTest, FailsAsSoonAsSuccessIsImpossible) {
  Parallel par("all", 3, 3);  // every child must succeed; failing needs 3 failures...
  par.Emplace<FlagCondition>("a", false);
  auto& b = par.Emplace<ScriptedAction>("b", kRunning);
  auto& c = par.Emplace<ScriptedAction>("c", kRunning);
  EXPECT_EQ(par.Tick(0.0), kFailure);  // ...but after one failure 3 successes are impossible
  EXPECT_EQ(b.starts(), 0);
  EXPECT_EQ(c.starts(), 0);
}

TEST(ParallelTest, ImpossibleThresholdsThrow) {
  Parallel never_succeeds("p", 4, 1);
  for (const char* n : {"a", "b", "c"}) never_succeeds.Emplace<FlagCondition>(n);
  EXPECT_THROW(never_succeeds.Tick(0.0), std::logic_error);
  EXPECT_THROW(never_succeeds.CheckThresholds(), std::logic_error);
  Parallel never_fails("p", 1, 4);
  for (const char* n : {"a", "b", "c"}) never_fails.Emplace<FlagCondition>(n);
  EXPECT_THROW(never_fails.Tick(0.0), std::logic_error);
  Parallel too_negative("p", -5, 1);
  for (const char* n : {"a", "b", "c"}) too_negative.Emplace<FlagCondition>(n);
  EXPECT_THROW(too_negative.Tick(0.0), std::logic_error);
  Parallel empty("p", 1, 1);
  EXPECT_THROW(empty.Tick(0.0), std::logic_error);
  EXPECT_THROW(Parallel("p", 0, 1), std::invalid_argument);
  EXPECT_THROW(Parallel("p", 1, 0), std::invalid_argument);
  try {
    never_succeeds.CheckThresholds();
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("never succeed"), std::string::npos) << e.what();
  }
}

TEST(ParallelTest, NegativeThresholdsCountFromAllChildren) {
  Parallel par("p");  // defaults: success -1 (all), failure 1
  EXPECT_EQ(par.success_threshold(), -1);
  EXPECT_EQ(par.failure_threshold(), 1);
  par.Emplace<ScriptedAction>("a", kSuccess, 0);
  par.Emplace<ScriptedAction>("b", kSuccess, 1);
  par.Emplace<ScriptedAction>("c", kSuccess, 2);
  EXPECT_EQ(par.ResolvedSuccessThreshold(), 3);
  EXPECT_EQ(par.Tick(0.0), kRunning);
  EXPECT_EQ(par.Tick(0.1), kRunning);
  EXPECT_EQ(par.Tick(0.2), kSuccess);
  Parallel all_but_one("q", -2, -1);
  all_but_one.Emplace<FlagCondition>("a");
  all_but_one.Emplace<FlagCondition>("b", false);
  all_but_one.Emplace<FlagCondition>("c");
  EXPECT_EQ(all_but_one.ResolvedSuccessThreshold(), 2);
  EXPECT_EQ(all_but_one.ResolvedFailureThreshold(), 3);
  EXPECT_EQ(all_but_one.Tick(0.0), kSuccess);
}

TEST(ParallelTest, DecidesRightAfterTheDecisiveChild) {
  std::vector<std::string> log;
  Parallel par("p", 1, 1);
  par.Emplace<FlagCondition>("a", true, &log);
  par.Emplace<FlagCondition>("b", true, &log);
  EXPECT_EQ(par.Tick(0.0), kSuccess);
  EXPECT_EQ(log, (std::vector<std::string>{"a"}));
}

TEST(ParallelTest, HaltResetsRunningAndCompletedChildren) {
  Parallel par("p", 2, 1);
  auto& a = par.Emplace<ScriptedAction>("a", kSuccess, 0);
  auto& b = par.Emplace<ScriptedAction>("b", kRunning);
  par.Emplace<ScriptedAction>("c", kRunning);
  EXPECT_EQ(par.Tick(0.0), kRunning);
  par.Halt(0.05);
  EXPECT_EQ(par.status(), kIdle);
  EXPECT_EQ(ChildStatuses(par), (std::vector<Status>{kIdle, kIdle, kIdle}));
  EXPECT_EQ(b.halts(), 1);
  EXPECT_EQ(a.halts(), 0);
  EXPECT_EQ(par.success_count(), 0u);
  EXPECT_EQ(par.Tick(0.1), kRunning);
  EXPECT_EQ(a.starts(), 2);  // completed children run again after a halt
}

}  // namespace
}  // namespace irl::agent::bt
