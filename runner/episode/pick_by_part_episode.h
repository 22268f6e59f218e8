// A pick-by-part episode (scenario task.type "pick_by_part", the smoke task): the grasping
// agent and one scripted operator who asks it to pick an object by a named part, in the loop
// of DESIGN.md §1 (episode_loop.h). result.json holds the headline metrics, the transcript
// and the grasps with their region-level outcome against the task's authorised and
// prohibited parts.
#pragma once

#include "runner/episode/episode.h"

namespace irl::runner {

EpisodeOutput RunPickByPartEpisode(const Scenario& scenario, const RunOptions& options);

}  // namespace irl::runner
