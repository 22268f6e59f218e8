// The CI protocols of tables 4.3-4.6 (scenarios/protocols/ci_table_4_{3,4,5,6}.json; table 4.2's is
// ci_short.json, protocol_test.cc): small subsets of the development protocols that run every
// table's code path (with / without the prohibited area, weighted / unweighted loss, a similar
// object, a clutter) in the default tier. Through the binary: exit 0 means every `expect` bound of
// the file holds; each cell has the expected labels and count and saw every gesture; and the
// result's hash is the recorded one (tests/data/determinism/ci_table_4_N.result.json).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/runner/irlbench_process.h"
#include "tests/runner/recorded_hashes.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using test_support::Irlbench;
using test_support::Slurp;

struct CiTable {
  const char* name;                   // file stem under scenarios/protocols/
  std::set<std::string> variants;     // the cells' variant labels
  int cells;
  int n_per_cell;                     // grasps per cell
};

class ProtocolCiTables : public ::testing::TestWithParam<CiTable> {};

TEST_P(ProtocolCiTables, MeetsItsBoundsWithTheRecordedResult) {
  const CiTable& t = GetParam();
  const std::string file = std::string(irl::test_support::SourceDir()) + "/scenarios/protocols/" + t.name + ".json";
  const fs::path out = fs::temp_directory_path() / ("irl_" + std::string(t.name) + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = Irlbench("protocol " + file + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // 0: every expect bound met
  const std::string bytes = Slurp(out / "result.json");
  const nlohmann::json result = nlohmann::json::parse(bytes);
  const nlohmann::json& cells = result["metrics"]["cells"];
  ASSERT_EQ(static_cast<int>(cells.size()), t.cells) << cells.dump(2);
  std::set<std::string> variants;
  for (const nlohmann::json& c : cells) {
    variants.insert(c["labels"]["variant"].get<std::string>());
    EXPECT_EQ(c["n"].get<int>(), t.n_per_cell) << c.dump(2);
    if (c.contains("gestures_shown")) EXPECT_EQ(c["gestures_detected"], c["gestures_shown"]) << c.dump(2);
  }
  EXPECT_EQ(variants, t.variants);
  EXPECT_TRUE(result["tables"][0]["rows"][0]["thesis"].is_string());
  test_support::ExpectRecordedHash(std::string(t.name) + ".result", bytes);
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    Tables, ProtocolCiTables,
    ::testing::Values(CiTable{"ci_table_4_3", {"no_prohibited", "with_prohibited"}, 2, 3},
                      CiTable{"ci_table_4_4", {"unweighted", "weighted"}, 2, 3},
                      CiTable{"ci_table_4_5", {"default"}, 1, 3}, CiTable{"ci_table_4_6", {"spaced"}, 1, 3}),
    [](const ::testing::TestParamInfo<CiTable>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace irl::runner
