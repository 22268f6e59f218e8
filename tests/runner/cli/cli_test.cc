// End-to-end tests of the irlbench binary: exit codes, determinism, replay, bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/runner/irlbench_process.h"
#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;

using irl::runner::test_support::CmdResult;
using irl::runner::test_support::Irlbench;
using irl::runner::test_support::Slurp;

fs::path TempDir(const std::string& name) {
  // Unique per process: CTest runs each test case as its own process, in parallel.
  const fs::path d = fs::temp_directory_path() / ("irlbench_cli_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

const std::string kSmoke = std::string(irl::test_support::SourceDir()) + "/scenarios/smoke/pick_by_part.json";
const std::string kData = irl::test_support::TestDataDir();

// One smoke run shared by the tests below (6 s of wall time).
class SmokeRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(TempDir("smoke_a"));
    run_ = new CmdResult(Irlbench("run " + kSmoke + " --out " + dir_->string() + " --render-threads 1"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete run_;
  }
  static fs::path* dir_;
  static CmdResult* run_;
};
fs::path* SmokeRun::dir_ = nullptr;
CmdResult* SmokeRun::run_ = nullptr;

TEST_F(SmokeRun, RunsAndMeetsItsThresholds) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  ASSERT_TRUE(fs::exists(*dir_ / "result.json"));
  ASSERT_TRUE(fs::exists(*dir_ / "timing.json"));
  ASSERT_TRUE(fs::exists(*dir_ / "episode.rec"));
  const auto result = nlohmann::json::parse(Slurp(*dir_ / "result.json"));
  const auto& m = result["metrics"];
  for (const char* key : {"success", "questions_asked", "questions_oracle_min", "grasp_attempts",
                          "grasp_in_authorised_rate", "prohibited_contact_rate",
                          "handover_max_error_m", "physics_warnings"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(m["grasp_attempts"], 1);
  EXPECT_EQ(m["grasp_in_authorised_rate"], 1.0);
  EXPECT_EQ(m["prohibited_contact_rate"], 0.0);
  EXPECT_EQ(m["physics_warnings"], 0);
  EXPECT_TRUE(m["handover_max_error_m"].is_null());
  EXPECT_EQ(result["outcome"], "passed");
  // No wall clock in result.json: it lives in timing.json.
  EXPECT_FALSE(result.dump().find("wall") != std::string::npos);
}

TEST_F(SmokeRun, SameSeedIsByteIdenticalWhateverTheRenderThreads) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const fs::path b = TempDir("smoke_b");
  const CmdResult rb = Irlbench("run " + kSmoke + " --out " + b.string() + " --render-threads 2");
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  EXPECT_EQ(Slurp(*dir_ / "result.json"), Slurp(b / "result.json"));
  EXPECT_EQ(Slurp(*dir_ / "episode.rec"), Slurp(b / "episode.rec"));
  fs::remove_all(b);
}

TEST_F(SmokeRun, ReplayReRendersEveryTickToTheRecordedHash) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const CmdResult r = Irlbench("replay " + (*dir_ / "episode.rec").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("all wrist frames match"), std::string::npos) << r.output;
}

TEST_F(SmokeRun, ReplayWritesOneFrameAndARange) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const fs::path frames = TempDir("frames");
  CmdResult r = Irlbench("replay " + (*dir_ / "episode.rec").string() + " --frame 120 --out " + frames.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"wrist_rgb_000120.png", "wrist_depth_mm_000120.png", "scene_rgb_000120.png"}) {
    EXPECT_TRUE(fs::exists(frames / f)) << f;
    EXPECT_GT(fs::file_size(frames / f), 1000u) << f;
  }
  // 16-bit PNG: IHDR bit depth byte (offset 24) is 16.
  const std::string depth = Slurp(frames / "wrist_depth_mm_000120.png");
  ASSERT_GT(depth.size(), 25u);
  EXPECT_EQ(static_cast<unsigned char>(depth[24]), 16);
  r = Irlbench("replay " + (*dir_ / "episode.rec").string() + " --from 10 --to 12 --out " + frames.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int t = 10; t <= 12; ++t) {
    char name[64];
    std::snprintf(name, sizeof(name), "wrist_rgb_%06d.png", t);
    EXPECT_TRUE(fs::exists(frames / name)) << name;
  }
  fs::remove_all(frames);
}

