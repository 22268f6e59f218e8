// One dialogue scenario (scenarios/dialogue/<file>) run end to end with the checkout's assets,
// no recording: the episode's result, agent state and thresholds.
#pragma once

#include <string>

#include "runner/episode/episode.h"

namespace irl::test_support {

runner::EpisodeOutput RunDialogue(const std::string& file);

}  // namespace irl::test_support
