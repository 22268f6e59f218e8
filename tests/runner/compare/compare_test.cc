// `irlbench compare` (runner/compare/, runner/cli/compare_command.cc) on hand-written result
// folders (tests/data/compare/): every verdict, added and removed entries, protocol cells by
// labels and intervals, tolerances, identity mode, bad input (exit 2, nothing written), the
// schema of compare.json and its determinism. In process and through the binary.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "runner/compare/compare.h"
#include "runner/compare/tolerance.h"
#include "runner/input/input_error.h"
#include "tests/runner/irlbench_process.h"
#include "tests/support/build_paths.h"

namespace irl::runner::compare {
namespace {

namespace fs = std::filesystem;
using test_support::Irlbench;
using test_support::Slurp;

const std::string kData = std::string(irl::test_support::TestDataDir()) + "/compare/";

std::string Fixture(const std::string& name) { return kData + name; }

class CompareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("irl_compare_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A copy of a fixture folder under the test's temporary root.
  fs::path Copy(const std::string& fixture, const std::string& as) {
    const fs::path to = root_ / as;
    fs::copy(Fixture(fixture), to, fs::copy_options::recursive);
    return to;
  }
  static void Write(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f << text;
  }
  static void EditJson(const fs::path& p, const std::function<void(nlohmann::ordered_json&)>& edit) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(Slurp(p));
    edit(j);
    Write(p, j.dump(2) + "\n");
  }

  fs::path root_;
};

Comparison CompareFolders(const std::string& base, const std::string& next, const std::string& tolerance = "") {
  CompareOptions opt;
  opt.base_dir = base;
  opt.new_dir = next;
  if (!tolerance.empty()) opt.tolerances = ReadTolerances(tolerance);
  return Compare(opt);
}

const MetricComparison& Metric(const Comparison& c, const std::string& entry, const std::string& metric) {
  for (const EntryComparison& e : c.entries) {
    if (e.name != entry) continue;
    for (const MetricComparison& m : e.metrics) {
      if (m.metric == metric) return m;
    }
  }
  ADD_FAILURE() << "no metric " << entry << " / " << metric;
  static const MetricComparison none;
  return none;
}

TEST(CompareWilson, KnownIntervals) {
  // 5 of 10: [0.2366, 0.7634]; 0 of 10: [0, 0.2775]; 10 of 10: [0.7225, 1].
  const Interval half = WilsonInterval(0.5, 10);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);
  EXPECT_NEAR(half.hi, 0.7634, 1e-4);
  const Interval none = WilsonInterval(0.0, 10);
  EXPECT_NEAR(none.lo, 0.0, 1e-12);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  const Interval all = WilsonInterval(1.0, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);
  EXPECT_NEAR(all.hi, 1.0, 1e-12);
}

TEST(CompareDefinitions, PatternsAndDefaults) {
  ASSERT_NE(reports::FindMetricDefinition("trust.trustnet.auroc"), nullptr);
  EXPECT_EQ(reports::FindMetricDefinition("trust.trustnet.auroc")->direction, reports::MetricDirection::kHigherBetter);
  EXPECT_EQ(reports::FindMetricDefinition("questions_by_type.unknown_object")->direction,
            reports::MetricDirection::kLowerBetter);
  EXPECT_EQ(reports::FindMetricDefinition("no_such_metric"), nullptr);
  EXPECT_EQ(reports::DefaultMetricDefinition("x.widget_rate", false, false, 0.5).kind, reports::MetricKind::kRate);
  EXPECT_EQ(reports::DefaultMetricDefinition("x.widget_rate", false, false, 2.0).kind, reports::MetricKind::kValue);
  EXPECT_EQ(reports::DefaultMetricDefinition("widgets", false, true, 3).kind, reports::MetricKind::kCount);
  EXPECT_EQ(reports::DefaultMetricDefinition("widgets", false, true, 3).direction, reports::MetricDirection::kExact);
}

