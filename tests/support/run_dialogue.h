// One dialogue scenario (scenarios/dialogue/<file>) run end to end with the checkout's assets,
// no recording: the episode's result, agent state and thresholds. With a state: started from
// it, taught being what the episode that saved it taught (EpisodeOutput::taught).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "runner/episode/episode.h"

namespace irl::test_support {

runner::EpisodeOutput RunDialogue(const std::string& file, const nlohmann::json& state = nullptr,
                                  const std::optional<runner::ScriptKnowledge>& taught = std::nullopt);

}  // namespace irl::test_support
