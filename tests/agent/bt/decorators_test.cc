#include "agent/bt/decorators.h"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "tests/agent/bt/test_nodes.h"

namespace irl::agent::bt {
namespace {

using testing::FlagCondition;
using testing::ScriptedAction;
constexpr Status kIdle = Status::kIdle;
constexpr Status kRunning = Status::kRunning;
constexpr Status kSuccess = Status::kSuccess;
constexpr Status kFailure = Status::kFailure;

TEST(InverterTest, SwapsSuccessAndFailure) {
  Inverter inv("not", std::make_unique<FlagCondition>("c", true));
  auto& c = static_cast<FlagCondition&>(inv.child(0));
  EXPECT_EQ(inv.Tick(0.0), kFailure);
  EXPECT_EQ(c.status(), kIdle);  // reset on completion
  c.set(false);
  EXPECT_EQ(inv.Tick(0.1), kSuccess);
  EXPECT_EQ(inv.child_count(), 1u);
}

TEST(InverterTest, RunningStaysRunningAndHaltReachesTheChild) {
  Inverter inv("not");
  auto& a = static_cast<ScriptedAction&>(
      inv.SetChild(std::make_unique<ScriptedAction>("a", kSuccess, 1)));
  EXPECT_EQ(inv.Tick(0.0), kRunning);
  EXPECT_EQ(inv.Tick(0.1), kFailure);
  a.set_result(kRunning);
  EXPECT_EQ(inv.Tick(0.2), kRunning);
  EXPECT_THROW(inv.SetChild(std::make_unique<FlagCondition>("x")), std::logic_error);
  inv.Halt(0.3);
  EXPECT_EQ(a.halts(), 1);
  EXPECT_EQ(a.status(), kIdle);
  EXPECT_EQ(inv.status(), kIdle);
}

TEST(RetryTest, TriesAFailingChildNumAttemptsTimesInOneTick) {
  Retry retry("retry", 3, std::make_unique<ScriptedAction>("grasp", kFailure));
  auto& grasp = static_cast<ScriptedAction&>(retry.child(0));
  EXPECT_EQ(retry.Tick(0.0), kFailure);
  EXPECT_EQ(grasp.starts(), 3);  // the first try and two re-ticks
  EXPECT_EQ(grasp.status(), kIdle);
  EXPECT_EQ(retry.failures(), 0);
  EXPECT_EQ(retry.Tick(0.1), kFailure);  // a new run gets three attempts again
  EXPECT_EQ(grasp.starts(), 6);
}

TEST(RetryTest, StopsAtTheFirstSuccess) {
  int calls = 0;
  Retry retry("retry", 5,
              std::make_unique<Action>("flaky", [&calls](double) {
                return ++calls < 3 ? Status::kFailure : Status::kSuccess;
              }));
  EXPECT_EQ(retry.Tick(0.0), kSuccess);
  EXPECT_EQ(calls, 3);
}

TEST(RetryTest, RetryOfOneIsASingleAttempt) {
  Retry retry("once", 1, std::make_unique<ScriptedAction>("a", kFailure));
  EXPECT_EQ(retry.Tick(0.0), kFailure);
  EXPECT_EQ(static_cast<ScriptedAction&>(retry.child(0)).starts(), 1);
  EXPECT_THROW(Retry("never", 0), std::invalid_argument);
  EXPECT_THROW(Retry("never", -1), std::invalid_argument);
}

TEST(RetryTest, RunningAttemptsContinueOverTicks) {
  // Each attempt takes two ticks (running, then failure): 3 attempts.
  Retry retry("retry", 3, std::make_unique<ScriptedAction>("move", kFailure, 1));
  auto& move = static_cast<ScriptedAction&>(retry.child(0));
  EXPECT_EQ(retry.Tick(0.0), kRunning);  // attempt 1 running
  EXPECT_EQ(retry.Tick(0.1), kRunning);  // attempt 1 failed, attempt 2 started (running)
  EXPECT_EQ(retry.failures(), 1);
  EXPECT_EQ(retry.Tick(0.2), kRunning);  // attempt 2 failed, attempt 3 running
  EXPECT_EQ(retry.failures(), 2);
  EXPECT_EQ(retry.Tick(0.3), kFailure);  // attempt 3 failed
  EXPECT_EQ(move.starts(), 3);
  EXPECT_EQ(move.ticks(), 6);
}

TEST(RetryTest, HaltResetsTheAttempts) {
  Retry retry("retry", 2, std::make_unique<ScriptedAction>("move", kFailure, 1));
  auto& move = static_cast<ScriptedAction&>(retry.child(0));
  EXPECT_EQ(retry.Tick(0.0), kRunning);
  EXPECT_EQ(retry.Tick(0.1), kRunning);
  EXPECT_EQ(retry.failures(), 1);
  retry.Halt(0.15);
  EXPECT_EQ(move.halts(), 1);
  EXPECT_EQ(retry.failures(), 0);
  EXPECT_EQ(retry.Tick(0.2), kRunning);
  EXPECT_EQ(retry.Tick(0.3), kRunning);  // still one attempt left: the count restarted
  EXPECT_EQ(retry.Tick(0.4), kFailure);
}

TEST(DecoratorTest, TickingWithoutAChildThrows) {
  Inverter inv("lonely");
  EXPECT_EQ(inv.child_count(), 0u);
  EXPECT_THROW(inv.Tick(0.0), std::logic_error);
  EXPECT_THROW(inv.child(0), std::out_of_range);
}

// A user-defined decorator by derivation: succeeds whatever the child's outcome.
class ForceSuccess : public Decorator {
 public:
  using Decorator::Decorator;
  std::string type() const override { return "ForceSuccess"; }

