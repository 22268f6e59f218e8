// Protocol files (runner/protocols/protocol.h): every bad fixture of tests/data/protocols/ is rejected
// with the file and the key path named (in the library and through `irlbench protocol`, exit 2,
// nothing written); the shipped protocols of scenarios/protocols/ read; and the CI protocol
// (scenarios/protocols/ci_short.json: socket wrench by the handle, head prohibited, 1
// demonstration, 9 poses) reaches at least 8/9 grasps in the authorised area with no
// prohibited contact, the same result in process and through the binary (determinism).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/input/input_error.h"
#include "runner/protocols/protocol.h"
#include "tests/runner/irlbench_process.h"
#include "tests/runner/recorded_hashes.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using test_support::Irlbench;
using test_support::Slurp;

const std::string kData = irl::test_support::TestDataDir() + "/protocols/";
const std::string kAssets = irl::test_support::AssetsDir();

struct BadCase {
  const char* file;
  const char* key;   // the key path the message must name ("" = the root)
  const char* what;  // a phrase of the message
};

const BadCase kBad[] = {
    {"bad_kind.json", "kind", "expected \"protocol\""},
    {"bad_bin_picking_reward.json", "bin_picking.rewards[0]", "expected one of `dispersion`, `image_change`"},
    {"bad_bin_picking_future_term.json", "bin_picking.future_term", "expected one of `changed`, `always`"},
    {"bad_bin_picking_test_learns.json", "bin_picking.test_learns", "a boolean"},
    {"bad_bin_picking_with_objects.json", "objects", "not a key of a bin-picking protocol"},
    {"bad_bin_picking_model.json", "bin_picking.model", "no file"},
    {"bad_bin_picking_expect.json", "expect.bin.dispersion.completion", "completion_rate"},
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
    {"bad_training_tuples_per_demonstration.json", "training.tuples_per_demonstration", "0"},
    {"bad_training_old_tuples.json", "training.tuples", "\"tuples_per_demonstration\""},
    {"bad_training_seeds.json", "training.seeds", "0"},
    {"bad_training_labels.json", "training.labels", "did you mean `band`"},
    {"bad_grasp_rule.json", "grasp_rule", "did you mean `gripper`"},
    {"bad_truncated.json", "line", ""},
    {"bad_trust_method.json", "trust.methods[0]", "unknown trust method `trustnett`"},
    {"bad_trust_subset_kind.json", "trust.subsets[0].kind", "unknown subset kind `occlude`"},
    {"bad_trust_noise_range.json", "trust.subsets[0].depth_noise.edge_dropout", "1.5"},
    {"bad_trust_occluders_missing.json", "trust.subsets[0].occluders", "missing required key"},
    {"bad_trust_occluder_model.json", "trust.subsets[0].occluders[0]", "unknown object model `hammer`"},
    {"bad_trust_similar_without_evaluate.json", "trust.subsets[1].kind", "needs an object with \"evaluate\""},
    {"bad_trust_noise_on_pose.json", "trust.subsets[0].depth_noise", "only a subset of kind"},
    {"bad_trust_duplicate_subset.json", "trust.subsets[1].name", "defined twice"},
    {"bad_trust_tau_thresh.json", "trust.tau_thresh", "2"},
    {"bad_trust_thesis_method.json", "trust.thesis[0].method", "not among trust.methods"},
    {"bad_trust_expect_method.json", "expect.trust.mc_dropout.auroc", "not among trust.methods"},
    {"bad_trust_expect_key.json", "expect.trust.trustnet.aurok", "did you mean `auroc`"},
    {"bad_trust_expect_subset.json", "expect.trust.trustnet.auroc_by_subset.noise", "no subset `noise`"},
    {"bad_trust_expect_without_trust.json", "expect.trust.trustnet.auroc", "needs a \"trust\" section"},
    {"bad_trust_unknown_key.json", "trust.mc_pases", "mc_passes"},
    {"bad_trust_practice_without_method.json", "trust.practice", "list it in trust.methods"},
    {"bad_trust_practice_prior.json", "trust.practice.prior", "0"},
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
  EXPECT_EQ(p.training.tuples_per_demonstration, 800);
  EXPECT_FALSE(p.training.learning_rate.has_value());
  EXPECT_EQ(p.training.labels, TrainingLabels::kPartRegion);
  EXPECT_EQ(p.grasp_rule, agent::learning::GraspRule::kGripperAware);
  ASSERT_EQ(p.evaluation_poses.size(), 36u);  // 9 positions x 4 yaws
  EXPECT_EQ(p.evaluation_poses[1].yaw_deg, 90.0);
  ASSERT_EQ(p.objects.size(), 1u);
  EXPECT_EQ(p.objects[0].thesis.at(0).variant, "default");
}

