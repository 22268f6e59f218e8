// The trust-methods protocol (runner/protocols/protocol_trust.h) on scenarios/protocols/ci_trust.json with
// 2 decisions per subset: every method's tau of every decision is in [0, 1]; metrics.trust per
// method is exactly reports::TrustMetricsJson of the per-decision list (plus auroc_by_subset);
// the binary writes the same result.json bytes as the in-process run (determinism), its report
// has the trust plots and its stdout the table-A.2-style table. Also the testbench's depth sensor
// model (runner/protocols/protocol_depth_noise.h) on a synthetic frame.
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
#include "runner/protocols/protocol_depth_noise.h"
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
  const std::vector<std::string>& methods = p.trust->methods;
  ASSERT_EQ(methods, TrustMethodNames());
  ASSERT_EQ(decisions.size(), 8u);  // 2 poses x 4 subsets, one cell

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
    for (const json& d : decisions) td.push_back({d["tau"][m].get<double>(), d["wrong"].get<bool>()});
    json got = trust.at(m);
    const json by_subset = got.at("auroc_by_subset");
    got.erase("auroc_by_subset");
    EXPECT_EQ(got, reports::TrustMetricsJson(reports::ComputeTrustMetrics(td, mo)));
    for (const std::string& s : subsets) {
      std::vector<reports::TrustDecision> sub;
      for (const json& d : decisions)
        if (d["subset"] == s) sub.push_back({d["tau"][m].get<double>(), d["wrong"].get<bool>()});
      const auto a = reports::Auroc(reports::FullRocCurve(sub));
      EXPECT_EQ(by_subset.at(s), a ? json(*a) : json(nullptr)) << s;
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
  for (const char* id : {"id=\"trust-table\"", "id=\"trust-subsets\"", "id=\"plot-sfpr\"", "id=\"plot-roc\"",
                         "id=\"plot-tau-trustnet\"", "id=\"plot-reliability-ensemble\"", "id=\"trust-decisions\""}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }
  EXPECT_NE(r.output.find("trust methods (8 decisions"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("thesis: TrustNet, Cornell"), std::string::npos) << r.output;
  fs::remove_all(out);
}

// A 6 x 4 frame: a 2 x 2 object (0.5 m) on a table (0.55 m), one pixel without return.
io::RgbdFrame SyntheticFrame() {
  io::RgbdFrame f;
  f.camera = "wrist";
  f.intrinsics.width = 6;
  f.intrinsics.height = 4;
  f.rgb.assign(3 * 24, 128);
  f.depth.assign(24, 0.55f);
  for (int v = 1; v <= 2; ++v)
    for (int u = 2; u <= 3; ++u) f.depth[v * 6 + u] = 0.5f;
  f.depth[23] = 0.0f;
  return f;
}

TEST(DepthNoise, NoNoiseIsIdentitySameSeedSameFrame) {
  const io::RgbdFrame clean = SyntheticFrame();
  io::RgbdFrame f = clean;
  ApplyDepthNoise({}, 7, &f);
  EXPECT_EQ(f.depth, clean.depth);
  const DepthNoise n{0.5, 0.2, 0.003};
  io::RgbdFrame a = clean, b = clean, c = clean;
  ApplyDepthNoise(n, 7, &a);
  ApplyDepthNoise(n, 7, &b);
  ApplyDepthNoise(n, 8, &c);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_NE(a.depth, c.depth);
  EXPECT_EQ(a.rgb, clean.rgb);
  EXPECT_EQ(a.depth[23], 0.0f);  // no return stays no return
}

TEST(DepthNoise, EdgeDropoutRemovesEdgesOnlySigmaMovesValidDepths) {
  const io::RgbdFrame clean = SyntheticFrame();
  io::RgbdFrame f = clean;
  ApplyDepthNoise({1.0, 0.0, 0.0}, 3, &f);
  for (int i = 0; i < 24; ++i) {
    const int u = i % 6, v = i / 6;
    const auto d = [&](int uu, int vv) { return clean.depth[vv * 6 + uu]; };
    const float here = clean.depth[i];
    bool edge = false;
    for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int uu = u + du, vv = v + dv;
      if (uu < 0 || uu >= 6 || vv < 0 || vv >= 4) continue;
      edge |= (d(uu, vv) > 0) != (here > 0) || std::abs(d(uu, vv) - here) > kDepthEdgeM;
    }
    EXPECT_EQ(f.depth[i], edge || here == 0 ? 0.0f : here) << i;
  }
  io::RgbdFrame g = clean;
  ApplyDepthNoise({0.0, 0.0, 0.002}, 3, &g);
  int moved = 0;
  for (int i = 0; i < 24; ++i) {
    if (clean.depth[i] == 0) {
      EXPECT_EQ(g.depth[i], 0.0f);
      continue;
    }
    EXPECT_LT(std::abs(g.depth[i] - clean.depth[i]), 0.012f);  // 6 sigma
    moved += g.depth[i] != clean.depth[i];
  }
  EXPECT_EQ(moved, 23);
}

}  // namespace
}  // namespace irl::runner
