// Protocol files (runner/protocol.h): every bad fixture of tests/data/protocols/ is rejected
// with the file and the key path named (in the library and through `irlbench protocol`, exit 2,
// nothing written); the shipped protocols of scenarios/protocols/ read; and the CI protocol
// (scenarios/protocols/ci_short.json: socket wrench by the handle, head prohibited, 1
// demonstration, 9 poses) reaches at least 8/9 grasps in the authorised area with no
// prohibited contact, the same result in process and through the binary (determinism).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/input_error.h"
#include "runner/protocol.h"
#include "tests/runner/irlbench_process.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using test_support::Irlbench;
using test_support::Slurp;

const std::string kData = IRL_TEST_DATA_DIR "/protocols/";
const std::string kAssets = IRL_ASSETS_DIR;

struct BadCase {
  const char* file;
  const char* key;   // the key path the message must name ("" = the root)
  const char* what;  // a phrase of the message
};

const BadCase kBad[] = {
    {"bad_kind.json", "kind", "expected \"protocol\""},
    {"bad_schema_version.json", "schema_version", "unsupported schema_version 2"},
    {"bad_unknown_key.json", "evaluation_pose", "evaluation_poses"},
    {"bad_unknown_model.json", "objects[0].model", "socket_wrench"},
    {"bad_unknown_part.json", "objects[0].authorised[0]", "unknown part `grip`"},
    {"bad_authorised_and_prohibited.json", "objects[0].prohibited", "both authorised and prohibited"},
    {"bad_pose_range.json", "demonstration_poses[0].x", "0.2"},
    {"bad_too_few_demonstration_poses.json", "demonstration_poses", "needs 3"},
    {"bad_thesis_variant.json", "objects[0].thesis[0].variant", "unknown variant `weighted`"},
    {"bad_thesis_demos.json", "objects[0].thesis[0].demos", "not in the protocol's"},
    {"bad_thesis_rate.json", "objects[0].thesis[0].rate", "81"},
    {"bad_duplicate_variant.json", "variants[1].name", "defined twice"},
    {"bad_no_cells.json", "", "at least one entry"},
    {"bad_clutter_members.json", "clutter[0].members", "2"},
    {"bad_expect_metric.json", "expect.grasp_rate", "unknown metric"},
    {"bad_evaluation_grid.json", "evaluation_poses.positions_m[1]", "0.3"},
    {"bad_training_tuples.json", "training.tuples", "0"},
    {"bad_truncated.json", "line", ""},
};

TEST(ProtocolReader, BadFixturesNameFileAndKey) {
  for (const BadCase& c : kBad) {
    SCOPED_TRACE(c.file);
    const std::string path = kData + c.file;
    try {
      ReadProtocol(path, kAssets);
      ADD_FAILURE() << "accepted " << c.file;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(e.file(), path);
      if (std::string(c.key) == "line") {
        EXPECT_EQ(e.key().rfind("line ", 0), 0u) << msg;
      } else {
        EXPECT_EQ(e.key(), c.key) << msg;
      }
      EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
    }
  }
}

TEST(ProtocolReader, GoodMinimalDefaults) {
  const Protocol p = ReadProtocol(kData + "good_minimal.json", kAssets);
  EXPECT_EQ(p.name, "fixture");
  ASSERT_EQ(p.variants.size(), 1u);
  EXPECT_EQ(p.variants[0].name, "default");
  EXPECT_TRUE(p.variants[0].prohibited_areas);
  EXPECT_TRUE(p.variants[0].weighted_loss);
  EXPECT_EQ(p.training.tuples, 1600);
  ASSERT_EQ(p.evaluation_poses.size(), 36u);  // 9 positions x 4 yaws
  EXPECT_EQ(p.evaluation_poses[1].yaw_deg, 90.0);
  ASSERT_EQ(p.objects.size(), 1u);
  EXPECT_EQ(p.objects[0].thesis.at(0).variant, "default");
}

TEST(ProtocolReader, ShippedProtocolsRead) {
  const fs::path dir = fs::path(IRL_SOURCE_DIR) / "scenarios" / "protocols";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const Protocol p = ReadProtocol(e.path().string(), kAssets);
    EXPECT_FALSE(p.table.empty());
    ++n;
  }
  EXPECT_GE(n, 6);  // ci_short + tables 4.2 .. 4.6
  const Protocol t42 = ReadProtocol((dir / "table_4_2.json").string(), kAssets);
  EXPECT_EQ(t42.objects.size(), 7u);
  EXPECT_EQ(t42.demos, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(t42.evaluation_poses.size(), 36u);
}

fs::path Scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("irlbench_protocol_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

TEST(ProtocolCli, BadInputExitsTwoAndWritesNothing) {
  for (const char* f : {"bad_unknown_part.json", "bad_kind.json", "bad_truncated.json"}) {
    SCOPED_TRACE(f);
    const fs::path out = Scratch("bad");
    const auto r = Irlbench("protocol " + kData + f + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(kData + f), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

// The CI protocol: >= 8/9 and no prohibited contact, and the binary's result.json equals the
// in-process one (determinism). Fails if the learned grasps regress.
TEST(ProtocolCiShort, ReachesEightOfNineDeterministically) {
  const std::string file = std::string(IRL_SOURCE_DIR) + "/scenarios/protocols/ci_short.json";
  const Protocol p = ReadProtocol(file, kAssets);
  ProtocolRunOptions opt;
  opt.assets_dir = kAssets;
  const ProtocolOutput po = RunProtocol(p, opt);
  const nlohmann::json& m = po.result["metrics"];
  ASSERT_EQ(m["cells"].size(), 1u);
  const nlohmann::json& cell = m["cells"][0];
  EXPECT_EQ(cell["labels"]["object"], "socket_wrench");
  EXPECT_EQ(cell["labels"]["demos"], 1);
  EXPECT_EQ(cell["n"], 9);
  EXPECT_GE(cell["grasps_in_authorised"].get<int>(), 8) << cell.dump(2);
  EXPECT_EQ(cell["prohibited_contacts"].get<int>(), 0) << cell.dump(2);
  EXPECT_EQ(cell["gestures_detected"], cell["gestures_shown"]);
  EXPECT_TRUE(po.thresholds_met);
  EXPECT_EQ(po.result["kind"], "protocol");
  EXPECT_EQ(po.result["tables"][0]["rows"][0]["thesis"], "81% (29/36)");
  EXPECT_FALSE(po.result.dump().find("training_s") != std::string::npos);  // wall time only in timing.json
  EXPECT_TRUE(po.timing["cells"][0]["training_s"].is_number());

  const fs::path out = Scratch("ci");
  const auto r = Irlbench("protocol " + file + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json again = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(again, po.result);
  EXPECT_TRUE(fs::exists(out / "timing.json"));
  const std::string html = Slurp(out / "report.html");
  EXPECT_NE(html.find("id=\"thesis-table-4-2--subset-\""), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace irl::runner
