// Shared by the fuzzers: what counts as a bug beyond a crash or a sanitizer report.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

namespace irl::fuzz {

// Reports a finding and aborts, so that libFuzzer stores the input as a crash.
[[noreturn]] inline void Bug(const std::string& what) {
  std::fprintf(stderr, "FUZZ BUG: %s\n", what.c_str());
  std::abort();
}

// An error message must be printable and embeddable in a JSON report (suite results,
// junit.xml): nlohmann::json refuses to serialise invalid UTF-8, so check that it can.
inline void CheckMessage(const char* what) {
  const std::string message = what;
  if (message.empty()) Bug("empty error message");
  try {
    (void)nlohmann::json(message).dump();
  } catch (const std::exception& e) {
    Bug("error message is not valid UTF-8 (" + std::string(e.what()) + "): " + message);
  }
}

}  // namespace irl::fuzz
