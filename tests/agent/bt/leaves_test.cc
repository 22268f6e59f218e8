#include "agent/bt/leaves.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace irl::agent::bt {
namespace {

TEST(ConditionTest, TrueIsSuccessFalseIsFailure) {
  bool holds = true;
  Condition c("holds", [&holds](double) { return holds; }, "IsInHand",
              nlohmann::json{{"object", "screwdriver"}});
  EXPECT_EQ(c.kind(), NodeKind::kCondition);
  EXPECT_EQ(c.type(), "IsInHand");
  EXPECT_EQ(c.parameters()["object"], "screwdriver");
  EXPECT_EQ(c.Tick(0.0), Status::kSuccess);
  holds = false;
  EXPECT_EQ(c.Tick(0.1), Status::kFailure);
  ASSERT_TRUE(c.last_tick_s().has_value());
  EXPECT_DOUBLE_EQ(*c.last_tick_s(), 0.1);
}

TEST(ConditionTest, ConditionSeesSimulatedTime) {
  Condition later("later", [](double now_s) { return now_s >= 2.0; });
  EXPECT_EQ(later.Tick(1.9), Status::kFailure);
  EXPECT_EQ(later.Tick(2.0), Status::kSuccess);
}

TEST(ActionTest, MultiTickActionWithCallbacks) {
  // Moves for 1.5 simulated seconds.
  int starts = 0;
  int halts = 0;
  Action::Callbacks callbacks;
  callbacks.on_start = [&starts](double) {
    ++starts;
    return Status::kRunning;
  };
  Action* self = nullptr;
  callbacks.on_running = [&self](double now_s) {
    return now_s - *self->start_s() >= 1.5 ? Status::kSuccess : Status::kRunning;
  };
  callbacks.on_halted = [&halts](double) { ++halts; };
  Action move("move", callbacks, "MoveTo", nlohmann::json{{"target", "home"}});
  self = &move;
  EXPECT_EQ(move.kind(), NodeKind::kAction);
  EXPECT_EQ(move.Tick(10.0), Status::kRunning);
  EXPECT_EQ(move.Tick(11.0), Status::kRunning);
  EXPECT_EQ(move.Tick(11.5), Status::kSuccess);
  EXPECT_EQ(starts, 1);
  EXPECT_EQ(move.Tick(12.0), Status::kRunning);  // a new run
  EXPECT_EQ(starts, 2);
  EXPECT_DOUBLE_EQ(*move.start_s(), 12.0);
  move.Halt(12.5);
  EXPECT_EQ(halts, 1);
  EXPECT_EQ(move.status(), Status::kIdle);
  EXPECT_EQ(move.Tick(13.0), Status::kRunning);
  EXPECT_EQ(starts, 3);
}

TEST(ActionTest, OnHaltedOnlyWhenRunning) {
  int halts = 0;
  Action::Callbacks callbacks;
  callbacks.on_start = [](double) { return Status::kSuccess; };
  callbacks.on_halted = [&halts](double) { ++halts; };
  Action say("say", callbacks);
  EXPECT_EQ(say.Tick(0.0), Status::kSuccess);
  say.Halt(0.1);  // not running: reset to idle, no OnHalted
  EXPECT_EQ(halts, 0);
  EXPECT_EQ(say.status(), Status::kIdle);
}

TEST(ActionTest, SingleFunctionIsCalledEveryTick) {
  int calls = 0;
  Action a("a", [&calls](double) { return ++calls < 3 ? Status::kRunning : Status::kFailure; });
  EXPECT_EQ(a.Tick(0.0), Status::kRunning);
  EXPECT_EQ(a.Tick(0.1), Status::kRunning);
  EXPECT_EQ(a.Tick(0.2), Status::kFailure);
  EXPECT_EQ(a.type(), "Action");
  EXPECT_EQ(a.parameters(), nlohmann::json::object());
}

TEST(ActionTest, ReturningIdleIsAProgrammingError) {
  Action a("a", [](double) { return Status::kIdle; });
  EXPECT_THROW(a.Tick(0.0), std::logic_error);
}

TEST(LeafTest, BadConstructionThrows) {
  EXPECT_THROW(Condition("c", nullptr), std::invalid_argument);
  EXPECT_THROW(Condition("", [](double) { return true; }), std::invalid_argument);
  EXPECT_THROW(Condition("a/b", [](double) { return true; }), std::invalid_argument);
  EXPECT_THROW(Condition("c", [](double) { return true; }, ""), std::invalid_argument);
  EXPECT_THROW(Condition("c", [](double) { return true; }, "C", nlohmann::json(3)),
               std::invalid_argument);
  EXPECT_THROW(Action("a", Action::TickFunction()), std::invalid_argument);
}

TEST(StatusTest, Names) {
  for (Status s : {Status::kIdle, Status::kRunning, Status::kSuccess, Status::kFailure}) {
    EXPECT_EQ(StatusFromString(ToString(s)), s);
  }
  EXPECT_EQ(ToString(Status::kRunning), "running");
  EXPECT_FALSE(StatusFromString("done").has_value());
}

}  // namespace
}  // namespace irl::agent::bt
