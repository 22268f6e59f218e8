#include "runner/suite/suite_output.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/html/suite_report.h"
#include "runner/output_dir.h"

namespace irl::runner {

namespace fs = std::filesystem;

std::string OneDecimal(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.1f", v);
  return b;
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void PrintSummary(const SuiteResult& r, const fs::path& out, double wall_s, const char* what) {
  std::cout << what << ": " << (r.all_passed() ? "passed" : "FAILED") << "\n"
            << SuiteSummaryText(r) << "wall time " << OneDecimal(wall_s) << " s\n"
            << "result: " << (out / "result.json").string() << ", junit: "
            << (out / "junit.xml").string() << "\n";
}

void WriteSuiteReport(const fs::path& out, const std::string& result_json) {
  const nlohmann::json suite = nlohmann::json::parse(result_json, nullptr, false);
  if (suite.is_discarded()) return;
  std::vector<std::pair<std::string, nlohmann::json>> episodes;
  for (const auto& e : suite.value("entries", nlohmann::json::array())) {
    const std::string name = e.value("name", "");
    const nlohmann::json ep =
        nlohmann::json::parse(Slurp(out / "episodes" / name / "result.json"), nullptr, false);
    episodes.emplace_back(name, ep.is_discarded() ? nlohmann::json(nullptr) : ep);
  }
  const auto link = [&out](const std::string& name, const char* file) {
    return fs::exists(out / "episodes" / name / file) ? "episodes/" + name + "/" + file : std::string();
  };
  WriteFileAtomic((out / "report.html").string(),
                  reports::html::SuiteReportHtml(
                      suite, episodes, [&](const std::string& n) { return link(n, "report.html"); },
                      [&](const std::string& n) { return link(n, "replay.html"); }));
}

}  // namespace irl::runner
