// libFuzzer target: compare::ReadTolerances (the tolerance file of `irlbench compare`,
// runner/compare/tolerance.h) on arbitrary bytes, written to a scratch file under $TMPDIR. An
// InputError is the expected outcome for bad input; any other exception, a crash or a
// sanitizer report is a bug, and so is an accepted rule the reader promises never to return.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "runner/compare/tolerance.h"
#include "runner/input/input_error.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

const std::string& ScratchFile() {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("irl_tolerance_fuzz_" + std::to_string(getpid()) + ".json"))
          .string();
  return path;
}

void CheckRule(const irl::runner::compare::ToleranceRule& r) {
  using Type = irl::runner::compare::ToleranceRule::Type;
  if (r.type == Type::kDefault) irl::fuzz::Bug("accepted a rule of type default from a file");
  if (r.type == Type::kAbsolute && !(std::isfinite(r.allowed) && r.allowed >= 0.0)) {
    irl::fuzz::Bug("accepted an absolute tolerance that is not finite and >= 0");
  }
  if (irl::runner::compare::DescribeRule(r).empty()) irl::fuzz::Bug("a rule without a description");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(ScratchFile(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const irl::runner::compare::Tolerances t = irl::runner::compare::ReadTolerances(ScratchFile());
    for (const auto& [name, rule] : t.metrics) {
      if (name.empty()) irl::fuzz::Bug("accepted an empty metric name");
      CheckRule(rule);
    }
    for (const auto& [entry, rules] : t.entries) {
      for (const auto& [name, rule] : rules) CheckRule(rule);
      (void)irl::runner::compare::FindTolerance(t, entry, "grasp_in_authorised_rate");
    }
  } catch (const irl::runner::InputError& e) {
    irl::fuzz::CheckMessage(e.what());
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
  return 0;
}
