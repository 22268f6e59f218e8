// Training examples as bytes, for the agent's dataset in its perceptual memory (in the
// uncertainty-aware pickup, an uncertain prediction adds the new demonstration to the dataset
// and the network is retrained on all of them, also in a later episode started from a saved
// state).
//
// Layout (little endian): "IRLX" magic, u32 version (1), u32 size n, then n*n shape bytes
// (0 or 1, row-major, row 0 = top), then n*n label bytes (int8 in {-1, 0, 1}), then the f64
// metres_per_px of the shape. An example without labels (an executed-grasp outcome keeps only
// what the agent saw) stores labels as all 0.
#pragma once

#include <string>

#include "agent/learning/affordance_learner.h"

namespace irl::agent::learning {

std::string EncodeExample(const TrainingExample& example);
// Throws std::runtime_error naming what is wrong (magic, version, size, length, a value).
TrainingExample DecodeExample(const std::string& bytes);

}  // namespace irl::agent::learning
