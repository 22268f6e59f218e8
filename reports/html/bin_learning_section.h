// The learning curves of a bin-picking protocol (thesis 4.2) on its report page.
#pragma once

#include <string>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// section#s-bin-learning, from metrics.bin_picking (runner/protocols/protocol_bin.h): for every
// push reward and seed, svg#plot-bin-completion (the completion rate over training moves, the
// greedy test's completion at the end of training as a marker) and svg#plot-bin-grasp (grasp
// success and pushes followed by a successful grasp over training moves), with the published
// figures of "reference_marks" beside them: the thesis's 82 % after 2000 moves as a marker at
// 2000 moves, VPG's 82.7 % completion and 60.9 % push-then-grasp as horizontal lines. Empty
// when the metrics have no bin_picking section.
std::string BinLearningSection(const Json& metrics);

}  // namespace irl::reports::html
