// Bad input through the irlbench binary, one test per class of bad input not covered by
// cli_test.cc: empty, binary, wrong encoding, wrong root type, a directory or unreadable file
// instead of a scenario, corrupted and truncated recordings, a missing recording, CLI
// argument errors. Each must exit 2 with a message naming the file (and the key or line
// where the reader knows it) and write nothing to --out.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

void WriteBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

// A scratch folder unique to this process (CTest runs test cases in parallel processes),
// removed when the tests end.
fs::path ScratchPath() {
  return fs::temp_directory_path() / ("irlbench_bad_input_" + std::to_string(getpid()));
}
fs::path Scratch() {
  static const fs::path d = [] {
    const fs::path p = ScratchPath();
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}
class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(ScratchPath(), ec);
  }
};
[[maybe_unused]] ::testing::Environment* const kRemoveScratch =
    ::testing::AddGlobalTestEnvironment(new RemoveScratch);

const std::string kSmoke = std::string(irl::test_support::SourceDir()) + "/scenarios/smoke/pick_by_part.json";
const std::string kData = irl::test_support::TestDataDir();

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The output is printable: valid UTF-8 (it can be put into a JSON report as is).
bool IsValidUtf8(const std::string& s) {
  try {
    (void)nlohmann::json(s).dump();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// `run FILE --out OUT` and `validate FILE` both exit 2, name FILE and every `expected` part,
// and nothing appears at OUT (nor a partial sibling).
void ExpectScenarioRejected(const fs::path& file, std::initializer_list<std::string> expected) {
  const fs::path out = Scratch() / ("out_" + file.filename().string());
  for (const std::string verb : {"run", "validate"}) {
    const std::string args = verb == "run" ? "run '" + file.string() + "' --out " + out.string()
                                           : "validate '" + file.string() + "'";
    const CmdResult r = Irlbench(args);
    EXPECT_EQ(r.exit_code, 2) << verb << ": " << r.output;
    EXPECT_TRUE(Contains(r.output, file.string())) << verb << ": the file is not named: " << r.output;
    for (const std::string& e : expected) {
      EXPECT_TRUE(Contains(r.output, e)) << verb << ": expected `" << e << "` in: " << r.output;
    }
    EXPECT_TRUE(IsValidUtf8(r.output)) << verb << ": the message is not valid UTF-8";
  }
  EXPECT_FALSE(fs::exists(out)) << "a rejected scenario left an output folder";
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_FALSE(Contains(e.path().filename().string(), out.filename().string() + ".")) << e.path();
  }
}

// --- Scenario files -------------------------------------------------------------------------

TEST(BadScenarioFile, Empty) {
  const fs::path f = Scratch() / "empty.json";
  WriteBytes(f, "");
  ExpectScenarioRejected(f, {"empty", "expected a JSON object"});
}

TEST(BadScenarioFile, WhitespaceOnly) {
  const fs::path f = Scratch() / "blank.json";
  WriteBytes(f, " \n\t\r\n");
  ExpectScenarioRejected(f, {"empty"});
}

TEST(BadScenarioFile, BinaryGarbage) {
  // Bytes 0..255 in a fixed scrambled order (no generator: deterministic by construction).
  std::string bytes;
  for (int i = 0; i < 512; ++i) bytes += static_cast<char>((i * 167 + 13) & 0xff);
  const fs::path f = Scratch() / "garbage.json";
  WriteBytes(f, bytes);
  ExpectScenarioRejected(f, {"line 1, column 2", "not valid JSON"});  // byte 0 is '\r'
}

TEST(BadScenarioFile, PngInsteadOfJson) {
  const fs::path f = Scratch() / "image.json";
  WriteBytes(f, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  ExpectScenarioRejected(f, {"line 1, column 1", "not valid JSON", "\\x89"});
}

TEST(BadScenarioFile, InvalidUtf8InsideAString) {
  // A valid scenario whose name holds Latin-1 bytes (an editor saved it in the wrong
  // encoding): the reader names the line and column, and quotes the bytes escaped.
  std::string text = Slurp(kSmoke);
  const std::string from = "\"name\": \"pick_by_part\"";
  ASSERT_TRUE(Contains(text, from));
  text.replace(text.find(from), from.size(), "\"name\": \"caf\xe9 cr\xe8me\"");
  const fs::path f = Scratch() / "latin1.json";
  WriteBytes(f, text);
  ExpectScenarioRejected(f, {"line 3, column", "UTF-8", "\\xE9"});
}

TEST(BadScenarioFile, Utf16WithByteOrderMark) {
  std::string text = "\xff\xfe";
  for (char c : std::string("{\"schema_version\": 1}")) {
    text += c;
    text += '\0';
  }
  const fs::path f = Scratch() / "utf16.json";
  WriteBytes(f, text);
  ExpectScenarioRejected(f, {"line 1, column 1", "not valid JSON"});
}

TEST(BadScenarioFile, WrongRootTypes) {
  const std::pair<const char*, const char*> cases[] = {
      {"[1, 2]", "an array"}, {"\"scenario\"", "a string"}, {"42", "a number"},
      {"null", "null"},       {"true", "a boolean"}};
  int i = 0;
  for (const auto& [text, type] : cases) {
    const fs::path f = Scratch() / ("root_" + std::to_string(i++) + ".json");
    WriteBytes(f, text);
    ExpectScenarioRejected(f, {std::string("the top level is ") + type, "expected a JSON object"});
  }
}

TEST(BadScenarioFile, TrailingGarbageAfterTheObject) {
  const fs::path f = Scratch() / "trailing.json";
  const std::string text = Slurp(kSmoke);
  WriteBytes(f, text + "}\n");
  const auto lines = std::count(text.begin(), text.end(), '\n');
  ExpectScenarioRejected(f, {"line " + std::to_string(lines + 1) + ", column 1", "not valid JSON",
                             "expected end of input"});
}

TEST(BadScenarioFile, PathIsADirectory) {
  const fs::path d = Scratch() / "a_directory.json";
  fs::create_directories(d);
  ExpectScenarioRejected(d, {"is a directory"});
}

TEST(BadScenarioFile, DoesNotExist) {
  ExpectScenarioRejected(Scratch() / "no_such_scenario.json", {"no such file"});
}

TEST(BadScenarioFile, Unreadable) {
  if (geteuid() == 0) GTEST_SKIP() << "root can read a mode-000 file";
  const fs::path f = Scratch() / "unreadable.json";
  WriteBytes(f, Slurp(kSmoke));
  fs::permissions(f, fs::perms::none);
  ExpectScenarioRejected(f, {"cannot be opened"});
  fs::permissions(f, fs::perms::owner_all);
}

// --- Recordings ------------------------------------------------------------------------------

// One short real episode (0.1 s of simulated time, 5 ticks) recorded for the tests below.
class BadRecording : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    nlohmann::ordered_json s = nlohmann::ordered_json::parse(Slurp(kSmoke));
    s["name"] = "bad_input_test_recording";
    s["limits"] = {{"max_sim_time_s", 0.1}};
    s["task"]["instruct_at_s"] = 0.05;
    s.erase("expect");
    const fs::path scenario = Scratch() / "short.json";
    WriteBytes(scenario, s.dump(2));
    const fs::path out = Scratch() / "short_run";
    run_ = new CmdResult(Irlbench("run " + scenario.string() + " --out " + out.string() + " --render-threads 1"));
    bytes_ = new std::string(Slurp(out / "episode.rec"));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete bytes_;
  }

  // Writes bytes as a recording and replays it with --out: exit 2, the file named, each
  // `expected` part in the message, no frame folder.
  static void ExpectReplayRejected(const std::string& name, const std::string& bytes,
                                   std::initializer_list<std::string> expected) {
    const fs::path f = Scratch() / name;
    WriteBytes(f, bytes);
    const fs::path out = Scratch() / ("frames_" + name);
    const CmdResult r = Irlbench("replay " + f.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, f.string())) << "the file is not named: " << r.output;
    for (const std::string& e : expected) {
      EXPECT_TRUE(Contains(r.output, e)) << "expected `" << e << "` in: " << r.output;
    }
    EXPECT_FALSE(fs::exists(out)) << "a rejected recording left a frame folder";
  }

  static CmdResult* run_;
  static std::string* bytes_;
};
CmdResult* BadRecording::run_ = nullptr;
std::string* BadRecording::bytes_ = nullptr;

