// Training seeds of protocol cells (ProtocolTraining::seeds): the seeds do not depend on the
// number of demonstrations, each seed's grasps are recorded and the cell's figure is the mean of
// the seeds' rates with its interval; a file without seeds keeps its one seed per cell.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/seed_stats.h"
#include "runner/protocols/protocol.h"
#include "runner/protocols/protocol_cell.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

const std::string kData = irl::test_support::TestDataDir() + "/protocols/";
const std::string kAssets = irl::test_support::AssetsDir();

TEST(ProtocolSeeds, SeedsDoNotDependOnTheNumberOfDemonstrations) {
  Protocol p = ReadProtocol(kData + "good_seeds.json", kAssets);
  ASSERT_EQ(p.training.seeds, 2);
  p.training.seeds = 3;
  const auto one = protocol_detail::TrainSeeds(p, "socket_wrench+handle-head", "1.pw", "pw");
  const auto two = protocol_detail::TrainSeeds(p, "socket_wrench+handle-head", "2.pw", "pw");
  ASSERT_EQ(one.size(), 3u);
  EXPECT_EQ(one, two);
  EXPECT_EQ(std::set<std::uint64_t>(one.begin(), one.end()).size(), 3u);
  EXPECT_NE(protocol_detail::TrainSeeds(p, "socket_wrench+handle-head", "1.pw", "pu"), one);
  // Without seeds in the file: one seed, keyed by the number of demonstrations.
  p.training.seeds.reset();
  const auto legacy1 = protocol_detail::TrainSeeds(p, "socket_wrench+handle-head", "1.pw", "pw");
  const auto legacy2 = protocol_detail::TrainSeeds(p, "socket_wrench+handle-head", "2.pw", "pw");
  ASSERT_EQ(legacy1.size(), 1u);
  EXPECT_NE(legacy1, legacy2);
}

TEST(ProtocolSeeds, EachSeedIsRecordedAndTheCellIsTheirMean) {
  const Protocol p = ReadProtocol(kData + "good_seeds.json", kAssets);
  ProtocolRunOptions opt;
  opt.assets_dir = kAssets;
  const ProtocolOutput out = RunProtocol(p, opt);
  const nlohmann::json& cells = out.result["metrics"]["cells"];
  ASSERT_EQ(cells.size(), 2u);  // 1 and 2 demonstrations
  for (std::size_t k = 0; k < cells.size(); ++k) {
    SCOPED_TRACE(k);
    const nlohmann::json& c = cells[k];
    ASSERT_EQ(c["seeds"].size(), 2u);
    EXPECT_EQ(c["n"], 4);  // 2 seeds x 2 poses
    std::vector<double> rates;
    int ok = 0;
    for (int s = 0; s < 2; ++s) {
      const nlohmann::json& r = c["seeds"][s];
      EXPECT_EQ(r["seed"], s);
      EXPECT_EQ(r["n"], 2);
      ok += r["grasps_in_authorised"].get<int>();
      rates.push_back(r["grasp_in_authorised_rate"].get<double>());
    }
    EXPECT_EQ(c["grasps_in_authorised"], ok);
    const reports::SeedSummary s = reports::SummariseSeeds(rates);
    EXPECT_NEAR(c["seed_rate_mean"].get<double>(), s.mean, 1e-9);
    EXPECT_NEAR(c["seed_rate_min"].get<double>(), s.min, 1e-9);
    ASSERT_TRUE(c["seed_rate_ci95"].is_array());
    for (const nlohmann::json& a : c["attempts"]) EXPECT_TRUE(a.contains("training_seed"));
    EXPECT_EQ(c["attempts"][0]["training_seed"], 0);
    EXPECT_EQ(c["attempts"][3]["training_seed"], 1);
    const nlohmann::json& row = out.result["tables"][0]["rows"][k];
    EXPECT_NEAR(row["ours_rate"].get<double>(), s.mean, 1e-9);
    EXPECT_NE(row["ours"].get<std::string>().find("2 seeds: min"), std::string::npos) << row["ours"];
  }
  // The thesis figure of the 1-demonstration cell is judged on the mean.
  const nlohmann::json& row0 = out.result["tables"][0]["rows"][0];
  EXPECT_EQ(row0["meets_thesis"], row0["ours_rate"].get<double>() + 1e-9 >= 0.5);
}

}  // namespace
}  // namespace irl::runner