TEST_F(CompareTest, EpisodeVerdicts) {
  const Comparison c = CompareFolders(Fixture("episode_base"), Fixture("episode_new"));
  EXPECT_EQ(c.kind, "episode");
  ASSERT_EQ(c.entries.size(), 1u);
  const std::string e = "pick_fixture";
  // Worse: one more question (a count, exact by default) is a regression.
  EXPECT_EQ(Metric(c, e, "questions_asked").verdict, Verdict::kWorse);
  EXPECT_TRUE(Metric(c, e, "questions_asked").regression);
  EXPECT_EQ(*Metric(c, e, "questions_asked").delta, 1.0);
  // Better: a shorter episode.
  EXPECT_EQ(Metric(c, e, "sim_time_s").verdict, Verdict::kBetter);
  EXPECT_FALSE(Metric(c, e, "sim_time_s").regression);
  EXPECT_EQ(Metric(c, e, "ticks").verdict, Verdict::kBetter);
  // Same.
  EXPECT_EQ(Metric(c, e, "prohibited_contact_rate").verdict, Verdict::kSame);
  EXPECT_EQ(Metric(c, e, "outcome").verdict, Verdict::kSame);
  EXPECT_EQ(Metric(c, e, "handover_max_error_m").verdict, Verdict::kSame);  // null in both
  // Within noise: 1 of 1 -> 1 of 2 grasps; the Wilson intervals overlap.
  const MetricComparison& rate = Metric(c, e, "grasp_in_authorised_rate");
  EXPECT_EQ(rate.verdict, Verdict::kWithinNoise);
  EXPECT_FALSE(rate.regression);
  ASSERT_TRUE(rate.base_interval && rate.new_interval);
  EXPECT_EQ(*rate.base_n, 1.0);
  EXPECT_EQ(*rate.new_n, 2.0);
  EXPECT_EQ(c.regressions, 2);  // questions_asked, grasp_attempts
  EXPECT_TRUE(c.regressed());
}

TEST_F(CompareTest, SuiteAddedRemovedChanged) {
  const Comparison c = CompareFolders(Fixture("suite_base"), Fixture("suite_new"));
  EXPECT_EQ(c.kind, "suite");
  EXPECT_EQ(c.name, "compare_fixture");
  EXPECT_EQ(c.added, std::vector<std::string>{"pick_d"});
  EXPECT_EQ(c.removed, std::vector<std::string>{"pick_c"});
  EXPECT_EQ(c.changed, (std::vector<std::string>{"pick_a", "pick_e"}));
  EXPECT_EQ(Metric(c, "pick_a", "questions_by_type.unknown_object").verdict, Verdict::kWorse);
  EXPECT_EQ(Metric(c, "pick_a", "custom_score").verdict, Verdict::kSame);
  EXPECT_FALSE(Metric(c, "pick_a", "custom_score").defined);
  // An errored episode that now passes: its outcome is better, its metrics appear.
  EXPECT_EQ(Metric(c, "pick_e", "outcome").verdict, Verdict::kBetter);
  EXPECT_EQ(Metric(c, "pick_e", "questions_asked").verdict, Verdict::kAdded);
  EXPECT_EQ(c.regressions, 2);  // pick_a: questions_asked, questions_by_type.unknown_object
  for (const EntryComparison& e : c.entries) {
    if (e.name == "pick_b") {
      EXPECT_EQ(e.status, "unchanged");
    }
  }
  // Worst first: the regressions lead.
  const auto rows = WorstFirst(c);
  ASSERT_FALSE(rows.empty());
  EXPECT_TRUE(rows[0].second->regression);
  EXPECT_TRUE(rows[1].second->regression);
  EXPECT_FALSE(rows[2].second->regression);
}

TEST_F(CompareTest, ToleranceFileTurnsRegressionsIntoTolerated) {
  const Comparison c = CompareFolders(Fixture("suite_base"), Fixture("suite_new"), Fixture("tolerance/lenient.json"));
  EXPECT_EQ(c.regressions, 0);
  const MetricComparison& q = Metric(c, "pick_a", "questions_asked");
  EXPECT_EQ(q.verdict, Verdict::kWorse);  // still worse, but within the tolerated 1
  EXPECT_FALSE(q.regression);
  EXPECT_EQ(q.rule, "1");
  EXPECT_EQ(q.rule_source, "entries.pick_a.questions_asked");
  EXPECT_EQ(Metric(c, "pick_a", "questions_by_type.unknown_object").rule_source, "metrics.questions_by_type.*");
  EXPECT_EQ(Metric(c, "pick_b", "questions_asked").rule, "exact");  // the default for a count
  EXPECT_EQ(Metric(c, "pick_b", "grasp_in_authorised_rate").rule, "noise");  // the default for a rate
}

