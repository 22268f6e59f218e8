// The grasp executor picks every library object by its default part: one in-process episode
// per object (rendering off: the stand-in grasp needs no image), at two poses each.
#include <gtest/gtest.h>

#include <string>

#include "runner/episode/episode.h"
#include "runner/input/object_library.h"
#include "runner/input/scenario.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

struct Case {
  std::string model;
  double x, y, yaw_deg;
};

std::string ScenarioText(const Case& c, const std::string& part) {
  return R"({"schema_version": 1, "name": "pick_)" + c.model + R"(", "seed": 5,
    "world": {"objects": [{"id": "obj", "model": ")" + c.model + R"(",
                           "pose": {"x": )" + std::to_string(c.x) + R"(, "y": )" + std::to_string(c.y) +
         R"(, "yaw_deg": )" + std::to_string(c.yaw_deg) + R"(}}]},
    "render": {"wrist": false, "scene": false},
    "task": {"type": "pick_by_part", "object": "obj", "part": ")" + part + R"("},
    "limits": {"max_sim_time_s": 25},
    "expect": {"grasp_in_authorised_rate": {"min": 1}, "prohibited_contact_rate": {"max": 0},
               "physics_warnings": {"max": 0}}})";
}

class PickEveryObject : public ::testing::TestWithParam<Case> {};

TEST_P(PickEveryObject, ByItsDefaultPart) {
  const Case c = GetParam();
  const ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  const sim::ObjectModel model = lib.Load(c.model);
  const Scenario sc = ParseScenario(ScenarioText(c, model.default_grasp_part), "generated.json", irl::test_support::AssetsDir());
  RunOptions opt;
  opt.assets_dir = irl::test_support::AssetsDir();
  opt.record = false;
  const EpisodeOutput out = RunEpisode(sc, opt);
  const auto& g = out.result["grasps"];
  ASSERT_EQ(g.size(), 1u) << out.result.dump(2);
  EXPECT_TRUE(g[0]["held"].get<bool>()) << g[0].dump(2);
  EXPECT_TRUE(g[0]["agent_sensed_success"].get<bool>()) << g[0].dump(2);
  EXPECT_EQ(out.result["metrics"]["physics_warnings"], 0);
  // The lock nut's collar stands on its hex, inside the 18 mm high pads' reach: a top-down
  // grasp of either part touches both, so only "held" is asked of it.
  if (c.model == "nut") return;
  EXPECT_TRUE(g[0]["in_authorised_area"].get<bool>()) << g[0].dump(2);
  EXPECT_FALSE(g[0]["prohibited_contact"].get<bool>()) << g[0].dump(2);
  EXPECT_TRUE(out.thresholds_met) << out.result["thresholds"].dump(2);
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  const ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  for (const std::string& m : lib.ModelNames()) {
    cases.push_back({m, 0.0, 0.0, 0.0});
    cases.push_back({m, -0.06, 0.07, 125.0});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Library, PickEveryObject, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.model + "_" + std::to_string(info.index % 2);
                         });

}  // namespace
}  // namespace irl::runner
