// Replays the inputs in tests/data/fuzz_regressions/ (found by the libFuzzer targets of
// tests/fuzz/) through the parsers they broke: each must parse or fail with the reader's own error
// (InputError, SimError) whose message is valid UTF-8. Under scripts/test.sh --sanitize this
// also checks them with ASan and UBSan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/input/input_error.h"
#include "runner/input/object_library.h"
#include "runner/input/scenario.h"
#include "sim/hash.h"
#include "sim/recording.h"
#include "sim/sim_error.h"
#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(irl::test_support::TestDataDir()) / "fuzz_regressions";

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Input {
  std::string kind;  // scenario, object, recording
  fs::path path;
};

std::vector<Input> AllInputs() {
  std::vector<Input> out;
  for (const char* kind : {"scenario", "object", "recording"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(kRegressions / kind, ec)) {
      if (e.is_regular_file()) out.push_back({kind, e.path()});
    }
  }
  std::sort(out.begin(), out.end(), [](const Input& a, const Input& b) { return a.path < b.path; });
  return out;
}

// An error message must be printable and embeddable in a JSON report.
void ExpectUsableMessage(const char* what) {
  EXPECT_GT(std::strlen(what), 0u);
  EXPECT_NO_THROW((void)nlohmann::json(std::string(what)).dump()) << "not valid UTF-8: " << what;
}

void ParseScenarioBytes(const std::string& bytes) {
  try {
    (void)irl::runner::ParseScenario(bytes, "regression.json", irl::test_support::AssetsDir());
  } catch (const irl::runner::InputError& e) {
    ExpectUsableMessage(e.what());
  }
}

void ParseObjectBytes(const std::string& bytes) {
  // As the fuzzer does: the expected model name is the file's own, when it has one.
  std::string expected = "fuzz";
  const nlohmann::json j = nlohmann::json::parse(bytes, nullptr, /*allow_exceptions=*/false);
  if (j.is_object() && j.contains("model") && j["model"].is_string()) {
    expected = j["model"].get<std::string>();
  }
  try {
    (void)irl::runner::FootprintRadius(irl::runner::ParseObjectModel(bytes, "regression.json", expected));
  } catch (const irl::runner::InputError& e) {
    ExpectUsableMessage(e.what());
  }
}

void ParseRecordingBytes(std::string bytes) {
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {  // with the checksum recomputed, as recording_fuzzer.cc does
      if (bytes.size() < 8) break;
      const std::uint64_t h = irl::sim::Fnv1a64(bytes.data(), bytes.size() - 8);
      std::memcpy(&bytes[bytes.size() - 8], &h, 8);
    }
    try {
      const irl::sim::Recording rec = irl::sim::ParseRecording(bytes, "regression.rec");
      for (const irl::sim::TickRecord& t : rec.ticks) {
        EXPECT_EQ(t.qpos.size(), static_cast<std::size_t>(rec.nq));
        EXPECT_EQ(t.mocap_pos.size(), 3 * static_cast<std::size_t>(rec.nmocap));
        EXPECT_EQ(t.mocap_quat.size(), 4 * static_cast<std::size_t>(rec.nmocap));
      }
    } catch (const irl::sim::SimError& e) {
      ExpectUsableMessage(e.what());
    }
  }
}

class FuzzRegression : public ::testing::TestWithParam<Input> {};

TEST_P(FuzzRegression, ParsesOrFailsWithTheReadersOwnError) {
  const Input& in = GetParam();
  const std::string bytes = Slurp(in.path);
  try {
    if (in.kind == "scenario") ParseScenarioBytes(bytes);
    if (in.kind == "object") ParseObjectBytes(bytes);
    if (in.kind == "recording") ParseRecordingBytes(bytes);
  } catch (const std::exception& e) {
    FAIL() << in.path << ": unexpected exception: " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, FuzzRegression, ::testing::ValuesIn(AllInputs()),
                         [](const ::testing::TestParamInfo<Input>& info) {
                           std::string n = info.param.kind + "_" + info.param.path.stem().string();
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

TEST(FuzzRegressionInputs, AreThere) {
  // The folders exist and hold at least the inputs found when the fuzzers were added.
  EXPECT_GE(AllInputs().size(), 2u);
}

}  // namespace