TEST_F(BadRecording, TheGoodOneReplays) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  ASSERT_GT(bytes_->size(), 100u);
  const fs::path f = Scratch() / "good.rec";
  WriteBytes(f, *bytes_);
  const CmdResult r = Irlbench("replay " + f.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(BadRecording, BadMagicNumber) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  std::string b = *bytes_;
  b[0] = 'X';
  ExpectReplayRejected("magic.rec", b, {"not an irlbench recording", "magic"});
}

TEST_F(BadRecording, AScenarioGivenAsARecording) {
  ExpectReplayRejected("scenario_as.rec", Slurp(kSmoke), {"not an irlbench recording"});
}

TEST_F(BadRecording, EmptyFile) {
  ExpectReplayRejected("empty.rec", "", {"not an irlbench recording"});
}

TEST_F(BadRecording, UnsupportedVersion) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  std::string b = *bytes_;
  const std::uint32_t version = 99;
  std::memcpy(&b[8], &version, 4);
  ExpectReplayRejected("version.rec", b, {"version 99 is not supported"});
}

TEST_F(BadRecording, ChecksumMismatch) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  std::string b = *bytes_;
  b[b.size() / 2] ^= 0x01;  // one bit inside the recorded world or ticks
  ExpectReplayRejected("checksum.rec", b, {"checksum mismatch"});
}

