// report.html of a suite (`irlbench suite`, `irlbench merge`): one self-contained static page
// (inline CSS and SVG, no network, no script).
//
// Element ids the browser test (tests/reports/browser_test.sh) and scripts rely on:
//   #outcome, table#totals, table#entries, table#failed-thresholds, svg#plot-thresholds,
//   svg#plot-grasp-rate.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::reports::html {

// The page of a suite's result.json. episodes: (entry name, that entry's episode result.json)
// for the entries that ran; episode_href(name): the link to an entry's report.html relative
// to the suite page (empty string = no link). replay_href(name), optional: the link to a
// failed entry's replay page (empty or unset = the failed entry links to its report only,
// whose own page links to the replay).
std::string SuiteReportHtml(const nlohmann::json& suite_result,
                            const std::vector<std::pair<std::string, nlohmann::json>>& episodes,
                            std::function<std::string(const std::string& name)> episode_href,
                            std::function<std::string(const std::string& name)> replay_href = nullptr);

}  // namespace irl::reports::html
