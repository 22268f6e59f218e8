// The trust-methods protocol (runner/protocols/protocol_trust.h) on scenarios/protocols/ci_trust.json with
// 2 decisions per subset: every method's tau of every decision is in [0, 1]; metrics.trust per
// method is exactly reports::TrustMetricsJson of the per-decision list (plus auroc_by_subset);
// the binary writes the same result.json bytes as the in-process run (determinism), its report
// has the trust plots and its stdout the table-A.2-style table.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/trust_metrics.h"
#include "runner/protocols/protocol.h"
#include "tests/runner/irlbench_process.h"
#include "tests/runner/recorded_hashes.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::Irlbench;
using test_support::Slurp;

const std::string kAssets = irl::test_support::AssetsDir();
const std::string kCiTrust = std::string(irl::test_support::SourceDir()) + "/scenarios/protocols/ci_trust.json";

TEST(ProtocolTrust, CiTrustScoresEveryDecisionWithEveryMethodDeterministically) {
  // Through the binary, once: the in-process path gives the same bytes (scale_out_test.cc), and
  // the recorded hash shows the result is the one every run and machine gives.
  const Protocol p = ReadProtocol(kCiTrust, kAssets);
  const fs::path out = fs::temp_directory_path() / ("irlbench_protocol_trust_" + std::to_string(getpid()));
  fs::remove_all(out);
  const auto r = Irlbench("protocol " + kCiTrust + " --out " + out.string() + " --max-evaluations 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // 0: every threshold met
  const std::string bytes = Slurp(out / "result.json");
  struct {
    json result, timing;
  } po{json::parse(bytes), json::parse(Slurp(out / "timing.json"))};
  test_support::ExpectRecordedHash("ci_trust.result", bytes);
  const json& tp = po.result.at("trust_protocol");
  const json& decisions = tp.at("decisions");
  const std::vector<std::string> methods = agent::learning::TrustMethodNames(p.trust->methods);
  ASSERT_EQ(methods, agent::learning::TrustMethodNames());
  ASSERT_EQ(decisions.size(), 8u);  // 2 poses x 4 subsets, one cell

  // The practice variant: 2 grasps on a clean table labelled by the gripper's check, an increasing
  // Platt map, so trustnet_practice ranks every pair of decisions as trustnet does.
  const json& practice = po.result.at("metrics").at("cells").at(0).at("practice");
  EXPECT_EQ(practice.at("grasps"), 2);
  EXPECT_EQ(practice.at("decisions").size(), 2u);
  EXPECT_GT(practice.at("platt").at("a").get<double>(), 0.0);
  for (const json& a : decisions)
    for (const json& b : decisions) {
      const double tn = a["score"]["trustnet"].get<double>() - b["score"]["trustnet"].get<double>();
      const double tp = a["score"]["trustnet_practice"].get<double>() - b["score"]["trustnet_practice"].get<double>();
      EXPECT_EQ(tn > 0, tp > 0);
      EXPECT_EQ(tn < 0, tp < 0);
    }
  EXPECT_GT(po.timing.at("trust").at("trustnet_practice_s_max").get<double>(), 0.0);

  std::set<std::string> subsets;
  int occluded = 0;
  for (const json& d : decisions) {
    EXPECT_EQ(d.at("cell"), 0);
    EXPECT_TRUE(d.at("wrong").is_boolean());
    EXPECT_EQ(d.at("failure_kind").is_null(), !d.at("wrong").get<bool>()) << d.dump();
    subsets.insert(d.at("subset").get<std::string>());
    occluded += d.at("occluder").is_string();
    for (const std::string& m : methods) {
      const double tau = d.at("tau").at(m).get<double>();
      EXPECT_TRUE(tau >= 0.0 && tau <= 1.0) << m << " " << d.dump();
    }
    EXPECT_EQ(d.at("model"), d.at("subset") == "similar" ? "small_wrench" : "socket_wrench");
  }
  EXPECT_EQ(subsets, (std::set<std::string>{"pose", "similar", "occlusion", "depth_noise"}));
  EXPECT_EQ(occluded, 2) << "the screw fits beside the wrench at both occlusion poses";

  // metrics.trust.<method> = `irlbench metrics` of the listed decisions, + auroc_by_subset.
  const json& trust = po.result.at("metrics").at("trust");
  reports::TrustMetricsOptions mo;
  mo.threshold = p.trust->tau_thresh;
  mo.beta = p.trust->beta;
  mo.bins = p.trust->bins;
  for (const std::string& m : methods) {
    SCOPED_TRACE(m);
    std::vector<reports::TrustDecision> td;
    // Ranked on the unrounded score, calibrated on tau.
    for (const json& d : decisions)
      td.push_back({d["tau"][m].get<double>(), d["wrong"].get<bool>(), d["score"][m].get<double>()});
    json got = trust.at(m);
    const json by_subset = got.at("auroc_by_subset");
    const json by_cell = got.at("auroc_by_cell");
    const json ci = got.at("auroc_ci");
    for (const char* k : {"auroc_by_subset", "auroc_by_subset_ci", "auroc_by_cell", "auroc_cell_mean", "auroc_ci"})
      got.erase(k);
    const reports::TrustMetrics all = reports::ComputeTrustMetrics(td, mo);
    EXPECT_EQ(got, reports::TrustMetricsJson(all));
    for (const std::string& s : subsets) {
      std::vector<reports::TrustDecision> sub;
      for (const json& d : decisions)
        if (d["subset"] == s) sub.push_back({d["tau"][m].get<double>(), d["wrong"].get<bool>(), d["score"][m].get<double>()});
      const auto a = reports::Auroc(reports::FullRocCurve(sub));
      EXPECT_EQ(by_subset.at(s), a ? json(*a) : json(nullptr)) << s;
    }
    // One cell: its AUROC is the pooled one; an interval (when defined) holds the point.
    ASSERT_EQ(by_cell.size(), 1u);
    EXPECT_EQ(by_cell[0].at("n"), decisions.size());
    EXPECT_EQ(by_cell[0].at("auroc"), all.auroc ? json(*all.auroc) : json(nullptr));
    if (all.auroc) {
      ASSERT_TRUE(ci.is_array());
      EXPECT_LE(ci[0].get<double>(), *all.auroc);
      EXPECT_GE(ci[1].get<double>(), *all.auroc);
    } else {
      EXPECT_TRUE(ci.is_null());
    }
  }
  // The cell counts every executed decision; the table has every method, the thesis under trustnet.
  const json& cell = po.result["metrics"]["cells"].at(0);
  EXPECT_EQ(cell.at("n"), 8);
  EXPECT_EQ(cell.at("attempts").size(), 8u);
  EXPECT_EQ(po.result["metrics"]["grasp_attempts"], 8);
  ASSERT_EQ(tp.at("table").size(), methods.size());
  EXPECT_EQ(tp["table"][1]["method"], "trustnet");
  EXPECT_EQ(tp["table"][1]["thesis"][0]["auroc"], 0.8);
  bool saw_trust_bound = false;
  for (const json& t : po.result["thresholds"]) saw_trust_bound |= t["metric"] == "trust.map_value.at_threshold.acc";
  EXPECT_TRUE(saw_trust_bound);
  // Wall times only in timing.json.
  const json& tt = po.timing.at("trust");
  for (const std::string& m : methods) EXPECT_GE(tt.at("extra_inference_ms_per_decision").at(m).get<double>(), 0.0);
  EXPECT_GT(tt.at("trustnet_training_s_max").get<double>(), 0.0);
  EXPECT_EQ(bytes.find("_ms"), std::string::npos);
  EXPECT_EQ(bytes.find("training_s"), std::string::npos);

  // The report's trust plots, the printed table.
  const std::string html = Slurp(out / "report.html");
  for (const char* id : {"id=\"trust-table\"", "id=\"trust-subsets\"", "id=\"plot-sfpr\"",
                         "id=\"plot-tau-trustnet\"", "id=\"plot-reliability-ensemble\"", "id=\"trust-decisions\""}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }
  // The cell's pictures: the gripper frame of every wrong decision with its I, L, G beside it,
  // and of the first good decision of each subset, named by their subset and captioned with their
  // label and taus; none in result.json.
  int wrong = 0;
  std::set<std::string> subsets_with_good;
  for (const json& d : decisions) {
    wrong += d.at("wrong").get<bool>();
    if (!d.at("wrong").get<bool>()) subsets_with_good.insert(d.at("subset").get<std::string>());
  }
  const auto count = [&](const std::string& what) {
    int n = 0;
    for (std::size_t at = html.find(what); at != std::string::npos; at = html.find(what, at + 1)) ++n;
    return n;
  };
  // A gripper-frame caption is the image's alt text and its figcaption: twice per picture.
  EXPECT_EQ(count("mm), wrong"), 2 * wrong);
  EXPECT_EQ(count("mm), good: subset "), 2 * static_cast<int>(subsets_with_good.size()));
  EXPECT_EQ(count("<figcaption>I, L, G of the same decision (subset "), wrong);
  EXPECT_NE(html.find("Each gripper-frame picture"), std::string::npos);
  EXPECT_NE(html.find("id=\"plot-tau-shared-trustnet\""), std::string::npos);
  EXPECT_EQ(bytes.find("data:image"), std::string::npos);
  // A ROC needs both a wrong and a good decision among the 8.
  EXPECT_EQ(html.find("id=\"plot-roc\"") != std::string::npos, wrong > 0 && wrong < 8) << wrong << " wrong";
  EXPECT_NE(r.output.find("trust methods (8 decisions"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("thesis: TrustNet, Cornell"), std::string::npos) << r.output;
  fs::remove_all(out);
}

}  // namespace
}  // namespace irl::runner
