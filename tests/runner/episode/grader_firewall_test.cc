// The graders' firewall (DESIGN.md §2, runner/episode/): graders judge the agent from the world
// and the scenario's script, never with the agent's own code. A source scan: nothing under
// runner/ includes the agent's language parser, the question oracle includes nothing of the
// agent, the agent's knowledge report is only copied into result.json (its own view), and no
// task kind reads an action from the agent's trace (the grasp watch starts from commands).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/build_paths.h"

namespace {
namespace fs = std::filesystem;

struct Line {
  std::string file;
  int number = 0;
  std::string text;
};

std::vector<Line> SourceLines(const fs::path& dir) {
  std::vector<Line> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
    std::ifstream in(e.path());
    int n = 0;
    for (std::string line; std::getline(in, line);) out.push_back({e.path().string(), ++n, line});
  }
  return out;
}

const std::regex kInclude(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");

TEST(GraderFirewall, NothingInRunnerIncludesTheAgentsParser) {
  const std::vector<Line> lines = SourceLines(fs::path(irl::test_support::SourceDir()) / "runner");
  ASSERT_GT(lines.size(), 1000u);
  for (const Line& l : lines) {
    std::smatch m;
    if (!std::regex_search(l.text, m, kInclude)) continue;
    EXPECT_NE(m[1].str().rfind("agent/language/", 0), 0u) << l.file << ":" << l.number << " includes " << m[1];
  }
}

TEST(GraderFirewall, TheQuestionOracleIncludesNothingOfTheAgent) {
  const fs::path episode = fs::path(irl::test_support::SourceDir()) / "runner" / "episode";
  for (const char* name : {"question_oracle.h", "question_oracle.cc"}) {
    std::ifstream in(episode / name);
    ASSERT_TRUE(in) << name;
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      std::smatch m;
      if (std::regex_search(line, m, kInclude)) EXPECT_NE(m[1].str().rfind("agent/", 0), 0u) << name << ":" << n << " includes " << m[1];
      EXPECT_EQ(line.find("KnowledgeReport"), std::string::npos) << name << ":" << n;
      EXPECT_EQ(line.find("Parse("), std::string::npos) << name << ":" << n;
    }
  }
}

TEST(GraderFirewall, TheKnowledgeReportIsOnlyCopiedIntoTheResult) {
  int copies = 0;
  for (const Line& l : SourceLines(fs::path(irl::test_support::SourceDir()) / "runner")) {
    if (l.text.find("KnowledgeReport") == std::string::npos) continue;
    const bool copy = l.text.find("{\"knowledge\", agent.KnowledgeReport()}") != std::string::npos;
    EXPECT_TRUE(copy) << l.file << ":" << l.number << " reads the agent's knowledge report: " << l.text;
    copies += copy;
  }
  EXPECT_EQ(copies, 1);
}

// The agent's decision intermediates serve the replay page's pictures only: one call under
// runner/, in the interaction kind's picture hook.
TEST(GraderFirewall, TheAgentsDecisionIntermediatesOnlyFeedThePictures) {
  std::vector<Line> uses;
  for (const Line& l : SourceLines(fs::path(irl::test_support::SourceDir()) / "runner")) {
    if (l.text.find("LastDecisionIntermediates") != std::string::npos) uses.push_back(l);
  }
  ASSERT_EQ(uses.size(), 1u);
  EXPECT_EQ(fs::path(uses[0].file).filename(), "interaction_episode.cc");
  std::ifstream in(uses[0].file);
  std::string before;
  for (int n = 1; n < uses[0].number && std::getline(in, before);) ++n;
  EXPECT_NE(before.find("void PictureDecision("), std::string::npos) << "the call is not the first line of PictureDecision";
}

TEST(GraderFirewall, NoTaskKindReadsAnActionFromTheAgentsTrace) {
  const fs::path episode = fs::path(irl::test_support::SourceDir()) / "runner" / "episode";
  for (const char* name : {"episode_loop.cc", "interaction_episode.cc", "pick_by_part_episode.cc"}) {
    std::ifstream in(episode / name);
    ASSERT_TRUE(in) << name;
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      EXPECT_EQ(line.find("\"action\""), std::string::npos) << name << ":" << n << ": " << line;
    }
  }
}

}  // namespace
