// An interaction episode's act-or-ask decisions (result.json "trust_decisions" and
// "decisions", written by runner/episode/decision_log.h), on the episode page.
#pragma once

#include <string>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// section#s-decisions: table#decision-blocks (the active-learning table per block, thesis
// figures 7.6 / B.21, a block with a missed alarm marked fail), svg#plot-blocks (questions,
// false and missed alarms per block) and table#decisions (every decision, folded). Empty when
// the result has no block.
std::string DecisionsSection(const Json& result);

}  // namespace irl::reports::html
