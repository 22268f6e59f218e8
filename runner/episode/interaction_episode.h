// An interaction episode (scenario task.type "interaction"): the IRL agent, the virtual
// operators and their script, in the loop of DESIGN.md §1. result.json holds the headline
// metrics, the transcript, every question with its impasse type and the oracle minimum,
// the knowledge learned, the skills as behaviour trees, the grasps with their region-level
// outcome and the hand-overs with their error.
#pragma once

#include "runner/episode/episode.h"

namespace irl::runner {

EpisodeOutput RunInteractionEpisode(const Scenario& scenario, const RunOptions& options);

}  // namespace irl::runner
