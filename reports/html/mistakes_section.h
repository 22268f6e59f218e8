// An interaction episode's scripted mistakes and their repair (result.json "mistakes" and the
// metrics mistakes_injected, mistakes_repaired, wrong_knowledge_at_end, stop_halt_max_s, written
// by runner/episode/repair_grading.h), on the episode page beside the questions.
#pragma once

#include <string>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// section#s-mistakes: table#mistakes-summary (the four metrics) and table#mistakes (one row per
// mistake: kind, step, object, detail, when made, repaired, wrong knowledge at the end, the
// evidence). Empty when the result has no mistakes_injected metric.
std::string MistakesSection(const Json& result);

}  // namespace irl::reports::html