TEST(ProtocolReader, GraspRuleByName) {
  std::ifstream in(kData + "good_minimal.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["grasp_rule"] = "thesis_argmax_pca";
  EXPECT_EQ(ParseProtocol(j.dump(), "rule.json", kAssets).grasp_rule, agent::learning::GraspRule::kThesisArgmaxPca);
  j["grasp_rule"] = "gripper";
  EXPECT_EQ(ParseProtocol(j.dump(), "rule.json", kAssets).grasp_rule, agent::learning::GraspRule::kGripperAware);
}

TEST(ProtocolReader, TrustSectionKeysAndDefaults) {
  const Protocol p = ReadProtocol(kData + "good_trust.json", kAssets);
  ASSERT_TRUE(p.trust.has_value());
  const ProtocolTrust& t = *p.trust;
  EXPECT_EQ(agent::learning::TrustMethodNames(t.methods), (std::vector<std::string>{"map_value", "trustnet", "ensemble"}));
  EXPECT_EQ(t.calibration_views, 50);
  EXPECT_EQ(t.trustnet_epochs, 3);
  EXPECT_EQ(t.mc_passes, 4);
  EXPECT_EQ(t.ensemble_members, 3);
  EXPECT_DOUBLE_EQ(t.tau_thresh, 0.4);
  EXPECT_DOUBLE_EQ(t.beta, 0.2);
  EXPECT_EQ(t.bins, 5);
  ASSERT_EQ(t.subsets.size(), 4u);
  EXPECT_EQ(t.subsets[0].kind, TrustSubset::Kind::kPose);
  EXPECT_EQ(t.subsets[0].poses.size(), 36u);  // the protocol's evaluation poses by default
  EXPECT_EQ(t.subsets[1].kind, TrustSubset::Kind::kSimilar);
  EXPECT_EQ(t.subsets[1].poses.size(), 2u);   // its own grid: 1 position x 2 yaws
  EXPECT_EQ(t.subsets[2].kind, TrustSubset::Kind::kOcclusion);
  EXPECT_EQ(t.subsets[2].occluders, (std::vector<std::string>{"screw", "cup"}));
  EXPECT_DOUBLE_EQ(t.subsets[2].gap_m, 0.001);
  EXPECT_EQ(t.subsets[3].kind, TrustSubset::Kind::kDepthNoise);
  EXPECT_DOUBLE_EQ(t.subsets[3].depth_noise.edge_dropout, 0.2);
  EXPECT_DOUBLE_EQ(t.subsets[3].depth_noise.speckle, 0.01);
  EXPECT_DOUBLE_EQ(t.subsets[3].depth_noise.sigma_m, 0.001);
  ASSERT_EQ(t.thesis.size(), 1u);
  EXPECT_EQ(t.thesis[0].method, agent::learning::TrustMethod::kTrustNet);
  EXPECT_DOUBLE_EQ(t.thesis[0].auroc.value(), 0.8);
  EXPECT_FALSE(t.thesis[0].gs_at_15_fpr.has_value());
  // expect: headline and trust paths, in file order.
  ASSERT_EQ(p.expect.size(), 4u);
  EXPECT_EQ(p.expect[0].metric, "grasp_attempts");
  EXPECT_EQ(p.expect[1].metric, "trust.trustnet.auroc");
  EXPECT_DOUBLE_EQ(p.expect[1].min.value(), 0.5);
  EXPECT_EQ(p.expect[2].metric, "trust.ensemble.at_threshold.npv");
  EXPECT_EQ(p.expect[3].metric, "trust.map_value.auroc_by_subset.occ");
  EXPECT_DOUBLE_EQ(p.expect[3].max.value(), 1.0);

  // ci_trust lists every method, the practice variant with 2 grasps; without "methods": every
  // method but trustnet_practice (good_trust_defaults.json).
  const Protocol ci = ReadProtocol(std::string(irl::test_support::SourceDir()) + "/scenarios/protocols/ci_trust.json", kAssets);
  EXPECT_EQ(ci.trust->methods, agent::learning::AllTrustMethods());
  EXPECT_EQ(ci.trust->practice_grasps, 2);
  const Protocol d = ReadProtocol(kData + "good_trust_defaults.json", kAssets);
  std::vector<agent::learning::TrustMethod> six = agent::learning::AllTrustMethods();
  six.pop_back();
  ASSERT_EQ(six.size(), 6u);
  EXPECT_EQ(d.trust->methods, six);
  EXPECT_EQ(d.trust->practice_grasps, 8);
  EXPECT_DOUBLE_EQ(d.trust->practice_prior, 1.0);
  const Protocol full = ReadProtocol(std::string(irl::test_support::SourceDir()) + "/scenarios/protocols/trust_methods.json", kAssets);
  EXPECT_EQ(full.trust->subsets.size(), 4u);
  EXPECT_EQ(full.trust->subsets[0].poses.size(), 36u);
}

TEST(ProtocolReader, ShippedProtocolsRead) {
  const fs::path dir = fs::path(irl::test_support::SourceDir()) / "scenarios" / "protocols";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const Protocol p = ReadProtocol(e.path().string(), kAssets);
    EXPECT_FALSE(p.table.empty());
    ++n;
  }
  EXPECT_GE(n, 8);  // ci_short + tables 4.2 .. 4.6 + ci_trust + trust_methods
  const Protocol t42 = ReadProtocol((dir / "table_4_2.json").string(), kAssets);
  EXPECT_EQ(t42.objects.size(), 7u);
  EXPECT_EQ(t42.demos, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(t42.evaluation_poses.size(), 36u);
}

TEST(ProtocolReader, BinPickingProtocolsHaveARewardBySeedCell) {
  const fs::path dir = fs::path(irl::test_support::SourceDir()) / "scenarios" / "protocols";
  const Protocol full = ReadProtocol((dir / "bin_picking.json").string(), kAssets);
  ASSERT_TRUE(full.bin_picking);
  EXPECT_EQ(full.bin_picking->train_moves, 2000);
  EXPECT_EQ(full.bin_picking->test_heaps, 30);
  const std::vector<ProtocolCellSpec> cells = ProtocolCells(full);
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[4].labels, (nlohmann::json{{"reward", "image_change"}, {"seed", 1}}));
  const Protocol ci = ReadProtocol((dir / "bin_picking_ci.json").string(), kAssets);
  ASSERT_TRUE(ci.bin_picking);
  EXPECT_EQ(ci.bin_picking->parts, 3);
  EXPECT_EQ(ProtocolCells(ci).size(), 1u);
  // The CI protocol tests the shipped small model, without training it further.
  EXPECT_EQ(ci.bin_picking->model, "agent/bin_q_small.pt");
  EXPECT_EQ(ci.bin_picking->train_moves, 0);
  ASSERT_EQ(ci.expect.size(), 2u);
  EXPECT_EQ(ci.expect[0].metric, "bin.dispersion.completion_rate");
}

