// The agent/simulator firewall (DESIGN.md §2): nothing under agent/ includes MuJoCo, OSMesa
// or a sim/ header other than sim/io/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;

TEST(Firewall, AgentIncludesNoSimulatorHeader) {
  const fs::path agent_dir = fs::path(irl::test_support::SourceDir()) / "agent";
  ASSERT_TRUE(fs::is_directory(agent_dir));
  const std::regex include_re(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(agent_dir)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cc" && ext != ".hpp" && ext != ".cpp" && ext != ".txt") continue;
    ++files;
    std::ifstream in(e.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      std::smatch m;
      if (ext != ".txt" && std::regex_search(line, m, include_re)) {
        const std::string header = m[1];
        const bool simulator = header.rfind("mujoco", 0) == 0 || header.find("osmesa") != std::string::npos ||
                               header.find("GL/") == 0 ||
                               (header.rfind("sim/", 0) == 0 && header.rfind("sim/io/", 0) != 0);
        EXPECT_FALSE(simulator) << e.path() << ":" << n << " includes " << header;
      }
      if (ext == ".txt") {  // CMake: irl_agent must not link MuJoCo or irl_sim
        EXPECT_EQ(line.find("mujoco"), std::string::npos) << e.path() << ":" << n;
        EXPECT_EQ(line.find("irl_sim"), std::string::npos) << e.path() << ":" << n;
        EXPECT_EQ(line.find("OSMESA"), std::string::npos) << e.path() << ":" << n;
      }
    }
  }
  EXPECT_GT(files, 5);
}

}  // namespace