TEST_F(CompareTest, ProtocolCellsByLabelsAndIntervals) {
  const Comparison c = CompareFolders(Fixture("protocol_base"), Fixture("protocol_new"));
  EXPECT_EQ(c.kind, "protocol");
  EXPECT_TRUE(c.added.empty());  // NEW's labels are in another key order and its cells in another order
  EXPECT_TRUE(c.removed.empty());
  const std::string prefix = "object=cup area=handle demos=";
  const std::string suffix = " variant=default";
  // 6/10 -> 9/10: Wilson intervals overlap.
  EXPECT_EQ(Metric(c, prefix + "1" + suffix, "grasp_in_authorised_rate").verdict, Verdict::kWithinNoise);
  // 12/40 -> 36/40: they do not.
  EXPECT_EQ(Metric(c, prefix + "2" + suffix, "grasp_in_authorised_rate").verdict, Verdict::kBetter);
  const MetricComparison& worse = Metric(c, prefix + "3" + suffix, "grasp_in_authorised_rate");
  EXPECT_EQ(worse.verdict, Verdict::kWorse);
  EXPECT_TRUE(worse.regression);
  EXPECT_EQ(worse.base_interval->method, "wilson95");
  // Several seeds: the seeds' ranges [0.5, 0.7] and [0.55, 0.8] overlap.
  const MetricComparison& seeds = Metric(c, prefix + "5" + suffix, "grasp_in_authorised_rate");
  EXPECT_EQ(seeds.verdict, Verdict::kWithinNoise);
  ASSERT_TRUE(seeds.base_interval);
  EXPECT_EQ(seeds.base_interval->method, "seeds");
  EXPECT_EQ(seeds.base_interval->lo, 0.5);
  EXPECT_EQ(seeds.base_interval->hi, 0.7);
  EXPECT_EQ(Metric(c, "protocol", "grasp_in_authorised_rate").verdict, Verdict::kWithinNoise);  // 60/100 -> 64/100
}

