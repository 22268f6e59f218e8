// Scale-out (docs/scale-out.md): `irlbench protocol --jobs N` and `--shard K/N` + `irlbench
// merge` give the in-process result.json byte for byte; a crashed cell is reported and the
// others kept, and --resume completes the run to the same bytes; bad --shard / --cell / merge
// input exits 2 writing nothing; suites and protocols start the longest work first by the
// previous run's timing.json. Protocol fixture: tests/data/protocols/scale_cells.json (3 cells,
// run with --max-evaluations 1); suite fixture: tests/data/suites/fast.json (no rendering).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/protocols/protocol.h"
#include "runner/suite/child_pool.h"
#include "tests/runner/irlbench_process.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::CmdResult;
using test_support::Slurp;

const std::string kAssets = irl::test_support::AssetsDir();
const std::string kProtocol = irl::test_support::TestDataDir() + "/protocols/scale_cells.json";
const std::string kEval = " --max-evaluations 1";

CmdResult Cli(const std::string& args) { return test_support::Irlbench("--assets " + kAssets + " " + args); }

// Unique per process: CTest runs each test case as its own process, in parallel.
class ScaleOutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("irlbench_scale_test_" + std::to_string(getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  std::string Dir(const std::string& name) const { return (root_ / name).string(); }
  fs::path root_;
};

TEST(LongestFirst, UnknownFirstThenLongestTiesInGivenOrder) {
  const std::vector<std::string> names = {"a", "b", "c", "d", "e"};
  const std::map<std::string, double> s = {{"a", 1.0}, {"b", 5.0}, {"d", 5.0}, {"e", 9.0}};
  EXPECT_EQ(LongestFirst(names, s), (std::vector<std::size_t>{2, 4, 1, 3, 0}));
  EXPECT_EQ(LongestFirst(names, {}), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

// One test, so that the in-process reference is computed once: two shards at --jobs 1 merged
// (either order), and a --jobs 2 run with a crashed cell completed by --resume, all equal to
// RunProtocol's bytes.
TEST_F(ScaleOutTest, JobsShardsAndResumeGiveTheInProcessResultJson) {
  const Protocol p = ReadProtocol(kProtocol, kAssets);
  ASSERT_EQ(ProtocolCells(p).size(), 3u);
  ProtocolRunOptions opt;
  opt.assets_dir = kAssets;
  opt.max_evaluations = 1;
  const ProtocolOutput po = RunProtocol(p, opt);
  const std::string reference = po.result.dump(2) + "\n";
  ASSERT_EQ(po.result["metrics"]["grasp_attempts"], 3) << reference;

  // Shards: 1/2 holds cells 0 and 2, 2/2 cell 1; no result.json of their own.
  const CmdResult s1 = Cli("protocol " + kProtocol + " --out " + Dir("s1") + " --shard 1/2 --jobs 1" + kEval);
  ASSERT_EQ(s1.exit_code, 0) << s1.output;
  const CmdResult s2 = Cli("protocol " + kProtocol + " --out " + Dir("s2") + " --shard 2/2" + kEval);
  ASSERT_EQ(s2.exit_code, 0) << s2.output;
  EXPECT_TRUE(fs::exists(Dir("s1") + "/cells/2/part.json"));
  EXPECT_FALSE(fs::exists(Dir("s1") + "/cells/1"));
  EXPECT_FALSE(fs::exists(Dir("s1") + "/result.json"));
  EXPECT_EQ(json::parse(Slurp(Dir("s2") + "/shard.json"))["cells_in_shard"], json::array({1}));
  const CmdResult m = Cli("merge " + Dir("s1") + " " + Dir("s2") + " --out " + Dir("merged"));
  ASSERT_EQ(m.exit_code, po.thresholds_met ? 0 : 1) << m.output;
  EXPECT_EQ(Slurp(Dir("merged") + "/result.json"), reference);
  // The cells' decision pictures travel in cells/K/pictures.json: the merged report shows the
  // in-process run's, and result.json none.
  int figures = 0;
  const std::string merged_html = Slurp(Dir("merged") + "/report.html");
  for (const json& cell : po.pictures) {
    for (const json& picture : cell) {
      ++figures;
      EXPECT_NE(merged_html.find(picture["src"].get<std::string>()), std::string::npos) << picture["caption"];
    }
  }
  EXPECT_EQ(figures, 3);  // one attempt per cell: its success or its failure
  EXPECT_EQ(json::parse(Slurp(Dir("s1") + "/cells/2/pictures.json")), po.pictures[2]);
  EXPECT_EQ(reference.find("data:image"), std::string::npos);
  const CmdResult m2 = Cli("merge " + Dir("s2") + " " + Dir("s1") + " --out " + Dir("merged2"));
  ASSERT_EQ(m2.exit_code, m.exit_code) << m2.output;
  EXPECT_EQ(Slurp(Dir("merged2") + "/result.json"), reference);

  // Shards of another protocol (ci_short 2/2 has no cell: nothing runs) or a missing shard:
  // exit 2, both named, nothing written.
  const std::string other = std::string(irl::test_support::SourceDir()) + "/scenarios/protocols/ci_short.json";
  ASSERT_EQ(Cli("protocol " + other + " --out " + Dir("other") + " --shard 2/2").exit_code, 0);
  const CmdResult bad = Cli("merge " + Dir("s1") + " " + Dir("other") + " --out " + Dir("bad_merge"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find(Dir("other") + "/shard.json"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("another protocol"), std::string::npos) << bad.output;
  const CmdResult lone = Cli("merge " + Dir("s1") + " --out " + Dir("bad_merge"));
  EXPECT_EQ(lone.exit_code, 2) << lone.output;
  EXPECT_NE(lone.output.find("cell 1 (shard 2/2)"), std::string::npos) << lone.output;
  EXPECT_FALSE(fs::exists(Dir("bad_merge")));

  // A crashing cell: reported with its signal, the other cells kept; exit 1, failed. Then
  // --resume runs only that cell and gives the reference bytes.
  setenv("IRLBENCH_TEST_CELL_FAULT", "1:segfault", 1);
  const CmdResult crash = Cli("protocol " + kProtocol + " --out " + Dir("crash") + " --jobs 2" + kEval);
  unsetenv("IRLBENCH_TEST_CELL_FAULT");
  EXPECT_EQ(crash.exit_code, 1) << crash.output;
  EXPECT_NE(crash.output.find("cell 1 "), std::string::npos) << crash.output;
  EXPECT_NE(crash.output.find("killed by signal SIGSEGV"), std::string::npos) << crash.output;
  const json r = json::parse(Slurp(Dir("crash") + "/result.json"));
  EXPECT_EQ(r["outcome"], "failed");
  EXPECT_EQ(r["metrics"]["success"], false);
  const json& cells = r["metrics"]["cells"];
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[1]["error"]["type"], "crash") << cells[1].dump(2);
  EXPECT_EQ(cells[1]["n"], 0);
  EXPECT_EQ(cells[0], po.result["metrics"]["cells"][0]);
  EXPECT_EQ(cells[2], po.result["metrics"]["cells"][2]);
  const json err = json::parse(Slurp(Dir("crash") + "/cells/1/error.json"));
  EXPECT_EQ(err["signal"], "SIGSEGV");
  EXPECT_NE(err["stderr_tail"].get<std::string>().find("test fault injection"), std::string::npos) << err.dump(2);

  const CmdResult resume = Cli("protocol " + kProtocol + " --out " + Dir("crash") + " --jobs 2 --resume" + kEval);
  ASSERT_EQ(resume.exit_code, po.thresholds_met ? 0 : 1) << resume.output;
  EXPECT_NE(resume.output.find("2 already complete (--resume)"), std::string::npos) << resume.output;
  EXPECT_NE(resume.output.find("[3/3] cell 1 "), std::string::npos) << resume.output;
  EXPECT_EQ(Slurp(Dir("crash") + "/result.json"), reference);
  EXPECT_TRUE(fs::exists(Dir("crash") + "/report.html"));
  EXPECT_FALSE(fs::exists(Dir("crash") + "/cells/1/error.json"));
  const json timing = json::parse(Slurp(Dir("crash") + "/timing.json"));
  EXPECT_EQ(timing["jobs"], 2);
  EXPECT_EQ(timing["schedule"], json::array({1}));  // the only cell left to run
  ASSERT_EQ(timing["cells"].size(), 3u);
  EXPECT_EQ(timing["cells"][0]["skipped"], true);
  EXPECT_GT(timing["cells"][1]["process_wall_s"].get<double>(), 0.0);
}

TEST_F(ScaleOutTest, BadShardCellAndJobsExitTwoWritingNothing) {
  for (const std::string bad : {"--shard 3/2", "--jobs 0", "--cell 3", "--cell 0 --jobs 2"}) {
    SCOPED_TRACE(bad);
    const CmdResult r = Cli("protocol " + kProtocol + " --out " + Dir("out") + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(bad.substr(0, bad.find(' '))), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(Dir("out")));
  }
  const CmdResult list = Cli("protocol " + kProtocol + " --out " + Dir("out") + " --list --shard 2/2");
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("3 cell(s)"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("[1] {\"area\":\"handle\",\"demos\":1,\"object\":\"screwdriver\""), std::string::npos)
      << list.output;
  EXPECT_EQ(list.output.find("[0] "), std::string::npos) << list.output;
  EXPECT_FALSE(fs::exists(Dir("out")));
}

// Suites: the previous run's timing.json (here made up: pliers longest, cup_attempts unknown)
// orders the episodes; result.json keeps suite order (its bytes do not depend on the order in
// which independent child processes ran: suite_test.cc's --jobs 1 / 2 equality).
TEST_F(ScaleOutTest, SuiteStartsTheLongestEpisodeFirst) {
  const std::string suite = std::string(irl::test_support::TestDataDir()) + "/suites/fast.json";
  const std::string out = Dir("suite");
  fs::create_directories(out);
  json episodes = json::array();
  for (const auto& [name, s] : std::map<std::string, double>{{"cup", 1.0}, {"screwdriver", 5.0}, {"pliers", 9.0}}) {
    episodes.push_back({{"name", name}, {"skipped", false}, {"wall_s", s}});
  }
  std::ofstream(out + "/timing.json") << json({{"wall_s", 15.0}, {"jobs", 1}, {"episodes", episodes}}).dump(2);
  const CmdResult run = Cli("suite " + suite + " --out " + out + " --jobs 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("longest first"), std::string::npos) << run.output;
  const json t2 = json::parse(Slurp(out + "/timing.json"));
  EXPECT_EQ(t2["schedule"], json::array({"cup_attempts", "pliers", "screwdriver", "cup"}));
  std::map<std::string, double> started;
  for (const json& e : t2["episodes"]) started[e["name"]] = e["started_s"].get<double>();
  EXPECT_LT(started["cup_attempts"], started["pliers"]);
  EXPECT_LT(started["pliers"], started["screwdriver"]);
  EXPECT_LT(started["screwdriver"], started["cup"]);
  // Results in suite order (includes last), as without a previous timing.json.
  const json r = json::parse(Slurp(out + "/result.json"));
  ASSERT_EQ(r["entries"].size(), 4u);
  EXPECT_EQ(r["entries"][0]["name"], "cup");
  EXPECT_EQ(r["entries"][3]["name"], "pliers");
  EXPECT_EQ(t2["episodes"][0]["name"], "cup");
}

}  // namespace
}  // namespace irl::runner
