#include "runner/episode/cell_prior.h"

#include <Eigen/Geometry>

#include "sim/ground_truth.h"
#include "sim/world_spec.h"

namespace irl::runner {

agent::AgentConfig CalibratedCellConfig(const sim::World& world, const sim::SimState& state, std::uint64_t seed,
                                        const std::string& assets_dir) {
  agent::AgentConfig config;
  if (!assets_dir.empty()) config.urdf_path = assets_dir + "/robot/ur10e.urdf";
  const Eigen::Isometry3d X_WB = sim::BaseInWorld(world, state);
  const Eigen::Vector3d centre_B =
      X_WB.inverse() * Eigen::Vector3d(sim::kWorkspaceCentreX, sim::kWorkspaceCentreY, sim::kTableTopZ);
  config.table_z_B = centre_B.z();
  config.workspace_centre_B = centre_B;
  config.seed = seed;
  return config;
}

}  // namespace irl::runner
