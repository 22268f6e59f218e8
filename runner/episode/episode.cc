#include "runner/episode/episode.h"

#include "runner/episode/interaction_episode.h"
#include "runner/episode/pick_by_part_episode.h"

namespace irl::runner {

EpisodeOutput RunEpisode(const Scenario& sc, const RunOptions& options) {
  if (sc.interaction) return RunInteractionEpisode(sc, options);
  return RunPickByPartEpisode(sc, options);
}

}  // namespace irl::runner
