// report.html of one episode (`irlbench run`): a self-contained static page (inline CSS and
// SVG, no network, no script), readable in any browser from file://.
//
// Element ids the browser test (tests/reports/browser_test.sh) and scripts rely on:
//   #outcome (badge, class passed|failed), #failure (when failed), table#thresholds,
//   table#metrics, table#questions, table#grasps, table#transcript, table#episode,
//   svg#plot-grasps, svg#plot-questions; when the result has the data: table#cells +
//   svg#plot-cells, table#trust + svg#plot-roc, svg#plot-tau-<method>,
//   svg#plot-reliability-<method>, table#requests (interaction episodes), table#decision-blocks;
//   a#replay-link when replay_href is not empty.
//
// Data read beyond the headline keys, when present (absent = section omitted):
//   metrics.questions_by_type / metrics.questions_oracle_min_by_type: {type: count};
//   cells (top level or in metrics): [{labels: {...}, n, grasp_in_authorised_rate, ...}];
//   trust (top level or in metrics): {method: {auroc, ..., roc, tau_histogram, reliability}}
//     (the forms reports/html/trust_section.h reads);
//   failure: {reason, tick, detail}.
// Nothing here throws on a malformed result: what cannot be read is shown as "n/a".
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace irl::reports::html {

// The page of one episode's result.json. replay_href: the episode's replay page relative to
// the report (e.g. "replay.html"); empty = no replay page (no link).
std::string EpisodeReportHtml(const nlohmann::json& result, const std::string& replay_href);

}  // namespace irl::reports::html
