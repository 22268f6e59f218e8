// Reads the people of an interaction scenario (README "Interaction scenarios"): the keys
// "agent" (prior knowledge: the people the robot knows), "operators" and "script".
// Throws InputError naming the file, the key path and what was expected.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "agent/cognition/trust_gate.h"
#include "operators/interaction_spec.h"
#include "runner/input/json_reader.h"
#include "sim/world_spec.h"

namespace irl::runner {

inline constexpr std::size_t kMaxOperators = 8;
inline constexpr std::size_t kMaxScriptSteps = 200;

// root: the scenario's top-level reader; words: object id -> word (world.objects[].word).
// stock: the ids of world objects marked "stock" (they may share a word with another object).
operators::InteractionSpec ReadInteraction(const JsonReader& root, const std::vector<sim::ObjectInstance>& objects,
                                           const std::map<std::string, std::string>& words,
                                           const std::vector<std::string>& stock = {}, bool bin_cell = false);

// The agent's act-or-ask configuration ("agent": {"trust": {...}}, agent/cognition/trust_gate.h):
// "method", "schedule" [{"from_decision", "threshold"}], "calibration_views", "trustnet_epochs",
// "retrain_tuples", "retrain_epochs", "failed_grasp_weight".
agent::cognition::TrustConfig ReadTrustConfig(const JsonReader& r);

}  // namespace irl::runner
