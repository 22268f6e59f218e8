// Helpers of the scenario reader tests (runner/input/scenario.h): fixtures of
// tests/data/scenarios/ and the InputError they must raise.
#pragma once

#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "runner/input/input_error.h"
#include "runner/input/scenario.h"
#include "tests/support/build_paths.h"

namespace irl::runner::scenario_test {

inline std::string DataDir() { return irl::test_support::TestDataDir(); }
inline std::string ScenarioPath(const std::string& name) { return DataDir() + "/scenarios/" + name; }

// Reads `path` expecting an InputError; fails the test if none (or another exception) is thrown.
inline InputError ReadExpectingError(const std::string& path, const std::string& assets_dir) {
  try {
    ReadScenario(path, assets_dir);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << ": expected an InputError, none was thrown";
  return InputError(path, "<no error>", "<no error>");
}

// The fixture tests/data/scenarios/<fixture> fails with exactly `key`, and what() names the file
// and contains every word of `words`.
inline void ExpectScenarioError(const std::string& fixture, const std::string& key,
                         std::initializer_list<std::string> words) {
  const std::string path = ScenarioPath(fixture);
  const InputError e = ReadExpectingError(path, DataDir());
  const std::string what = e.what();
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_EQ(e.file(), path) << what;
  EXPECT_NE(what.find(path), std::string::npos) << what;
  for (const std::string& w : words) {
    EXPECT_NE(what.find(w), std::string::npos) << "missing `" << w << "` in: " << what;
  }
}

}  // namespace irl::runner::scenario_test