fs::path Scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("irlbench_protocol_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

TEST(ProtocolCli, BadInputExitsTwoAndWritesNothing) {
  for (const char* f : {"bad_unknown_part.json", "bad_kind.json", "bad_truncated.json", "bad_trust_subset_kind.json",
                        "bad_trust_expect_key.json"}) {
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
// Through the binary, once: the in-process path gives the same bytes (scale_out_test.cc), and
// the recorded hash shows the result is the one every run and machine gives.
TEST(ProtocolCiShort, ReachesEightOfNineDeterministically) {
  const std::string file = std::string(irl::test_support::SourceDir()) + "/scenarios/protocols/ci_short.json";
  const fs::path out = Scratch("ci");
  const auto r = Irlbench("protocol " + file + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // 0: every threshold met
  const std::string bytes = Slurp(out / "result.json");
  const nlohmann::json result = nlohmann::json::parse(bytes);
  const nlohmann::json timing = nlohmann::json::parse(Slurp(out / "timing.json"));
  const nlohmann::json& m = result["metrics"];
  ASSERT_EQ(m["cells"].size(), 1u);
  const nlohmann::json& cell = m["cells"][0];
  EXPECT_EQ(cell["labels"]["object"], "socket_wrench");
  EXPECT_EQ(cell["labels"]["demos"], 1);
  EXPECT_EQ(cell["n"], 9);
  EXPECT_GE(cell["grasps_in_authorised"].get<int>(), 8) << cell.dump(2);
  EXPECT_EQ(cell["prohibited_contacts"].get<int>(), 0) << cell.dump(2);
  EXPECT_EQ(cell["gestures_detected"], cell["gestures_shown"]);
  EXPECT_EQ(result["kind"], "protocol");
  EXPECT_EQ(result["tables"][0]["rows"][0]["thesis"], "81% (29/36)");
  EXPECT_EQ(bytes.find("training_s"), std::string::npos);  // wall time only in timing.json
  EXPECT_TRUE(timing["cells"][0]["training_s"].is_number());
  test_support::ExpectRecordedHash("ci_short.result", bytes);
  const std::string html = Slurp(out / "report.html");
  EXPECT_NE(html.find("id=\"thesis-table-4-2--subset-\""), std::string::npos);
  // The report pictures one success and, when the cell failed, its first failure; result.json
  // holds no picture.
  EXPECT_NE(html.find("<figure class=\"decision success\" style=\"margin: 4px 0\"><img src=\"data:image/png;base64,"),
            std::string::npos);
  const bool failed = cell["grasps_in_authorised"].get<int>() < cell["n"].get<int>();
  EXPECT_EQ(html.find("<figure class=\"decision failure\" style=\"margin: 4px 0\"><img src=\"data:image/png;base64,") !=
                std::string::npos,
            failed);
  EXPECT_EQ(bytes.find("data:image"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace irl::runner