TEST_F(SmokeRun, ReplayRejectsTamperedAndOutOfRange) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  std::string bytes = Slurp(*dir_ / "episode.rec");
  bytes[bytes.size() - 100] ^= 0x5a;
  const fs::path bad = TempDir("tampered.rec");
  { std::ofstream(bad, std::ios::binary) << bytes; }
  CmdResult r = Irlbench("replay " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checksum"), std::string::npos) << r.output;
  fs::remove(bad);
  r = Irlbench("replay " + (*dir_ / "episode.rec").string() + " --frame 999999");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("outside the recording"), std::string::npos) << r.output;
}

// A copy of a recording whose recorded wrist hash at `tick` is flipped, with a valid checksum,
// so that only the re-render check can catch it (layout: sim/recording.h, versions 1 and 2;
// the C++ twin of tests/reports/tamper_recording.py).
std::string WithWrongWristHash(std::string data, std::int64_t tick) {
  auto get = [&](std::size_t at, auto v) {
    std::memcpy(&v, data.data() + at, sizeof(v));
    return v;
  };
  const std::uint32_t version = get(8, std::uint32_t{});
  std::size_t pos = 8 + 4;
  for (int i = 0; i < 3; ++i) pos += 4 + get(pos, std::uint32_t{});  // world_xml, scenario_text, meta
  const std::int32_t nq = get(pos, std::int32_t{}), nmocap = get(pos + 4, std::int32_t{});
  pos += 16;
  const std::int32_t nv = version >= 2 ? get(pos, std::int32_t{}) : 0;
  if (version >= 2) pos += 4;
  while (data.at(pos) == 'T') {
    const std::size_t hash_at = pos + 1 + 8 + 8 + 8 * static_cast<std::size_t>(nq + 7 * nmocap);
    if (get(pos + 1, std::int64_t{}) == tick) {
      data[hash_at] = static_cast<char>(data[hash_at] ^ 1);
      std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 of every byte before the checksum
      for (std::size_t i = 0; i + 8 < data.size(); ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 0x100000001b3ULL;
      std::memcpy(&data[data.size() - 8], &h, 8);
      return data;
    }
    pos = hash_at + 16;
    if (version >= 2 && data.at(pos++) == 1) {  // stepped: f64 command[7], u8 edited [state]
      pos += 8 * 7;
      if (data.at(pos++) == 1) pos += 8 * static_cast<std::size_t>(nq + nv + 7 * nmocap);
    }
    pos += 4 + get(pos, std::uint32_t{});
  }
  ADD_FAILURE() << "tick " << tick << " not in the recording";
  return data;
}

// The replay page is one file: every image is a data: URI, nothing is written beside it.
void ExpectSelfContainedPage(const fs::path& page) {
  const std::string h = Slurp(page);
  ASSERT_FALSE(h.empty()) << page;
  std::size_t images = 0;
  for (std::size_t at = h.find(" src=\""); at != std::string::npos; at = h.find(" src=\"", at + 1)) {
    ++images;
    EXPECT_EQ(h.compare(at + 6, 5, "data:"), 0) << "external image: " << h.substr(at, 80);
  }
  EXPECT_GT(images, 3u);
  EXPECT_EQ(h.find("url("), std::string::npos);
  EXPECT_EQ(h.find("_frames/"), std::string::npos);
  EXPECT_EQ(h.find(".png\""), std::string::npos);
  for (const auto& e : fs::directory_iterator(page.parent_path())) {
    EXPECT_FALSE(e.is_directory()) << "written beside the page: " << e.path();
  }
}

TEST_F(SmokeRun, ReplayPageIsSelfContainedAndSmall) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const fs::path dir = TempDir("page");
  const CmdResult r = Irlbench("replay " + (*dir_ / "episode.rec").string() + " --html " + (dir / "replay.html").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames embedded"), std::string::npos) << r.output;
  ExpectSelfContainedPage(dir / "replay.html");
  const std::string h = Slurp(dir / "replay.html");
  int frames = 0;
  for (std::size_t at = h.find("<section class=\"frame"); at != std::string::npos; at = h.find("<section class=\"frame", at + 1)) {
    ++frames;
  }
  EXPECT_GT(frames, 10);
  // The budget: <= 20 MB for the ~2000 frames of a 200 s episode, i.e. <= 10 kB a frame.
  EXPECT_LE(fs::file_size(dir / "replay.html"), 10000u * frames + 200000u) << frames << " frames";
  fs::remove_all(dir);
}

TEST_F(SmokeRun, ReplayPageOfATamperedRecordingShowsTheMismatch) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  const fs::path dir = TempDir("tampered");
  fs::create_directories(dir);
  { std::ofstream(dir / "tampered.rec", std::ios::binary) << WithWrongWristHash(Slurp(*dir_ / "episode.rec"), 10); }
  const CmdResult r = Irlbench("replay " + (dir / "tampered.rec").string() + " --from 0 --to 20 --html " +
                               (dir / "page" / "replay.html").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("MISMATCH: the re-rendered wrist frame differs from the recording at 1 tick(s), first at tick 10"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tick 10: wrist hash recorded "), std::string::npos) << r.output;
  const std::string h = Slurp(dir / "page" / "replay.html");
  EXPECT_NE(h.find("id=\"hash-check\" class=\"mismatch\""), std::string::npos);
  EXPECT_NE(h.find("<section class=\"frame mismatch\" id=\"f-000010\""), std::string::npos);
  EXPECT_NE(h.find("<table class=\"hashes mismatch\">"), std::string::npos);
  ExpectSelfContainedPage(dir / "page" / "replay.html");
  fs::remove_all(dir);
}

TEST(Cli, HelpListsSubcommands) {
  const CmdResult r = Irlbench("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"run", "validate", "replay"}) EXPECT_NE(r.output.find(s), std::string::npos) << s;
  for (const char* s : {"run", "validate", "replay"}) {
    EXPECT_EQ(Irlbench(std::string(s) + " --help").exit_code, 0) << s;
  }
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(Irlbench("").exit_code, 2);
  EXPECT_EQ(Irlbench("frobnicate").exit_code, 2);
  EXPECT_EQ(Irlbench("run").exit_code, 2);  // missing scenario and --out
}

TEST(Cli, ValidateAcceptsTheSmokeScenario) {
  const CmdResult r = Irlbench("validate " + kSmoke);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Every input file of the repository, of every kind, is valid; the kind is read from the file.
TEST(Cli, ValidateAcceptsEveryInputKindOfTheRepository) {
  const std::string src = irl::test_support::SourceDir();
  std::string files;
  int n = 0;
  for (const std::string dir : {"/scenarios", "/ci"}) {
    for (const auto& e : fs::recursive_directory_iterator(src + dir)) {
      if (e.path().extension() == ".json") files += " " + e.path().string(), ++n;
    }
  }
  files += " " + kData + "/agent_state/give_h1_h2.json " + kData + "/agent_state/give_h1_h2.taught.json " + kData +
           "/metrics/good_v2_mixed.csv";
  const CmdResult r = Irlbench("validate" + files);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* kind : {"valid scenario", "valid suite", "valid protocol", "valid agent state",
                           "valid taught knowledge (2 person(s), 3 task(s), 2 object(s))", "valid decisions CSV"}) {
    EXPECT_NE(r.output.find(kind), std::string::npos) << kind << " in:\n" << r.output;
  }
  EXPECT_GT(n, 20);
}

// One bad file among good ones: every file is checked, the bad one named with its key, exit 2.
TEST(Cli, ValidateNamesTheBadFileAmongGoodOnes) {
  const std::string bad_state = kData + "/agent_state/bad_version.json";
  const CmdResult r = Irlbench("validate " + kSmoke + " " + bad_state + " " + kData + "/metrics/bad_empty.csv");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(kSmoke + ": valid scenario"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("error: " + bad_state + ": "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad_empty.csv"), std::string::npos) << r.output;
}

// One bad file per error class: exit 2, the key path in the message, nothing written.
struct BadCase {
  const char* file;
  const char* key;
};

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, ExitsTwoNamesTheKeyAndWritesNothing) {
  const BadCase c = GetParam();
  const fs::path out = TempDir(std::string("bad_") + c.file);
  const std::string path = kData + "/scenarios/" + c.file;
  for (const std::string verb : {"run", "validate"}) {
    const std::string args = verb == "run" ? "run " + path + " --out " + out.string() : "validate " + path;
    const CmdResult r = Irlbench("--assets " + kData + " " + args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << "expected key " << c.key << " in: " << r.output;
  }
  EXPECT_FALSE(fs::exists(out)) << "a bad scenario left an output folder";
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find("." + out.filename().string() + ".partial"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(
    ErrorClasses, BadScenario,
    ::testing::Values(BadCase{"bad_syntax.json", "line "}, BadCase{"bad_unknown_key_nested.json", "world.objects[0].pose.yaw"},
                      BadCase{"bad_wrong_type.json", "seed"}, BadCase{"bad_missing_task.json", "task"},
                      BadCase{"bad_pose_x.json", "world.objects[0].pose.x"},
                      BadCase{"bad_unknown_model.json", "world.objects[0].model"},
                      BadCase{"bad_schema_version.json", "schema_version"},
                      BadCase{"bad_duplicate_key.json", "world.objects[0].pose.x: key `x` is written twice"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      n = n.substr(0, n.find('.'));
      return n;
    });

TEST(Cli, MissingScenarioFileExitsTwo) {
  const CmdResult r = Irlbench("run /nonexistent/scenario.json --out /tmp/irlbench_never_written");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/scenario.json"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists("/tmp/irlbench_never_written"));
}

TEST(Cli, FailedCheckExitsThreeNamingFileAndLine) {
  // A broken invariant of the code (IRL_CHECK) is an internal error, not bad input.
  const fs::path out = TempDir("check");
  const CmdResult r = Irlbench("run " + kData + "/scenarios/fault_check.json --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("internal error: runner/episode/episode_support.cc:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check failed (fault.kind != DebugFault::Kind::kCheck): debug fault `check` at tick 20"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "result.json"));
  fs::remove_all(out);
}

TEST(Cli, FailedThresholdExitsOne) {
  // Grasping the prohibited shaft: the run completes, and its thresholds fail.
  const fs::path out = TempDir("prohibited");
  const CmdResult r = Irlbench("run " + kData + "/scenarios/e2e_grasp_prohibited_shaft.json --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto result = nlohmann::json::parse(Slurp(out / "result.json"));
  EXPECT_EQ(result["outcome"], "failed");
  EXPECT_EQ(result["metrics"]["prohibited_contact_rate"], 1.0);
  EXPECT_NE(r.output.find("prohibited_contact_rate = 1 > max 0"), std::string::npos) << r.output;
  // A failed episode keeps one self-contained replay page, no folder of frames.
  EXPECT_FALSE(fs::exists(out / "replay_frames"));
  ExpectSelfContainedPage(out / "replay.html");
  fs::remove_all(out);
}

// --- irlbench metrics -------------------------------------------------------------------------

const std::string kMetricsData = kData + "/metrics/";

// Runs irlbench with stdout and stderr kept apart (stderr through a temporary file).
struct SplitResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

SplitResult IrlbenchSplit(const std::string& args) {
  const fs::path err = TempDir("stderr.txt");
  const std::string cmd = std::string(irl::test_support::IrlbenchBin()) + " " + args + " 2>" + err.string();
  SplitResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = Slurp(err);
  fs::remove(err);
  return r;
}

TEST(CliMetrics, ReferenceVectorV2) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "good_v2_mixed.csv --threshold 0.5 --beta 0.25 --bins 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["n"], 8);
  EXPECT_EQ(j["failures"], 3);
  EXPECT_NEAR(j["auroc"].get<double>(), 11.0 / 15, 1e-9);
  EXPECT_NEAR(j["fpr_at_95_tpr"].get<double>(), 0.6, 1e-9);
  EXPECT_NEAR(j["tpr_at_beta_fpr"].get<double>(), 2.0 / 3, 1e-9);
  EXPECT_NEAR(j["gs_at_beta_fpr"].get<double>(), 0.8, 1e-9);
  EXPECT_NEAR(j["aurc"].get<double>(), 1.777380952380952 / 8, 1e-9);
  EXPECT_NEAR(j["ece"].get<double>(), 0.175, 1e-9);
  EXPECT_NEAR(j["mce"].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(j["brier"].get<double>(), 0.225, 1e-9);
  EXPECT_EQ(j["at_threshold"]["tp"], 2);
  EXPECT_EQ(j["at_threshold"]["fp"], 2);
  EXPECT_EQ(j["at_threshold"]["tn"], 3);
  EXPECT_EQ(j["at_threshold"]["fn"], 1);
  EXPECT_NEAR(j["at_threshold"]["npv"].get<double>(), 0.75, 1e-9);
  EXPECT_NEAR(j["at_threshold"]["acc"].get<double>(), 0.625, 1e-9);
  EXPECT_EQ(j["roc"].size(), 9u);
  // Pretty-printed, one object, the same bytes every time.
  EXPECT_EQ(r.out, j.dump(2) + "\n");
  EXPECT_EQ(IrlbenchSplit("metrics " + kMetricsData + "good_v2_mixed.csv --threshold 0.5 --beta 0.25 --bins 4").out,
            r.out);
}

TEST(CliMetrics, DefaultsAndExtraColumns) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "good_v3_extra_columns_crlf_bom.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["threshold"], 0.5);
  EXPECT_EQ(j["beta"], 0.15);
  EXPECT_EQ(j["bins"], 10);
  EXPECT_EQ(j["reliability"].size(), 10u);
  EXPECT_NEAR(j["auroc"].get<double>(), 0.59375, 1e-9);
  // beta = .15 < the first FPR step (.25) of V3: only the origin qualifies.
  EXPECT_EQ(j["tpr_at_beta_fpr"], 0.0);
  EXPECT_TRUE(j["threshold_at_beta_fpr"].is_null());
}

TEST(CliMetrics, OneClassGivesNulls) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "good_v5_no_failures.csv --bins 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"auroc", "fpr_at_95_tpr", "tpr_at_beta_fpr", "gs_at_beta_fpr", "roc"}) {
    EXPECT_TRUE(j[k].is_null()) << k;
  }
  EXPECT_NEAR(j["ece"].get<double>(), 0.475, 1e-9);
  EXPECT_EQ(j["aurc"], 0.0);
  EXPECT_EQ(r.out.find("NaN"), std::string::npos);
}

TEST(CliMetrics, BadCsvExitsTwoNamingTheLineAndPrintsNothing) {
  const SplitResult r = IrlbenchSplit("metrics " + kMetricsData + "bad_wrong_is_2.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("bad_wrong_is_2.csv: line 7: wrong must be 0 or 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("got \"2\""), std::string::npos) << r.err;
  const SplitResult nan = IrlbenchSplit("metrics " + kMetricsData + "bad_tau_nan.csv");
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_EQ(nan.out, "");
  EXPECT_NE(nan.err.find("bad_tau_nan.csv: line 3: tau must be a finite number"), std::string::npos) << nan.err;
  const SplitResult missing = IrlbenchSplit("metrics " + kMetricsData + "no_such_file.csv");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.out, "");
  EXPECT_NE(missing.err.find("no_such_file.csv: no such file"), std::string::npos) << missing.err;
}

TEST(CliMetrics, BadOptionsExitTwoAndPrintNothing) {
  const std::string csv = kMetricsData + "good_v1_perfect.csv";
  for (const char* opt : {"--bins 0", "--bins -3", "--bins x", "--beta 1.5", "--beta -0.1", "--beta nan",
                          "--threshold nan", "--threshold inf", "--threshold abc", "--frobnicate"}) {
    const SplitResult r = IrlbenchSplit("metrics " + csv + " " + opt);
    EXPECT_EQ(r.exit_code, 2) << opt << ": " << r.err;
    EXPECT_EQ(r.out, "") << opt;
    EXPECT_FALSE(r.err.empty()) << opt;
  }
  EXPECT_EQ(IrlbenchSplit("metrics").exit_code, 2);
  EXPECT_EQ(IrlbenchSplit("metrics --help").exit_code, 0);
  EXPECT_NE(Irlbench("--help").output.find("metrics"), std::string::npos);
}


// --- `run --agent-state FILE` (interaction scenarios): a bad state file is bad input, exit 2,
// the file (and the key path) named on stderr, no --out folder. Rejected before the
// episode loop starts, so these take seconds, not a whole interaction.

const std::string kThesis = std::string(irl::test_support::SourceDir()) + "/scenarios/thesis/give_h1_h2.json";

void ExpectAgentStateRejected(const std::string& scenario, const fs::path& state, std::initializer_list<std::string> expected) {
  const fs::path out = TempDir("agent_state_out_" + state.filename().string());
  const SplitResult r =
      IrlbenchSplit("run " + scenario + " --out " + out.string() + " --agent-state " + state.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(state.string()), std::string::npos) << "the state file is not named: " << r.err;
  for (const std::string& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << "expected `" << e << "` in: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << "a rejected agent state left an output folder";
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find("." + out.filename().string() + ".partial"), std::string::npos);
  }
}

fs::path WriteStateFile(const std::string& name, const std::string& text) {
  const fs::path dir = TempDir("agent_state_files");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

TEST(CliAgentState, MissingFile) {
  ExpectAgentStateRejected(kThesis, "/nonexistent/agent_state.json", {});
}

TEST(CliAgentState, InvalidJson) {
  ExpectAgentStateRejected(kThesis, WriteStateFile("invalid.json", "{\"format\": \"irlbench-agent-state\",\n  \"version\": }\n"),
                           {"line 2"});
}

TEST(CliAgentState, MalformedStateNamesThePointer) {
  ExpectAgentStateRejected(kThesis, WriteStateFile("version.json", R"({"format": "irlbench-agent-state", "version": 2})"),
                           {": version: expected 1"});
  const std::string nested = R"({"format": "irlbench-agent-state", "version": 1,
    "semantic": {"concepts": [], "edges": [], "task_goals": {},
                 "humans": [{"tag_id": 1, "name": "Alice", "dominant_hand": "up"}]},
    "procedural": [], "perceptual": {"objects": {}, "affordances": []}, "part_words": []})";
  ExpectAgentStateRejected(kThesis, WriteStateFile("hand.json", nested), {": semantic.humans[0].dominant_hand: ", "\"left\""});
  ExpectAgentStateRejected(kThesis, WriteStateFile("array.json", "[1, 2]"), {"expected an object"});
}

TEST(CliAgentState, OnlyForInteractionScenarios) {
  ExpectAgentStateRejected(kSmoke, WriteStateFile("any.json", "{}"), {"--agent-state", "interaction"});
}

}  // namespace
