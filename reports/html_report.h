// report.html: one self-contained static page per run and per suite (inline CSS and SVG, no
// network, no script), readable in any browser from file://.
//
// Element ids the browser test (tests/reports/browser_test.sh) and scripts rely on:
//   episode page: #outcome (badge, class passed|failed), #failure (when failed),
//     table#thresholds, table#metrics, table#questions, table#grasps, table#transcript,
//     table#episode, svg#plot-grasps, svg#plot-questions; when the result has the data:
//     table#cells + svg#plot-cells, table#trust + svg#plot-roc, svg#plot-tau-<method>,
//     svg#plot-reliability-<method>; a#replay-link when replay_href is not empty.
//   suite page: #outcome, table#totals, table#entries, table#failed-thresholds,
//     svg#plot-thresholds, svg#plot-grasp-rate.
//
// Data read beyond the headline keys, when present (absent = section omitted):
//   metrics.questions_by_type / metrics.questions_oracle_min_by_type: {type: count};
//   cells (top level or in metrics): [{labels: {...}, n, grasp_in_authorised_rate, ...}];
//   trust (top level or in metrics): {method: {auroc, ..., roc, tau_histogram, reliability}}
//     with roc = [[fpr, tpr], ...] | [{fpr, tpr}, ...] | {fpr: [...], tpr: [...]},
//     tau_histogram = {edges: [...], counts: [...]} or {edges, counts_<name>: [...], ...},
//     reliability = [{confidence, accuracy, count}, ...] | {confidence: [...], accuracy: [...], count: [...]};
//   failure: {reason, tick, detail}.
// Nothing here throws on a malformed result: what cannot be read is shown as "n/a".
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::reports {

// The page of one episode's result.json. replay_href: the episode's replay page relative to
// the report (e.g. "replay.html"); empty = no replay page (no link).
std::string EpisodeReportHtml(const nlohmann::json& result, const std::string& replay_href);

// The page of a suite's result.json. episodes: (entry name, that entry's episode result.json)
// for the entries that ran; episode_href(name): the link to an entry's report.html relative
// to the suite page (empty string = no link). replay_href(name), optional: the link to a
// failed entry's replay page (empty or unset = the failed entry links to its report only,
// whose own page links to the replay).
std::string SuiteReportHtml(const nlohmann::json& suite_result,
                            const std::vector<std::pair<std::string, nlohmann::json>>& episodes,
                            std::function<std::string(const std::string& name)> episode_href,
                            std::function<std::string(const std::string& name)> replay_href = nullptr);

// The page of a protocol's result.json ("kind": "protocol", runner/protocol.h) and its
// timing.json: table#thesis-table-<table> (ours beside the thesis, one per thesis table),
// table#thresholds, ul#notes, table#metrics, table#cells + svg#plot-cells, table#attempts (the
// failed grasp attempts), table#timing (training and wall time per cell). A trust protocol
// (result.json "trust_protocol", runner/protocol_trust.h) adds section#s-trust-protocol:
// table#trust-table (table A.2's columns per method, the thesis's figures under each, extra ms
// from timing.json "trust"), table#trust-subsets (decisions, wrong, AUROC per subset),
// svg#plot-sfpr (grasp success among acted decisions vs FPR, one line per method),
// table#trust-decisions (every decision, folded), then the trust section of metrics.trust as on
// the episode page: table#trust, svg#plot-roc (every method), svg#plot-tau-<method> (good vs
// wrong, thesis figure 7.2), svg#plot-reliability-<method>.
std::string ProtocolReportHtml(const nlohmann::json& result, const nlohmann::json& timing);

// HTML-escapes text (& < > " ').
std::string HtmlEscape(const std::string& text);

}  // namespace irl::reports
