// Test helper: runs the built irlbench binary and captures its exit code and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include "tests/support/build_paths.h"

namespace irl::runner::test_support {

struct CmdResult {
  int exit_code = -1;
  std::string output;  // stdout + stderr
};

// Runs `irlbench args` through the shell; -1 when it did not exit normally.
inline CmdResult Irlbench(const std::string& args) {
  const std::string cmd = std::string(irl::test_support::IrlbenchBin()) + " " + args + " 2>&1";
  CmdResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// A fresh scratch folder under the temporary directory, unique per process (CTest runs each
// test case as its own process, in parallel); removed if it existed, not created.
inline std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("irlbench_cli_test_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  return d;
}

// Runs irlbench with stdout and stderr kept apart (stderr through a temporary file).
struct SplitResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline SplitResult IrlbenchSplit(const std::string& args) {
  const std::filesystem::path err = TempDir("stderr.txt");
  const std::string cmd = std::string(irl::test_support::IrlbenchBin()) + " " + args + " 2>" + err.string();
  SplitResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = Slurp(err);
  std::filesystem::remove(err);
  return r;
}

}  // namespace irl::runner::test_support
