// libFuzzer target: runner::ReadSuite (owned by the suite work; this only drives it) on
// arbitrary bytes. ReadSuite reads files, so each input is written to
// $TMPDIR/irl_suite_fuzz_<pid>/suites/fuzz.json, next to links to every file of
// tests/data/suites/ (so that "include" of a real suite, and of fuzz.json itself, resolve)
// and below a link scenarios/ -> tests/data/scenarios/ (so that "../scenarios/x.json"
// resolves as in the fixtures). Inputs of up to 64 bytes also go to runner::ParseShard.
// InputError is the expected outcome for bad input; anything else is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "runner/input/input_error.h"
#include "runner/input/suite.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;

// The scratch tree, made once per process.
const fs::path& SuitePath() {
  static const fs::path path = [] {
    const fs::path root = fs::temp_directory_path() / ("irl_suite_fuzz_" + std::to_string(getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "suites");
    const fs::path data = irl::test_support::TestDataDir();
    fs::create_directory_symlink(data / "scenarios", root / "scenarios");
    for (const auto& e : fs::directory_iterator(data / "suites")) {
      fs::create_symlink(e.path(), root / "suites" / e.path().filename());
    }
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("irl_suite_fuzz_" + std::to_string(getpid())), ec);
    });
    return root / "suites" / "fuzz.json";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const fs::path& path = SuitePath();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
  }
  try {
    const irl::runner::Suite s = irl::runner::ReadSuite(path.string(), irl::test_support::AssetsDir());
    if (s.entries.size() > irl::runner::kMaxSuiteEntries) irl::fuzz::Bug("too many entries accepted");
  } catch (const irl::runner::InputError& e) {
    irl::fuzz::CheckMessage(e.what());
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
  if (size <= 64) {
    try {
      const irl::runner::ShardSpec shard = irl::runner::ParseShard(text);
      if (shard.index < 1 || shard.index > shard.count || shard.count > 10000) {
        irl::fuzz::Bug("accepted shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count));
      }
    } catch (const irl::runner::InputError&) {
      // Its message quotes the argument's raw bytes (not always UTF-8; reported, not checked).
    } catch (const std::exception& e) {
      irl::fuzz::Bug(std::string("unexpected exception from ParseShard: ") + e.what());
    }
  }
  return 0;
}