TEST_F(BadRecording, Truncated) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  for (const std::size_t keep : {bytes_->size() - 1, bytes_->size() / 2, std::size_t{16}, std::size_t{9}}) {
    SCOPED_TRACE("kept " + std::to_string(keep) + " bytes");
    ExpectReplayRejected("truncated_" + std::to_string(keep) + ".rec", bytes_->substr(0, keep),
                         {"truncated"});
  }
}

TEST_F(BadRecording, StrayBytesAppended) {
  ASSERT_EQ(run_->exit_code, 0) << run_->output;
  ExpectReplayRejected("appended.rec", *bytes_ + std::string(32, '\0'), {"recording"});
}

TEST(BadRecordingPath, DoesNotExist) {
  const fs::path f = Scratch() / "no_such_episode.rec";
  const fs::path out = Scratch() / "frames_missing";
  const CmdResult r = Irlbench("replay " + f.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(Contains(r.output, f.string())) << r.output;
  EXPECT_TRUE(Contains(r.output, "no such file")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadRecordingPath, IsADirectory) {
  const fs::path d = Scratch() / "a_directory.rec";
  fs::create_directories(d);
  const CmdResult r = Irlbench("replay " + d.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(Contains(r.output, d.string())) << r.output;
  EXPECT_TRUE(Contains(r.output, "is a directory")) << r.output;
}

// --- Command-line arguments -----------------------------------------------------------------

// Exit 2, each `expected` part in the message, nothing at the --out folder the test names.
void ExpectUsageError(const std::string& args, std::initializer_list<std::string> expected,
                      const fs::path& out = {}) {
  const CmdResult r = Irlbench(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  for (const std::string& e : expected) {
    EXPECT_TRUE(Contains(r.output, e)) << args << ": expected `" << e << "` in: " << r.output;
  }
  if (!out.empty()) {
    EXPECT_FALSE(fs::exists(out)) << args << ": wrote " << out;
  }
}

TEST(BadArguments, UnknownOption) {
  const fs::path out = Scratch() / "out_unknown_option";
  ExpectUsageError("run " + kSmoke + " --out " + out.string() + " --frobnicate", {"--frobnicate"}, out);
}

TEST(BadArguments, NonNumericFrame) {
  const fs::path out = Scratch() / "frames_non_numeric";
  ExpectUsageError("replay some.rec --frame abc --out " + out.string(), {"--frame", "abc"}, out);
}

TEST(BadArguments, NegativeFrameAndRange) {
  for (const std::string opt : {"--frame", "--from", "--to"}) {
    const fs::path out = Scratch() / ("frames_negative" + opt);
    ExpectUsageError("replay some.rec " + opt + " -3 --out " + out.string(), {opt}, out);
  }
}

TEST(BadArguments, NegativeRenderThreads) {
  const fs::path out = Scratch() / "out_negative_threads";
  ExpectUsageError("run " + kSmoke + " --out " + out.string() + " --render-threads -2",
                   {"--render-threads"}, out);
  ExpectUsageError("replay some.rec --render-threads -1", {"--render-threads"});
}

TEST(BadArguments, NonNumericRenderThreads) {
  const fs::path out = Scratch() / "out_non_numeric_threads";
  ExpectUsageError("run " + kSmoke + " --out " + out.string() + " --render-threads many",
                   {"--render-threads", "many"}, out);
}

TEST(BadArguments, FrameExcludesRange) {
  ExpectUsageError("replay some.rec --frame 1 --from 0", {"--frame", "--from"});
}

TEST(BadArguments, MissingOut) {
  ExpectUsageError("run " + kSmoke, {"--out"});
}

TEST(BadArguments, ExtraPositional) {
  const fs::path out = Scratch() / "out_extra";
  ExpectUsageError("run " + kSmoke + " " + kSmoke + " --out " + out.string(), {"pick_by_part.json"}, out);
}

TEST(BadArguments, MissingAssetsFolder) {
  // --assets naming a folder that does not exist: the message names the unresolved model.
  const fs::path out = Scratch() / "out_no_assets";
  const CmdResult r = Irlbench("--assets " + (Scratch() / "no_assets").string() + " run " + kSmoke +
                               " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(Contains(r.output, "world.objects[0].model")) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
