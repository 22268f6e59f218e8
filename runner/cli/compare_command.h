// `irlbench compare BASE NEW [--out DIR] [--tolerance FILE] [--expect-identical]` (docs/compare.md).
// Exit 0: nothing regressed beyond tolerance (and, with --expect-identical, byte-identical);
// 1: something did; 2: bad input (nothing written).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace irl::runner {

struct CompareCliArgs {
  std::string base_dir;
  std::string new_dir;
  std::string out_dir;         // "" = print the summary only
  std::string tolerance_file;  // "" = defaults (exact; rates within noise)
  bool expect_identical = false;
  bool quiet = false;          // only the last summary line
};

// Registers the subcommand on app; the parsed values land in *args (which must outlive app).
CLI::App* AddCompareCommand(CLI::App& app, CompareCliArgs* args);

// Runs the comparison, writes DIR/compare.json, compare.html, junit.xml (atomically) and prints
// the summary. Returns the exit code; bad input prints "error: FILE: KEY: ..." and returns 2.
int RunCompareCommand(const CompareCliArgs& args);

}  // namespace irl::runner
