// report.html of a protocol (`irlbench protocol`): one self-contained static page (inline CSS
// and SVG, no network, no script) of a protocol's result.json ("kind": "protocol",
// runner/protocols/protocol.h) and its timing.json.
//
// Element ids: #outcome, table#thesis-table-<table> (ours beside the thesis, one per thesis
// table), table#thresholds, ul#notes, table#metrics, table#cells + svg#plot-cells,
// table#attempts (the failed grasp attempts), table#timing (training and wall time per cell),
// and, when `pictures` holds any (one array per cell, ProtocolOutput::pictures), section#s-pictures:
// per cell the pictures of one success and of the first failure (decision_figures.h).
// A trust protocol (result.json "trust_protocol", runner/protocols/protocol_trust.h) adds
// section#s-trust-protocol: table#trust-table (table A.2's columns per method, the thesis's
// figures under each, extra ms from timing.json "trust"), table#trust-subsets (decisions,
// wrong, AUROC per subset), svg#plot-sfpr (grasp success among acted decisions vs FPR, one
// line per method), table#trust-decisions (every decision, folded), then the trust section of
// metrics.trust as on the episode page: table#trust, svg#plot-roc (every method),
// svg#plot-tau-<method> (good vs wrong, thesis figure 7.2), svg#plot-reliability-<method>.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace irl::reports::html {

std::string ProtocolReportHtml(const nlohmann::json& result, const nlohmann::json& timing,
                               const nlohmann::json& pictures = nullptr);

}  // namespace irl::reports::html
