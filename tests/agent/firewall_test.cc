// The agent/simulator firewall (DESIGN.md §2): no file under agent/, in any of its folders,
// includes MuJoCo, OSMesa or GL, and its project includes are agent/ or sim/io/ only (never
// another sim/ header, runner/, operators/ or reports/); no CMake file of agent/ links the
// simulator, the runner, the operators or the reports.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;

// The rooms of agent/ (DESIGN.md §2). Each must exist and hold scanned files, so that a moved
// or renamed room is not silently left out; a new room is scanned without being listed.
constexpr const char* kRooms[] = {"bt",       "cognition", "geometry", "knowledge", "language",
                                  "learning", "memory",    "motion",   "perception"};

// The first path component below agent/ ("" for a file directly in agent/).
std::string RoomOf(const fs::path& agent_dir, const fs::path& file) {
  const fs::path rel = fs::relative(file, agent_dir);
  return rel.has_parent_path() ? rel.begin()->string() : std::string();
}

TEST(Firewall, AgentIncludesNoSimulatorHeader) {
  const fs::path agent_dir = fs::path(irl::test_support::SourceDir()) / "agent";
  ASSERT_TRUE(fs::is_directory(agent_dir));
  const std::regex include_re(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::map<std::string, int> files_per_room;
  for (const auto& e : fs::recursive_directory_iterator(agent_dir)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cc" && ext != ".hpp" && ext != ".cpp" && ext != ".txt") continue;
    ++files_per_room[RoomOf(agent_dir, e.path())];
    std::ifstream in(e.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      std::smatch m;
      if (ext != ".txt" && std::regex_search(line, m, include_re)) {
        const bool quoted = m[1] == "\"";
        const std::string header = m[2];
        const bool simulator = header.rfind("mujoco", 0) == 0 || header.find("osmesa") != std::string::npos ||
                               header.find("GL/") == 0 ||
                               (header.rfind("sim/", 0) == 0 && header.rfind("sim/io/", 0) != 0);
        EXPECT_FALSE(simulator) << e.path() << ":" << n << " includes " << header;
        if (quoted) {  // a project header: the agent's own or the agent/simulator contract
          EXPECT_TRUE(header.rfind("agent/", 0) == 0 || header.rfind("sim/io/", 0) == 0)
              << e.path() << ":" << n << " includes " << header;
        }
      }
      if (ext == ".txt") {  // CMake: the agent's libraries link none of these
        for (const char* banned : {"mujoco", "irl_sim", "OSMESA", "irl_runner", "irl_operators", "irl_reports"}) {
          EXPECT_EQ(line.find(banned), std::string::npos) << e.path() << ":" << n << " names " << banned;
        }
      }
    }
  }
  for (const char* room : kRooms) {
    EXPECT_TRUE(fs::is_directory(agent_dir / room)) << "agent/" << room << " is missing";
    EXPECT_GT(files_per_room[room], 0) << "no source file scanned in agent/" << room;
  }
  // Every folder of agent/ is scanned: each immediate subdirectory holds scanned files.
  for (const auto& e : fs::directory_iterator(agent_dir)) {
    if (!e.is_directory()) continue;
    EXPECT_GT(files_per_room[e.path().filename().string()], 0) << e.path() << " holds no scanned file";
  }
  EXPECT_GT(files_per_room[""], 0);  // agent.h, agent.cc, CMakeLists.txt
}

}  // namespace
