// The bin cell for tests: a World with the bin (sim/world_spec.h), the arm at the agent's
// observation pose and a heap of library parts dropped from the seeded poses of sim::HeapDrop
// and settled. (A test may link the simulator; agent code under test sees only frames, its own
// kinematics and the calibrations.)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/agent.h"
#include "agent/geometry/kinematics.h"
#include "agent/motion/bin_layout.h"
#include "runner/input/object_library.h"
#include "sim/ground_truth.h"
#include "sim/heap.h"
#include "sim/state_edit.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::sim::testing {

inline WorldSpec BinSpecWithHeap(const std::vector<std::string>& models, std::uint64_t seed,
                                 const io::JointVector& initial_joints) {
  const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  std::vector<ObjectModel> parts;
  for (const std::string& m : models) parts.push_back(lib.Load(m));
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  spec.cell = CellKind::kBin;
  spec.objects = HeapDrop(parts, seed);
  spec.initial_joints = initial_joints;
  spec.seed = seed;
  return spec;
}

inline std::string UrdfPath() { return irl::test_support::AssetsDir() + "/robot/ur10e.urdf"; }

inline io::JointVector ObservationJoints() {
  agent::AgentConfig config;
  config.urdf_path = UrdfPath();
  const agent::geometry::RobotModel robot(config.urdf_path);
  return agent::ObservationPose(robot, config);
}

// The agent's calibration of the bin from the world's layout (B = W shifted to the base).
inline agent::BinLayout CalibratedBin(const World& world, const SimState& state) {
  const Eigen::Isometry3d X_BW = BaseInWorld(world, state).inverse();
  const BinSpec& b = world.spec().bin;
  agent::BinLayout bin;
  const Eigen::Vector3d c = X_BW * Eigen::Vector3d(kWorkspaceCentreX, kWorkspaceCentreY, kTableTopZ);
  bin.centre_B = c.head<2>();
  bin.floor_z_B = c.z();
  bin.inner_half_size_m = b.inner_half_size_m;
  bin.wall_height_m = b.wall_height_m;
  bin.drop_zone_B = (X_BW * Eigen::Vector3d(kWorkspaceCentreX + b.drop_zone_centre_x_K,
                                            kWorkspaceCentreY + b.drop_zone_centre_y_K, kTableTopZ))
                        .head<2>();
  return bin;
}

struct BinCell {
  std::unique_ptr<const World> world;
  std::unique_ptr<SimState> state;
  SettleResult settle;

  BinCell(const std::vector<std::string>& models, std::uint64_t seed) {
    world = World::Create(BinSpecWithHeap(models, seed, ObservationJoints()));
    state = std::make_unique<SimState>(*world);
    settle = SettleObjects(*world, *state);
    RefreshKinematics(*world, *state);
  }
  io::Observation Observe() const {
    io::Observation obs;
    obs.time_s = state->data()->time;
    obs.tick = state->tick;
    obs.joints = ReadJoints(*world, *state);
    return obs;
  }
};

}  // namespace irl::sim::testing
