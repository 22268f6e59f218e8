// The agent's look (io::AgentOutput::look): the loop renders a camera only when the agent said
// it will read it. The first 20 s of the thesis scenario (greeting, a request, questions and a
// pointing demonstration) run twice, rendering every scheduled frame and only the frames the
// agent asks for: the agent must behave identically, every frame it saw must be the same frame
// (hash), and fewer frames must be rendered.
#include <gtest/gtest.h>

#include <string>

#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "sim/recording.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {
using nlohmann::json;

EpisodeOutput RunFirstSeconds(bool render_unread) {
  Scenario sc = ReadScenario(std::string(irl::test_support::SourceDir()) + "/scenarios/thesis/give_h1_h2.json", irl::test_support::AssetsDir());
  sc.max_sim_time_s = 20.0;
  RunOptions opt;
  opt.assets_dir = irl::test_support::AssetsDir();
  opt.record = true;
  opt.render_unread_frames = render_unread;
  return RunEpisode(sc, opt);
}

TEST(CameraLook, FramesTheAgentDoesNotReadAreNotRenderedAndNothingElseChanges) {
  const EpisodeOutput all = RunFirstSeconds(true);
  const EpisodeOutput looked = RunFirstSeconds(false);

  // The same behaviour: result.json but for the chain of wrist-frame hashes, and the memories.
  json a = all.result, b = looked.result;
  ASSERT_TRUE(a["recording"].is_object());
  EXPECT_NE(a["recording"]["wrist_hash_chain"], b["recording"]["wrist_hash_chain"]);
  a["recording"].erase("wrist_hash_chain");
  b["recording"].erase("wrist_hash_chain");
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(all.agent_state.dump(), looked.agent_state.dump());
  ASSERT_GT(a["questions"].size(), 0u) << "the first seconds should include questions";

  // The same states; each frame rendered is the frame of the full run at that tick.
  const sim::Recording ra = sim::ParseRecording(all.recording, "all.rec");
  const sim::Recording rb = sim::ParseRecording(looked.recording, "looked.rec");
  ASSERT_EQ(ra.ticks.size(), rb.ticks.size());
  int wrist_all = 0, wrist_looked = 0, scene_all = 0, scene_looked = 0;
  for (std::size_t t = 0; t < ra.ticks.size(); ++t) {
    ASSERT_EQ(ra.ticks[t].qpos, rb.ticks[t].qpos) << "tick " << t;
    wrist_all += ra.ticks[t].wrist_hash != 0;
    scene_all += ra.ticks[t].scene_hash != 0;
    if (rb.ticks[t].wrist_hash != 0) {
      ++wrist_looked;
      EXPECT_EQ(rb.ticks[t].wrist_hash, ra.ticks[t].wrist_hash) << "tick " << t;
    }
    if (rb.ticks[t].scene_hash != 0) {
      ++scene_looked;
      EXPECT_EQ(rb.ticks[t].scene_hash, ra.ticks[t].scene_hash) << "tick " << t;
    }
  }
  EXPECT_GT(wrist_looked, 0);
  EXPECT_LT(wrist_looked, wrist_all);
  EXPECT_LE(scene_looked, scene_all);
  std::printf("wrist frames rendered %d of %d, scene frames %d of %d\n", wrist_looked, wrist_all, scene_looked,
              scene_all);
}

}  // namespace
}  // namespace irl::runner
