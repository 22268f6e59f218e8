// What sim::World is built from: the cell's variable content, as plain data.
// Frame W: MuJoCo world (z up, floor at z = 0). Frame K: the workspace frame, origin at the
// centre of the 30 cm x 30 cm workspace on the table top, axes parallel to W.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/io/types.h"
#include "sim/object_model.h"

namespace irl::sim {

// Fixed cell geometry (metres, W frame).
inline constexpr double kTableTopZ = 0.75;          // table-top height
inline constexpr double kWorkspaceCentreX = 0.75;   // workspace centre in W
inline constexpr double kWorkspaceCentreY = 0.0;
inline constexpr double kWorkspaceHalfSize = 0.15;  // 30 cm x 30 cm (thesis 4.3.3-I)

struct ObjectInstance {
  std::string id;       // unique in the scenario, e.g. "screwdriver_1"
  ObjectModel model;    // resolved from the library
  double x = 0.0;       // position of O in K, m
  double y = 0.0;
  double yaw_deg = 0.0; // rotation of O about K's z axis, deg
};

struct RenderSpec {
  bool wrist = true;  // render the wrist RGB-D camera every tick
  bool scene = true;  // render the scene camera every tick
};

struct WorldSpec {
  std::string robot_mjcf_path;        // assets/robot/ur10e_2f85.xml
  std::vector<ObjectInstance> objects;
  io::JointVector initial_joints{0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0};
  int physics_steps_per_tick = 10;    // 10 x 2 ms = 20 ms control period (50 Hz)
  RenderSpec render;
  std::uint64_t seed = 0;
};

}  // namespace irl::sim
