// Reads the people of an interaction scenario (README "Interaction scenarios"): the keys
// "agent" (prior knowledge: the people the robot knows), "operators" and "script".
// Throws InputError naming the file, the key path and what was expected.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "operators/interaction_spec.h"
#include "runner/json_reader.h"
#include "sim/world_spec.h"

namespace irl::runner {

inline constexpr std::size_t kMaxOperators = 8;
inline constexpr std::size_t kMaxScriptSteps = 200;

// root: the scenario's top-level reader; words: object id -> word (world.objects[].word).
operators::InteractionSpec ReadInteraction(const JsonReader& root, const std::vector<sim::ObjectInstance>& objects,
                                           const std::map<std::string, std::string>& words);

}  // namespace irl::runner
