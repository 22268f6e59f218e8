// Test helper: renders report pages from result.json files (fixtures or real runs).
//   render_report_fixture episode RESULT.json OUT.html [REPLAY_HREF]
//   render_report_fixture suite SUITE_RESULT.json OUT.html [NAME=EPISODE_RESULT.json ...]
//   render_report_fixture protocol RESULT.json OUT.html [TIMING.json]
//   render_report_fixture suite-out SUITE_OUT/result.json OUT.html
// In the suite page, an entry NAME given here links to NAME/report.html and, when failed,
// NAME/replay.html; the others have no link. suite-out renders a suite's --out folder as
// `irlbench suite` does: each entry's SUITE_OUT/episodes/NAME/result.json, linked to its
// report.html and replay.html when they exist.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/html/episode_report.h"
#include "reports/html/protocol_report.h"
#include "reports/html/suite_report.h"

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
              << "       " << argv[0] << " suite SUITE_RESULT.json OUT.html [NAME=RESULT.json ...]\n"
              << "       " << argv[0] << " protocol RESULT.json OUT.html [TIMING.json]\n"
              << "       " << argv[0] << " suite-out SUITE_OUT/result.json OUT.html\n";
    return 2;
  }
  try {
    const std::string mode = argv[1];
    const nlohmann::json result = Load(argv[2]);
    if (mode == "episode") {
      Save(argv[3], irl::reports::html::EpisodeReportHtml(result, argc > 4 ? argv[4] : ""));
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
      Save(argv[3], irl::reports::html::SuiteReportHtml(result, episodes, href("report.html"), href("replay.html")));
    } else if (mode == "protocol") {
      Save(argv[3], irl::reports::html::ProtocolReportHtml(result, argc > 4 ? Load(argv[4]) : nlohmann::json()));
    } else if (mode == "suite-out") {
      namespace fs = std::filesystem;
      const fs::path dir = fs::path(argv[2]).parent_path();
      std::vector<std::pair<std::string, nlohmann::json>> episodes;
      for (const auto& e : result.value("entries", nlohmann::json::array())) {
        const std::string name = e.value("name", "");
        const fs::path file = dir / "episodes" / name / "result.json";
        episodes.emplace_back(name, fs::exists(file) ? Load(file.string()) : nlohmann::json(nullptr));
      }
      auto href = [&dir](const std::string& file) {
        return [&dir, file](const std::string& n) {
          return fs::exists(dir / "episodes" / n / file) ? "episodes/" + n + "/" + file : std::string();
        };
      };
      Save(argv[3], irl::reports::html::SuiteReportHtml(result, episodes, href("report.html"), href("replay.html")));
    } else {
      throw std::runtime_error("unknown mode " + mode);
    }
  } catch (const std::exception& e) {
    std::cerr << "render_report_fixture: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
