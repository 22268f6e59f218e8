// Test helper: renders report pages from result.json files (fixtures or real runs).
//   render_report_fixture episode RESULT.json OUT.html [REPLAY_HREF]
//   render_report_fixture suite SUITE_RESULT.json OUT.html [NAME=EPISODE_RESULT.json ...]
// In the suite page, an entry NAME given here links to NAME/report.html and, when failed,
// NAME/replay.html; the others have no link.
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/html_report.h"

namespace {

nlohmann::json Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

void Save(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: " << argv[0] << " episode RESULT.json OUT.html [REPLAY_HREF]\n"
              << "       " << argv[0] << " suite SUITE_RESULT.json OUT.html [NAME=RESULT.json ...]\n";
    return 2;
  }
  try {
    const std::string mode = argv[1];
    const nlohmann::json result = Load(argv[2]);
    if (mode == "episode") {
      Save(argv[3], irl::reports::EpisodeReportHtml(result, argc > 4 ? argv[4] : ""));
    } else if (mode == "suite") {
      std::vector<std::pair<std::string, nlohmann::json>> episodes;
      for (int i = 4; i < argc; ++i) {
        const std::string a = argv[i];
        const auto eq = a.find('=');
        if (eq == std::string::npos) throw std::runtime_error("expected NAME=RESULT.json, found " + a);
        episodes.emplace_back(a.substr(0, eq), Load(a.substr(eq + 1)));
      }
      std::set<std::string> ran;
      for (const auto& e : episodes) ran.insert(e.first);
      auto href = [&ran](const std::string& file) {
        return [&ran, file](const std::string& n) { return ran.count(n) ? n + "/" + file : std::string(); };
      };
      Save(argv[3], irl::reports::SuiteReportHtml(result, episodes, href("report.html"), href("replay.html")));
    } else {
      throw std::runtime_error("unknown mode " + mode);
    }
  } catch (const std::exception& e) {
    std::cerr << "render_report_fixture: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
