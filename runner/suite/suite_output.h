// What a suite run and a merge of its shards both write and print: the summary on stdout and
// the suite page (report.html) from the folder's result.json and its episodes' results.
#pragma once

#include <filesystem>
#include <string>

#include "runner/suite/suite_result.h"

namespace irl::runner {

// "%.1f".
std::string OneDecimal(double v);

// The whole file, or "" when it cannot be read.
std::string Slurp(const std::filesystem::path& p);

// "suite: passed" (or FAILED), the per-entry summary, the wall time and where the outputs are.
void PrintSummary(const SuiteResult& r, const std::filesystem::path& out, double wall_s, const char* what);

// DIR/report.html: the suite page, linking each episode's own report and, for a failed
// episode, its replay page (both written by the episode's `irlbench run`).
void WriteSuiteReport(const std::filesystem::path& out, const std::string& result_json);

}  // namespace irl::runner
