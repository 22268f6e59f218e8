// Recorded hashes of results that must not drift from one machine to the next: the thesis
// scenario and the short protocols. A test hashes the result it just computed (FNV-1a 64 of the
// JSON text) and compares it with tests/data/determinism/<key>.json, which also names the CPU
// and the kernels it was recorded with (agent/learning/cpu_kernels.h).
//
// - Same hash: nothing to say.
// - Different hash on the same kernels and BLAS: the test fails, naming both hashes and both
//   CPUs. Either behaviour changed (then re-record on purpose: scripts/record_hashes.sh, and say
//   so in the commit) or the pinning missed something on this machine (say so in an issue).
// - Different hash with a different BLAS library behind libblas.so.3 (which the process
//   cannot pin) or on a CPU without AVX2: a warning only, since the networks are then expected
//   to round differently.
//
// IRL_RECORD_HASHES=1 writes the file instead of comparing (scripts/record_hashes.sh).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "agent/learning/cpu_kernels.h"
#include "sim/hash.h"
#include "tests/support/build_paths.h"

namespace irl::runner::test_support {

inline std::string RecordedHashPath(const std::string& key) {
  return std::string(irl::test_support::SourceDir()) + "/tests/data/determinism/" + key + ".json";
}

inline void ExpectRecordedHash(const std::string& key, const std::string& text) {
  const std::string hash = sim::HashHex(sim::Fnv1a64(text.data(), text.size()));
  const agent::learning::CpuKernelInfo k = agent::learning::DescribeCpuKernels();
  const nlohmann::json here = {{"cpu", k.cpu_model},
                               {"aten_capability", k.aten_capability},
                               {"dnnl_max_isa", k.dnnl_max_isa},
                               {"blas", k.blas_library}};
  const std::string path = RecordedHashPath(key);
  const char* record = std::getenv("IRL_RECORD_HASHES");
  if (record != nullptr && std::strcmp(record, "1") == 0) {
    nlohmann::json out = {{"key", key}, {"fnv1a64", hash}, {"recorded_with", here}};
    std::ofstream(path) << out.dump(2) << "\n";
    std::cout << "recorded " << key << " = " << hash << " in " << path << "\n";
    return;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path << ": no recorded hash for " << key << " (this run: " << hash
                         << "); record it with scripts/record_hashes.sh";
  const nlohmann::json rec = nlohmann::json::parse(in);
  const std::string want = rec.at("fnv1a64").get<std::string>();
  if (hash == want) return;
  const nlohmann::json& then = rec.at("recorded_with");
  std::ostringstream why;
  why << key << ": result hash " << hash << " here, " << want << " recorded in " << path << ".\n  here:     "
      << here.dump() << "\n  recorded: " << then.dump();
  if (then.value("blas", "") != k.blas_library || then.value("aten_capability", "") != k.aten_capability) {
    std::cout << "WARNING (not a failure): " << why.str()
              << "\n  the BLAS library or the CPU's vector kernels differ (the BLAS cannot be pinned from "
                 "inside the process, a CPU without AVX2 gets the scalar kernels): the trained networks are "
                 "expected to round differently.\n";
    return;
  }
  ADD_FAILURE() << why.str()
                << "\n  Same kernels and BLAS: either behaviour changed (re-record on purpose with "
                   "scripts/record_hashes.sh) or the results drift on this machine.";
}

}  // namespace irl::runner::test_support
