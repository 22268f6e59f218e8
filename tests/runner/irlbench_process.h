// Test helper: runs the built irlbench binary and captures its exit code and output.
#pragma once

#include <sys/wait.h>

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

}  // namespace irl::runner::test_support