 protected:
  Status DoTick(double now_s) override {
    const Status s = decorated().Tick(now_s);
    if (s == Status::kRunning) return s;
    decorated().Halt(now_s);
    return Status::kSuccess;
  }
};

TEST(DecoratorTest, UserDefinedSubclass) {
  ForceSuccess force("force", std::make_unique<FlagCondition>("c", false));
  EXPECT_EQ(force.Tick(0.0), kSuccess);
  EXPECT_EQ(force.kind(), NodeKind::kDecorator);
  EXPECT_EQ(force.child(0).status(), kIdle);
}

// A user-defined decorator from a function: a timeout in simulated seconds.
std::unique_ptr<FunctionDecorator> MakeTimeout(const std::string& name, double timeout_s,
                                               std::unique_ptr<Node> child) {
  auto started = std::make_shared<std::optional<double>>();
  auto node = std::make_unique<FunctionDecorator>(
      name,
      [started, timeout_s](Node& c, double now_s) {
        if (!*started) *started = now_s;
        if (now_s - **started > timeout_s) {
          started->reset();
          return Status::kFailure;  // FunctionDecorator halts the running child
        }
        const Status s = c.Tick(now_s);
        if (s != Status::kRunning) started->reset();
        return s;
      },
      "Timeout", nlohmann::json{{"timeout_s", timeout_s}}, std::move(child));
  node->set_on_halted([started](double) { started->reset(); });
  return node;
}

TEST(DecoratorTest, FunctionDecoratorTimeoutHaltsTheRunningChild) {
  auto timeout = MakeTimeout("timeout", 1.0, std::make_unique<ScriptedAction>("wait", kRunning));
  auto& wait = static_cast<ScriptedAction&>(timeout->child(0));
  EXPECT_EQ(timeout->type(), "Timeout");
  EXPECT_EQ(timeout->parameters(), (nlohmann::json{{"timeout_s", 1.0}}));
  EXPECT_EQ(timeout->Tick(0.0), kRunning);
  EXPECT_EQ(timeout->Tick(0.5), kRunning);
  EXPECT_EQ(timeout->Tick(1.0), kRunning);
  EXPECT_EQ(timeout->Tick(1.25), kFailure);  // 1.25 s > 1 s after the start
  EXPECT_EQ(wait.halts(), 1);
  EXPECT_DOUBLE_EQ(wait.last_halt_s(), 1.25);
  EXPECT_EQ(wait.status(), kIdle);
  EXPECT_EQ(timeout->Tick(2.0), kRunning);  // a new run, a new start time
  timeout->Halt(2.5);
  EXPECT_EQ(wait.halts(), 2);
  EXPECT_EQ(timeout->Tick(3.0), kRunning);  // on_halted cleared the start time
  EXPECT_EQ(timeout->Tick(3.9), kRunning);
}

TEST(DecoratorTest, FunctionDecoratorRejectsBadArguments) {
  EXPECT_THROW(FunctionDecorator("d", nullptr), std::invalid_argument);
  EXPECT_THROW(FunctionDecorator("d", [](Node&, double) { return Status::kSuccess; }, "D",
                                 nlohmann::json::array()),
               std::invalid_argument);
  FunctionDecorator idle("d", [](Node&, double) { return Status::kIdle; }, "D", nlohmann::json::object(),
                         std::make_unique<FlagCondition>("c"));
  EXPECT_THROW(idle.Tick(0.0), std::logic_error);
}

}  // namespace
}  // namespace irl::agent::bt