TEST_F(CompareTest, BinaryExitCodesAndOutputs) {
  const fs::path out = root_ / "out";
  const auto r = Irlbench("compare " + Fixture("suite_base") + " " + Fixture("suite_new") + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("REGRESSED pick_a questions_asked: 1 -> 2 (+1)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("added entry:   pick_d"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("removed entry: pick_c"), std::string::npos) << r.output;
  for (const char* f : {"compare.json", "compare.html", "junit.xml"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(Slurp(out / "compare.json"));
  EXPECT_EQ(j["outcome"], "regressed");
  EXPECT_EQ(j["totals"]["regressions"], 2);
  const std::string junit = Slurp(out / "junit.xml");
  EXPECT_NE(junit.find("failures=\"2\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("name=\"questions_by_type.unknown_object\""), std::string::npos);
  const std::string html = Slurp(out / "compare.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);  // self-contained, static
  EXPECT_EQ(html.find(" src="), std::string::npos);  // no external resource
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // The regressions come first in the table.
  EXPECT_LT(html.find("tr class=\"regression\""), html.find("tr class=\"better\""));

  // The same comparison with the lenient tolerances: exit 0.
  const auto ok = Irlbench("compare " + Fixture("suite_base") + " " + Fixture("suite_new") + " --tolerance " +
                           Fixture("tolerance/lenient.json"));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  // A folder against itself: nothing differs.
  const auto same = Irlbench("compare " + Fixture("protocol_base") + " " + Fixture("protocol_base"));
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("0 better, 0 worse, 0 within noise"), std::string::npos) << same.output;
}

TEST_F(CompareTest, KindsMismatchNamesBothFolders) {
  const fs::path out = root_ / "out";
  const auto r = Irlbench("compare " + Fixture("episode_base") + " " + Fixture("suite_base") + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: " + Fixture("suite_base") + "/result.json: kind:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(Fixture("episode_base")), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(root_));  // no temporary folder left either
}

TEST_F(CompareTest, SuiteNameMismatch) {
  const fs::path other = Copy("suite_new", "other");
  EditJson(other / "result.json", [](nlohmann::ordered_json& j) { j["name"] = "another_suite"; });
  const auto r = Irlbench("compare " + Fixture("suite_base") + " " + other.string() + " --out " + (root_ / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((other / "result.json").string() + ": name: the suite is `another_suite`"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("compare_fixture"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

TEST_F(CompareTest, BadInputFolders) {
  const auto missing = Irlbench("compare " + Fixture("suite_base") + " " + (root_ / "nope").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("error: " + (root_ / "nope").string() + ": not a folder"), std::string::npos);
  const fs::path bad = Copy("episode_base", "bad");
  EditJson(bad / "result.json", [](nlohmann::ordered_json& j) { j["kind"] = "episodes"; });
  const auto kind = Irlbench("compare " + bad.string() + " " + Fixture("episode_base"));
  EXPECT_EQ(kind.exit_code, 2) << kind.output;
  EXPECT_NE(kind.output.find((bad / "result.json").string() + ": kind: found \"episodes\""), std::string::npos)
      << kind.output;
}

TEST_F(CompareTest, BadToleranceFiles) {
  const struct {
    const char* file;
    const char* key_and_message;
  } cases[] = {
      {"bad_unknown_key.json", ": entry: unknown key `entry`"},
      {"bad_rule.json", ": metrics.questions_asked: found \"exactly\""},
      {"bad_type.json", ": entries.pick_a.grasp_in_authorised_rate: found a boolean"},
      {"bad_metric_name.json", ": metrics.trust.*x.auroc: not a metric key path"},
      {"bad_syntax.json", ": line 3, column 1: "},
      {"bad_version.json", ": schema_version: "},
  };
  for (const auto& t : cases) {
    const std::string file = Fixture(std::string("tolerance/") + t.file);
    const fs::path out = root_ / "out";
    const auto r = Irlbench("compare " + Fixture("suite_base") + " " + Fixture("suite_new") + " --tolerance " + file +
                            " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << t.file << ": " << r.output;
    EXPECT_NE(r.output.find("error: " + file + t.key_and_message), std::string::npos) << t.file << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << t.file;
  }
}

TEST_F(CompareTest, IdentityModePasses) {
  const fs::path copy = Copy("suite_base", "copy");
  const auto r = Irlbench("compare --expect-identical " + Fixture("suite_base") + " " + copy.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("identity: 7 file(s) byte-identical"), std::string::npos) << r.output;
}

TEST_F(CompareTest, IdentityModeNamesFirstDifferingKeyPath) {
  const fs::path copy = Copy("suite_base", "copy");
  // A changed metric of the third entry (and of its episode's result.json).
  EditJson(copy / "result.json", [](nlohmann::ordered_json& j) { j["entries"][2]["metrics"]["ticks"] = 496; });
  EditJson(copy / "episodes/pick_c/result.json", [](nlohmann::ordered_json& j) { j["metrics"]["ticks"] = 496; });
  const auto r = Irlbench("compare --expect-identical " + Fixture("suite_base") + " " + copy.string() + " --out " +
                          (root_ / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("result.json: first difference at entries[2].metrics.ticks (BASE 495, NEW 496)"),
            std::string::npos)
      << r.output;
  const auto j = nlohmann::json::parse(Slurp(root_ / "out/compare.json"));
  EXPECT_EQ(j["identity"]["first_key_path"], "entries[2].metrics.ticks");
  EXPECT_EQ(j["identity"]["first_file"], "result.json");
  EXPECT_EQ(j["identity"]["identical"], false);
}

TEST_F(CompareTest, IdentityModeNamesFirstDifferingRecordingByte) {
  const fs::path copy = Copy("suite_base", "copy");
  std::string rec = Slurp(copy / "episodes/pick_b/episode.rec");
  rec[5] ^= 1;
  Write(copy / "episodes/pick_b/episode.rec", rec);
  const auto r = Irlbench("compare --expect-identical " + Fixture("suite_base") + " " + copy.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;  // every metric the same, but the recording differs
  EXPECT_NE(r.output.find("episodes/pick_b/episode.rec: first difference at byte 5"), std::string::npos) << r.output;
}

TEST_F(CompareTest, CompareJsonValidAndDeterministic) {
  std::string args;
  const std::string pairs[][2] = {{"episode_base", "episode_new"}, {"suite_base", "suite_new"},
                                  {"protocol_base", "protocol_new"}};
  int k = 0;
  for (const auto& p : pairs) {
    for (int run = 0; run < 2; ++run) {
      const fs::path out = root_ / ("out" + std::to_string(k) + "_" + std::to_string(run));
      const auto r = Irlbench("compare --expect-identical " + Fixture(p[0]) + " " + Fixture(p[1]) + " --out " +
                              out.string());
      EXPECT_EQ(r.exit_code, 1) << r.output;
    }
    const fs::path a = root_ / ("out" + std::to_string(k) + "_0"), b = root_ / ("out" + std::to_string(k) + "_1");
    for (const char* f : {"compare.json", "compare.html", "junit.xml"}) {
      EXPECT_EQ(Slurp(a / f), Slurp(b / f)) << p[0] << " " << f;
    }
    args += " " + (a / "compare.json").string();
    ++k;
  }
  const std::string cmd = "python3 " + std::string(irl::test_support::SourceDir()) + "/tests/runner/compare/validate_compare.py " +
                          std::string(irl::test_support::SourceDir()) + "/reports/schema/compare.schema.json" + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) output += buf;
  const int status = pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  EXPECT_NE(output.find("3 file(s), 0 problem(s)"), std::string::npos) << output;
}

TEST(CompareTolerance, LookupOrder) {
  const Tolerances t = ReadTolerances(std::string(irl::test_support::TestDataDir()) + "/compare/tolerance/lenient.json");
  EXPECT_EQ(FindTolerance(t, "pick_a", "questions_asked").type, ToleranceRule::Type::kAbsolute);
  EXPECT_EQ(FindTolerance(t, "pick_b", "questions_asked").type, ToleranceRule::Type::kDefault);
  EXPECT_EQ(FindTolerance(t, "pick_b", "sim_time_s").type, ToleranceRule::Type::kIgnore);
  EXPECT_EQ(FindTolerance(t, "pick_b", "questions_by_type.x").allowed, 1.0);
  EXPECT_THROW(ReadTolerances(std::string(irl::test_support::TestDataDir()) + "/compare/tolerance/missing.json"), InputError);
}

}  // namespace
}  // namespace irl::runner::compare
