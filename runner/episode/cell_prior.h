// The agent's prior knowledge of a calibrated cell, as every loop and grasp trial gives it: the
// table-top height and the workspace centre in the robot base frame B (from the simulated
// world's layout, as a calibration would measure them), the URDF and the agent's seed.
#pragma once

#include <cstdint>
#include <string>

#include "agent/agent.h"
#include "agent/motion/bin_layout.h"
#include "sim/world.h"

namespace irl::runner {

// urdf_path is assets_dir + "/robot/ur10e.urdf" when assets_dir is not empty.
agent::AgentConfig CalibratedCellConfig(const sim::World& world, const sim::SimState& state, std::uint64_t seed,
                                        const std::string& assets_dir = "");

// The agent's calibration of the bin cell's bin and drop zone (B = W shifted to the base), as
// a robot integrator would measure it.
agent::BinLayout CalibratedBinLayout(const sim::World& world, const sim::SimState& state);

}  // namespace irl::runner
