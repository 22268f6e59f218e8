// The episode loop (runner/episode/episode_loop.h) with a hand-built task kind: what it hears
// reaches the agent on the next tick, the robot's speech is stamped, the kind ends the episode
// or the time limit does, the shared keys of result.json, the recording and the timing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "runner/episode/episode_loop.h"
#include "runner/input/scenario.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {
using nlohmann::json;

Scenario TinyScenario(double max_sim_time_s) {
  const std::string text = R"({"schema_version": 1, "name": "loop", "seed": 3,
    "world": {"objects": [{"id": "obj", "model": "screwdriver", "pose": {"x": 0, "y": 0, "yaw_deg": 0}}]},
    "render": {"wrist": false, "scene": false},
    "task": {"type": "pick_by_part", "object": "obj", "part": "handle", "instruct_at_s": 0.02},
    "limits": {"max_sim_time_s": )" + std::to_string(max_sim_time_s) + R"(}})";
  return ParseScenario(text, "loop.json", irl::test_support::AssetsDir());
}

// Says "hello" on tick 1, hears "hi" one tick after the kind sent it, ends at end_tick.
class FakeKind : public EpisodeKind {
 public:
  explicit FakeKind(std::int64_t end_tick) : end_tick_(end_tick) {}

  void Setup(const sim::World& /*world*/, sim::SimState& /*state*/) override { ++setups; }
  CameraSchedule Cameras() const override { return {}; }
  io::AgentOutput TickAgent(const io::Observation& obs, const io::Heard& heard) override {
    ticks_seen.push_back(obs.tick);
    heard_counts.push_back(heard.speech.size());
    io::AgentOutput out;
    out.command.position = obs.joints.position;
    if (obs.tick == 1) out.speech.push_back({"", "hello", 1.0, 0.0, "say", "", ""});
    out.phase = obs.tick < 2 ? "start" : "later";
    return out;
  }
  std::string CurrentOperator() const override { return "op"; }
  KindTickResult OnTick(KindTick& t) override {
    KindTickResult r;
    if (t.state.tick == 0) r.heard_next.speech.push_back({"operator:op", "hi", 0.9, t.now_s, "", "", ""});
    if (t.state.tick == end_tick_) r.end_reason = "fake_done";
    said_count += t.said.size();
    return r;
  }
  void AfterStep(const sim::World& /*world*/, const sim::SimState& /*state*/) override { ++steps; }
  json Metrics(const LoopEnd& end) override {
    ended_by_kind = end.ended_by_kind;
    return {{"success", true}};
  }
  json EpisodeFields() const override { return {{"fake_field", 7}}; }
  void Finish(const LoopEnd& /*end*/, EpisodeOutput* out) override { out->result["fake"] = "yes"; }
  bool TimesAgentTicks() const override { return true; }

  int setups = 0;
  int steps = 0;
  std::size_t said_count = 0;
  bool ended_by_kind = false;
  std::vector<std::int64_t> ticks_seen;
  std::vector<std::size_t> heard_counts;

 private:
  std::int64_t end_tick_;
};

RunOptions Options() {
  RunOptions opt;
  opt.assets_dir = irl::test_support::AssetsDir();
  return opt;
}

TEST(EpisodeLoop, TheKindEndsTheEpisodeBeforeStepping) {
  const Scenario sc = TinyScenario(10.0);
  FakeKind kind(4);
  std::vector<std::int64_t> on_tick;
  RunOptions opt = Options();
  opt.on_tick = [&](std::int64_t tick, const std::string& timeline) {
    if (timeline.empty()) on_tick.push_back(tick);
  };
  const EpisodeOutput out = RunEpisodeLoop(sc, opt, kind);
  EXPECT_EQ(kind.setups, 1);
  EXPECT_EQ(kind.ticks_seen, (std::vector<std::int64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(on_tick, kind.ticks_seen);
  EXPECT_EQ(kind.heard_counts, (std::vector<std::size_t>{0, 1, 0, 0, 0}));
  EXPECT_EQ(kind.steps, 4);
  EXPECT_EQ(kind.said_count, 1u);
  EXPECT_TRUE(kind.ended_by_kind);
  const json& r = out.result;
  EXPECT_EQ(r["episode"]["end_reason"], "fake_done");
  EXPECT_EQ(r["episode"]["fake_field"], 7);
  EXPECT_EQ(r["metrics"]["ticks"], 5);
  EXPECT_EQ(r["metrics"]["success"], true);
  EXPECT_EQ(r["fake"], "yes");
  EXPECT_EQ(r["recording"]["ticks"], 5);
  EXPECT_FALSE(out.recording.empty());
  ASSERT_EQ(r["transcript"].size(), 2u) << r["transcript"].dump(2);
  EXPECT_EQ(r["transcript"][0]["text"], "hi");
  EXPECT_EQ(r["transcript"][1]["text"], "hello");
  EXPECT_EQ(r["transcript"][1]["speaker"], "robot");
  EXPECT_TRUE(out.timing.contains("agent_tick_p99_s"));
  EXPECT_TRUE(out.thresholds_met);
}

TEST(EpisodeLoop, TheTimeLimitEndsAnEpisodeTheKindDoesNotEnd) {
  const Scenario sc = TinyScenario(0.1);  // 5 control ticks of 20 ms
  FakeKind kind(-1);
  RunOptions opt = Options();
  opt.record = false;
  const EpisodeOutput out = RunEpisodeLoop(sc, opt, kind);
  EXPECT_EQ(out.result["episode"]["end_reason"], "time_limit");
  EXPECT_EQ(out.result["metrics"]["ticks"], 5);
  EXPECT_EQ(kind.steps, 5);
  EXPECT_FALSE(kind.ended_by_kind);
  EXPECT_TRUE(out.result["recording"].is_null());
  EXPECT_TRUE(out.recording.empty());
}

}  // namespace
}  // namespace irl::runner
