// End-to-end tests of `irlbench suite` and `irlbench merge`: bad suite files, determinism
// whatever --jobs and sharding, crash and hang isolation, resume, interruption, JUnit.
// Fast fixtures (no rendering): tests/data/suites/ over tests/data/scenarios/suite_fast_*.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>
#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct CmdResult {
  int exit_code = -1;
  std::string output;  // stdout + stderr
};

CmdResult Shell(const std::string& cmd) {
  CmdResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kAssets = std::string(irl::test_support::SourceDir()) + "/assets";

CmdResult Irlbench(const std::string& args) {
  return Shell(std::string(irl::test_support::IrlbenchBin()) + " --assets " + kAssets + " " + args);
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string Suite(const std::string& name) { return std::string(irl::test_support::TestDataDir()) + "/suites/" + name; }

// Unique per process: CTest runs each test case as its own process, in parallel.
class SuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("irlbench_suite_test_" + std::to_string(getpid()) + "_" +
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

// --- Bad suite files: exit 2, the file and key path named, nothing written ------------------

struct BadCase {
  const char* file;
  const char* expected;  // a substring of the message
};

class BadSuite : public SuiteTest, public ::testing::WithParamInterface<BadCase> {};

TEST_P(BadSuite, ExitsTwoNamingTheKeyAndWritesNothing) {
  const BadCase c = GetParam();
  const std::string out = Dir("out");
  const CmdResult r = Irlbench("suite " + Suite(c.file) + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.file), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadSuite,
    ::testing::Values(
        BadCase{"bad_unknown_key.json", "entries[0].expcet: unknown key `expcet` in `entries[0]`; did you mean `expect`?"},
        BadCase{"bad_missing_scenario.json", "entries[1].scenario: scenario `../scenarios/does_not_exist.json`"},
        BadCase{"bad_invalid_scenario.json", "debug.fault: unknown fault `segfalt`; did you mean `segfault`?"},
        BadCase{"bad_cycle_a.json", "include[0]: include cycle: "},
        BadCase{"bad_self_include.json", "include[0]: a suite includes itself"},
        BadCase{"bad_duplicate_name.json", "entries[2].name: duplicate entry name `cup` (also entries[0].name"},
        BadCase{"bad_entry_name.json", "entries[0].name: found a string \"pick the cup\"; expected a name of 1 to 64 letters"},
        BadCase{"bad_expect_metric.json",
                "entries[0].expect.grasp_in_authorized_rate: unknown metric `grasp_in_authorized_rate`; did "
                "you mean `grasp_in_authorised_rate`?"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      n = n.substr(0, n.find('.'));
      return n;
    });

TEST_F(SuiteTest, CycleMessageNamesTheChain) {
  const CmdResult r = Irlbench("suite " + Suite("bad_cycle_a.json") + " --out " + Dir("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad_cycle_a.json -> "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad_cycle_b.json -> "), std::string::npos) << r.output;
}

TEST_F(SuiteTest, BadShardAndJobsAreUsageErrors) {
  for (const char* bad : {"--shard 0/2", "--shard 3/2", "--shard x", "--jobs 0", "--episode-timeout -1"}) {
    const CmdResult r = Irlbench("suite " + Suite("fast.json") + " --out " + Dir("out") + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
    EXPECT_FALSE(fs::exists(Dir("out"))) << bad;
  }
}

// --- Determinism: --jobs, shards + merge ----------------------------------------------------

TEST_F(SuiteTest, JobsOneAndTwoGiveIdenticalResults) {
  const CmdResult a = Irlbench("suite " + Suite("fast.json") + " --out " + Dir("j1") + " --jobs 1");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CmdResult b = Irlbench("suite " + Suite("fast.json") + " --out " + Dir("j2") + " --jobs 2");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string ra = Slurp(Dir("j1") + "/result.json");
  ASSERT_FALSE(ra.empty());
  EXPECT_EQ(ra, Slurp(Dir("j2") + "/result.json"));
  EXPECT_EQ(Slurp(Dir("j1") + "/junit.xml"), Slurp(Dir("j2") + "/junit.xml"));
  for (const char* e : {"cup", "screwdriver", "cup_attempts", "pliers"}) {
    EXPECT_EQ(Slurp(Dir("j1") + "/episodes/" + e + "/result.json"),
              Slurp(Dir("j2") + "/episodes/" + e + "/result.json")) << e;
    EXPECT_EQ(Slurp(Dir("j1") + "/episodes/" + e + "/episode.rec"),
              Slurp(Dir("j2") + "/episodes/" + e + "/episode.rec")) << e;
  }

  const json r = json::parse(ra);
  EXPECT_EQ(r["kind"], "suite");
  EXPECT_EQ(r["name"], "fast");
  EXPECT_EQ(r["outcome"], "passed");
  EXPECT_FALSE(r.contains("shard"));
  EXPECT_EQ(r["totals"]["episodes"], 4);
  EXPECT_EQ(r["totals"]["passed"], 4);
  ASSERT_EQ(r["entries"].size(), 4u);
  // Entry order is suite order, includes last; the path as written (relative to the top file).
  EXPECT_EQ(r["entries"][0]["name"], "cup");
  EXPECT_EQ(r["entries"][0]["scenario"], "../scenarios/suite_fast_cup.json");
  EXPECT_EQ(r["entries"][3]["name"], "pliers");
  EXPECT_EQ(r["entries"][3]["scenario"], "../scenarios/suite_fast_pliers.json");
  // The entry's expect replaces the scenario's: two thresholds, grasp_attempts first.
  const json& t = r["entries"][2]["thresholds"];
  ASSERT_EQ(t.size(), 2u) << t.dump(2);
  EXPECT_EQ(t[0]["metric"], "grasp_attempts");
  EXPECT_EQ(r["entries"][0]["thresholds"].size(), 4u);
  EXPECT_EQ(r["totals"]["thresholds"], 14);
  EXPECT_EQ(r["totals"]["thresholds_failed"], 0);
  // Plain progress lines when stderr is not a terminal.
  EXPECT_NE(b.output.find("] cup passed in "), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("[4/4] "), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("wall time "), std::string::npos) << b.output;
}

TEST_F(SuiteTest, TwoShardsMergedEqualTheUnshardedRun) {
  ASSERT_EQ(Irlbench("suite " + Suite("fast.json") + " --out " + Dir("all") + " --jobs 2").exit_code, 0);
  const CmdResult s1 = Irlbench("suite " + Suite("fast.json") + " --out " + Dir("s1") + " --shard 1/2");
  ASSERT_EQ(s1.exit_code, 0) << s1.output;
  const CmdResult s2 = Irlbench("suite " + Suite("fast.json") + " --out " + Dir("s2") + " --shard 2/2");
  ASSERT_EQ(s2.exit_code, 0) << s2.output;
  // Shard 1/2 holds entries 0 and 2, shard 2/2 entries 1 and 3.
  EXPECT_TRUE(fs::exists(Dir("s1") + "/episodes/cup/result.json"));
  EXPECT_TRUE(fs::exists(Dir("s1") + "/episodes/cup_attempts/result.json"));
  EXPECT_FALSE(fs::exists(Dir("s1") + "/episodes/screwdriver"));
  EXPECT_TRUE(fs::exists(Dir("s2") + "/episodes/pliers/result.json"));
  const json shard = json::parse(Slurp(Dir("s2") + "/shard.json"));
  EXPECT_EQ(shard["shard"]["index"], 2);
  EXPECT_EQ(shard["shard"]["count"], 2);
  EXPECT_EQ(json::parse(Slurp(Dir("s1") + "/result.json"))["totals"]["episodes"], 2);

  const CmdResult m = Irlbench("merge " + Dir("s1") + " " + Dir("s2") + " --out " + Dir("merged"));
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(Slurp(Dir("all") + "/result.json"), Slurp(Dir("merged") + "/result.json"));
  EXPECT_EQ(Slurp(Dir("all") + "/junit.xml"), Slurp(Dir("merged") + "/junit.xml"));
  EXPECT_EQ(Slurp(Dir("all") + "/episodes/pliers/episode.rec"),
            Slurp(Dir("merged") + "/episodes/pliers/episode.rec"));
  EXPECT_FALSE(fs::exists(Dir("merged") + "/shard.json"));
  // The order of the shard folders does not matter.
  const CmdResult m2 = Irlbench("merge " + Dir("s2") + " " + Dir("s1") + " --out " + Dir("merged2"));
  ASSERT_EQ(m2.exit_code, 0) << m2.output;
  EXPECT_EQ(Slurp(Dir("merged") + "/result.json"), Slurp(Dir("merged2") + "/result.json"));
}

TEST_F(SuiteTest, MergeRefusesAMissingOrDuplicatedShard) {
  ASSERT_EQ(Irlbench("suite " + Suite("fast.json") + " --out " + Dir("s1") + " --shard 1/2").exit_code, 0);
  const CmdResult missing = Irlbench("merge " + Dir("s1") + " --out " + Dir("merged"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("missing shard(s) 2/2"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("screwdriver (shard 2/2)"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("pliers (shard 2/2)"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(Dir("merged")));

  const CmdResult twice = Irlbench("merge " + Dir("s1") + " " + Dir("s1") + " --out " + Dir("merged"));
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("shard 1/2 is given twice"), std::string::npos) << twice.output;

  const CmdResult not_shard = Irlbench("merge " + Dir("nowhere") + " --out " + Dir("merged"));
  EXPECT_EQ(not_shard.exit_code, 2) << not_shard.output;
  EXPECT_NE(not_shard.output.find("shard.json: no such file"), std::string::npos) << not_shard.output;

  // An episode folder deleted from a shard: merge names it.
  ASSERT_EQ(Irlbench("suite " + Suite("fast.json") + " --out " + Dir("s2") + " --shard 2/2").exit_code, 0);
  fs::remove_all(Dir("s2") + "/episodes/pliers");
  const CmdResult gone = Irlbench("merge " + Dir("s1") + " " + Dir("s2") + " --out " + Dir("merged"));
  EXPECT_EQ(gone.exit_code, 2) << gone.output;
  EXPECT_NE(gone.output.find("pliers (no complete episode in "), std::string::npos) << gone.output;
  EXPECT_FALSE(fs::exists(Dir("merged")));
}

// --- Faults: crash and hang isolation, divergence, failing thresholds ------------------------

TEST_F(SuiteTest, CrashingAndHangingEpisodesAreIsolatedAndReported) {
  const CmdResult r =
      Irlbench("suite " + Suite("faults.json") + " --out " + Dir("out") + " --jobs 2 --episode-timeout 8");
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const json res = json::parse(Slurp(Dir("out") + "/result.json"));
  EXPECT_EQ(res["outcome"], "failed");
  EXPECT_EQ(res["totals"]["passed"], 1);
  EXPECT_EQ(res["totals"]["errored"], 4);
  const json& e = res["entries"];
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0]["name"], "normal");
  EXPECT_EQ(e[0]["outcome"], "passed");
  EXPECT_EQ(e[0]["metrics"]["success"], true);
  EXPECT_TRUE(fs::exists(Dir("out") + "/episodes/normal/episode.rec"));

  EXPECT_EQ(e[1]["outcome"], "error");
  EXPECT_EQ(e[1]["error_detail"]["type"], "crash");
  EXPECT_EQ(e[1]["error_detail"]["signal"], "SIGSEGV");
  EXPECT_EQ(e[1]["error_detail"]["tick"], 20);
  EXPECT_NE(e[1]["error"].get<std::string>().find("killed by signal SIGSEGV"), std::string::npos);
  EXPECT_NE(e[1]["error"].get<std::string>().find("at tick 20"), std::string::npos);
  EXPECT_TRUE(e[1]["error_detail"]["last_timeline"].is_object()) << e[1].dump(2);
  EXPECT_EQ(e[2]["error_detail"]["signal"], "SIGABRT");
  EXPECT_EQ(e[2]["error_detail"]["tick"], 20);
  EXPECT_EQ(e[3]["error_detail"]["type"], "timeout");
  EXPECT_NE(e[3]["error"].get<std::string>().find("timeout after 8 s at tick 20"), std::string::npos)
      << e[3].dump(2);
  EXPECT_EQ(e[4]["error_detail"]["type"], "exit_status");
  EXPECT_EQ(e[4]["error_detail"]["exit_code"], 3);  // an exception that is not bad input: internal error
  EXPECT_TRUE(e[4]["error_detail"]["tick"].is_null());
  EXPECT_NE(e[4]["error"].get<std::string>().find("debug fault `throw` at tick 20"), std::string::npos)
      << e[4].dump(2);
  // No partial folders are left behind.
  for (const auto& f : fs::directory_iterator(Dir("out") + "/episodes")) {
    EXPECT_EQ(f.path().filename().string().find(".partial"), std::string::npos) << f.path();
  }

  const std::string junit = Slurp(Dir("out") + "/junit.xml");
  EXPECT_NE(junit.find("<error message=\"killed by signal SIGSEGV"), std::string::npos) << junit;
  EXPECT_NE(junit.find("<error message=\"killed by signal SIGABRT"), std::string::npos) << junit;
  EXPECT_NE(junit.find("<error message=\"timeout after 8 s"), std::string::npos) << junit;
  EXPECT_NE(junit.find("tests=\"8\" failures=\"0\" errors=\"4\""), std::string::npos) << junit;
  EXPECT_NE(r.output.find("ERROR segfault: killed by signal SIGSEGV"), std::string::npos) << r.output;
}

TEST_F(SuiteTest, FailedThresholdsAndDivergenceAreFailuresWithValueAndBound) {
  const CmdResult r = Irlbench("suite " + Suite("failing.json") + " --out " + Dir("out") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL  cup_too_strict: grasp_in_authorised_rate = 1 < min 2"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("FAIL  diverge: episode failed: physics_diverged at tick 30"), std::string::npos)
      << r.output;
  const json res = json::parse(Slurp(Dir("out") + "/result.json"));
  EXPECT_EQ(res["totals"]["passed"], 1);
  EXPECT_EQ(res["totals"]["failed"], 2);
  EXPECT_EQ(res["totals"]["errored"], 0);
  const json& d = res["entries"][2];
  EXPECT_EQ(d["outcome"], "failed");
  EXPECT_EQ(d["failure"]["reason"], "physics_diverged");
  EXPECT_EQ(d["failure"]["tick"], 30);
  EXPECT_EQ(d["metrics"]["success"], false);
  const std::string junit = Slurp(Dir("out") + "/junit.xml");
  EXPECT_NE(junit.find("<testcase classname=\"failing.cup_too_strict\" name=\"grasp_in_authorised_rate\">\n"
                       "      <failure message=\"grasp_in_authorised_rate = 1 &lt; min 2\" type=\"threshold\"/>"),
            std::string::npos)
      << junit;
}

TEST_F(SuiteTest, DivergenceEndsTheEpisodeAsFailedWithReasonAndTick) {
  const std::string out = Dir("run");
  const CmdResult r = Irlbench("run " + std::string(irl::test_support::TestDataDir()) + "/scenarios/fault_diverge.json --out " + out);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const json res = json::parse(Slurp(out + "/result.json"));
  EXPECT_EQ(res["outcome"], "failed");
  EXPECT_EQ(res["failure"]["reason"], "physics_diverged");
  EXPECT_EQ(res["failure"]["tick"], 30);
  EXPECT_NE(res["failure"]["detail"].get<std::string>().find("mjWARN_BADQVEL"), std::string::npos)
      << res["failure"].dump();
  EXPECT_EQ(res["metrics"]["success"], false);
  EXPECT_EQ(res["episode"]["end_reason"], "physics_diverged");
  EXPECT_EQ(res["episode"]["diverged"], true);
}

// --- Resume and interruption -----------------------------------------------------------------

TEST_F(SuiteTest, ResumeRerunsOnlyMissingEpisodesAndGivesTheSameResult) {
  ASSERT_EQ(Irlbench("suite " + Suite("fast.json") + " --out " + Dir("out") + " --jobs 2").exit_code, 0);
  const std::string full = Slurp(Dir("out") + "/result.json");
  const std::string junit = Slurp(Dir("out") + "/junit.xml");
  fs::remove_all(Dir("out") + "/episodes/screwdriver");
  const CmdResult r = Irlbench("suite " + Suite("fast.json") + " --out " + Dir("out") + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 already complete (--resume)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[4/4] screwdriver passed"), std::string::npos) << r.output;
  EXPECT_EQ(full, Slurp(Dir("out") + "/result.json"));
  EXPECT_EQ(junit, Slurp(Dir("out") + "/junit.xml"));
}

TEST_F(SuiteTest, SigtermKillsChildrenAndLeavesNoResult) {
  const std::string out = Dir("out");
  const std::string log = Dir("log.txt");
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = std::string(irl::test_support::IrlbenchBin()) + " --assets " + kAssets + " suite " +
                            Suite("spin_only.json") + " --out " + out + " --jobs 2 > " + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  // Wait until the normal episode is complete (the spinning one never ends).
  for (int i = 0; i < 300 && !fs::exists(out + "/episodes/normal/result.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(out + "/episodes/normal/result.json"));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string text = Slurp(log);
  EXPECT_NE(text.find("interrupted by SIGTERM"), std::string::npos) << text;
  EXPECT_NE(text.find("--resume"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out + "/result.json"));
  EXPECT_FALSE(fs::exists(out + "/junit.xml"));
  EXPECT_FALSE(fs::exists(out + "/episodes/spin"));
  for (const auto& f : fs::directory_iterator(out + "/episodes")) {
    EXPECT_EQ(f.path().filename().string().find(".partial"), std::string::npos) << f.path();
  }
  // No child is left running: a spinning `irlbench run` of this output would show in ps.
  const CmdResult ps = Shell("pgrep -f -- '[-]-out " + out + "/episodes/spin' || true");
  EXPECT_TRUE(ps.output.empty()) << ps.output;
}

// --- JUnit is well-formed XML with the expected counts (xmllint, from libxml2-utils) ---------

TEST_F(SuiteTest, JunitIsWellFormedWithExpectedCounts) {
  ASSERT_EQ(Irlbench("suite " + Suite("failing.json") + " --out " + Dir("out") + " --jobs 2").exit_code, 1);
  const std::string xml = Dir("out") + "/junit.xml";
  const CmdResult lint = Shell("xmllint --noout " + xml);
  ASSERT_EQ(lint.exit_code, 0) << lint.output;
  const auto count = [&](const std::string& xpath) {
    std::string out = Shell("xmllint --xpath '" + xpath + "' " + xml).output;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
  };
  // cup: 4 thresholds; cup_too_strict: 2 (1 fails); diverge: 4 thresholds, all failing
  // (no success, no grasp: the rates are null, and MuJoCo's divergence warning counts), and
  // its "episode" case with the failure reason.
  EXPECT_EQ(count("count(//testcase)"), "11");
  EXPECT_EQ(count("count(//testcase/failure)"), "6");
  EXPECT_EQ(count("count(//testcase/error)"), "0");
  EXPECT_EQ(count("string(//testsuite/@tests)"), "11");
  EXPECT_EQ(count("string(//testsuite/@failures)"), "6");
  EXPECT_EQ(count("string(//testsuites/@tests)"), "11");
  EXPECT_EQ(count("string(//testsuite/@errors)"), "0");
  EXPECT_EQ(count("count(//testcase[@classname=\"failing.diverge\"])"), "5");
  EXPECT_NE(count("string(//testcase[@classname=\"failing.diverge\"][@name=\"episode\"]/failure/@message)")
                .find("episode failed: physics_diverged at tick 30"),
            std::string::npos);
}

}  // namespace
