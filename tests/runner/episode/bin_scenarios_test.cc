// The bin scenarios end to end (scenarios/bin/clear_bin_request.json): a person asks the robot
// to clear the bin; the robot runs its prior bin skill with the shipped model, asks nothing,
// explains why and how while it works, and leaves no part in the bin (graded from ground truth).
#include <gtest/gtest.h>

#include <string>

#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {
using nlohmann::json;

TEST(BinScenarios, ClearTheBinIsDoneWithTheBinSkillAndExplained) {
  const Scenario sc = ReadScenario(std::string(irl::test_support::SourceDir()) + "/scenarios/bin/clear_bin_request.json",
                                   irl::test_support::AssetsDir());
  ASSERT_TRUE(sc.heap);
  EXPECT_EQ(sc.heap->models.size(), 3u);
  RunOptions opt;
  opt.assets_dir = irl::test_support::AssetsDir();
  opt.record = false;
  const EpisodeOutput out = RunEpisode(sc, opt);
  const json& r = out.result;
  EXPECT_EQ(r["metrics"]["bin_parts_left"], 0);
  EXPECT_EQ(r["metrics"]["questions_asked"], 0);
  ASSERT_EQ(r["requests"].size(), 1u);
  EXPECT_TRUE(r["requests"][0]["achieved"].get<bool>()) << r["requests"][0].dump();
  // The skill sits in procedural memory as a prior tree.
  bool has_binpick = false;
  for (const json& s : r["skills"]) has_binpick = has_binpick || s.dump().find("binpick(?loc)") != std::string::npos;
  EXPECT_TRUE(has_binpick) << r["skills"].dump();
  // "why" and "how" were answered from the running skill.
  std::string said;
  for (const json& t : r["transcript"]) {
    if (t.contains("speaker") && t["speaker"] == "robot") said += t["text"].get<std::string>() + "\n";
  }
  EXPECT_NE(said.find("because Alice asked me to clear the bin"), std::string::npos) << said;
  EXPECT_NE(said.find("To clear the bin I look at the bin from above"), std::string::npos) << said;
  EXPECT_TRUE(out.thresholds_met);
}

}  // namespace
}  // namespace irl::runner
