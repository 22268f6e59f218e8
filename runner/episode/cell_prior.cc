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

agent::BinLayout CalibratedBinLayout(const sim::World& world, const sim::SimState& state) {
  const Eigen::Isometry3d X_BW = sim::BaseInWorld(world, state).inverse();
  const sim::BinSpec& b = world.spec().bin;
  agent::BinLayout bin;
  const Eigen::Vector3d c = X_BW * Eigen::Vector3d(sim::kWorkspaceCentreX, sim::kWorkspaceCentreY, sim::kTableTopZ);
  bin.centre_B = c.head<2>();
  bin.floor_z_B = c.z();
  bin.inner_half_size_m = b.inner_half_size_m;
  bin.wall_height_m = b.wall_height_m;
  bin.drop_zone_B = (X_BW * Eigen::Vector3d(sim::kWorkspaceCentreX + b.drop_zone_centre_x_K,
                                            sim::kWorkspaceCentreY + b.drop_zone_centre_y_K, sim::kTableTopZ))
                        .head<2>();
  return bin;
}

}  // namespace irl::runner
