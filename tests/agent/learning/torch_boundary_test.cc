// Where libtorch may be included (agent/learning/CMakeLists.txt): only files of agent/learning
// include it, directly or through a project header, so every public header stays torch-free;
// and every .cc file that includes it is compiled through torch_unit.cc, the translation unit
// that parses torch's headers for the affordance and trust networks, or is the bin Q-learner's
// own unit (bin_q_learner.cc).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;

struct Includes {
  bool torch = false;                // a direct <torch/...>, <ATen/...> or <c10/...>
  std::vector<std::string> project;  // quoted includes, paths from the checkout's root
};

// The includes of every .h and .cc file under the checkout's code folders, keyed by path
// from the checkout's root.
std::map<std::string, Includes> ScanSources() {
  const fs::path root = irl::test_support::SourceDir();
  const std::regex include_re(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::map<std::string, Includes> out;
  for (const char* folder : {"agent", "operators", "reports", "runner", "sim", "tests"}) {
    for (const auto& e : fs::recursive_directory_iterator(root / folder)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
      Includes& inc = out[fs::relative(e.path(), root).generic_string()];
      std::ifstream in(e.path());
      std::string line;
      std::smatch m;
      while (std::getline(in, line)) {
        if (!std::regex_search(line, m, include_re)) continue;
        const std::string header = m[2];
        if (m[1] == "\"") inc.project.push_back(header);
        else if (header.rfind("torch/", 0) == 0 || header.rfind("ATen/", 0) == 0 || header.rfind("c10/", 0) == 0)
          inc.torch = true;
      }
    }
  }
  return out;
}

bool InLearning(const std::string& path) { return path.rfind("agent/learning/", 0) == 0; }

TEST(TorchBoundary, OnlyFilesOfAgentLearningIncludeTorchAndTheyAreInTheTorchUnit) {
  const std::map<std::string, Includes> files = ScanSources();
  ASSERT_TRUE(files.count("agent/learning/torch_unit.cc"));
  // Files that include torch, directly or through project headers (to a fixed point).
  std::set<std::string> torch;
  for (const auto& [path, inc] : files)
    if (inc.torch) torch.insert(path);
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [path, inc] : files)
      for (const std::string& h : inc.project)
        if (torch.count(h) && torch.insert(path).second) grew = true;
  }
  EXPECT_TRUE(torch.count("agent/learning/affordance_model.cc"));
  EXPECT_TRUE(torch.count("agent/learning/trust_net.cc"));
  const std::vector<std::string>& unit = files.at("agent/learning/torch_unit.cc").project;
  for (const std::string& path : torch) {
    EXPECT_TRUE(InLearning(path)) << path << " includes torch (directly or through a header)";
    if (path.size() > 3 && path.compare(path.size() - 3, 3, ".cc") == 0 && path != "agent/learning/torch_unit.cc" &&
        path != "agent/learning/bin_q_learner.cc") {
      EXPECT_NE(std::find(unit.begin(), unit.end(), path), unit.end()) << path << " is not in torch_unit.cc";
    }
  }
}

}  // namespace
