// A kinematic stand-in for the simulator, for agent tests: the joints reach the commanded
// targets at once, the gripper width follows the command and stops at the held object's
// width (0 = nothing between the pads).
#pragma once

#include <algorithm>

#include "sim/io/types.h"

namespace irl::agent::fake {

class FakePlant {
 public:
  FakePlant(const io::JointVector& q0, double object_width_m, double dt_s = 0.02)
      : object_width_m_(object_width_m), dt_s_(dt_s) {
    obs_.joints.position = q0;
    obs_.joints.gripper_width_m = kOpenWidth;
  }
  const io::Observation& observation() const { return obs_; }
  void Apply(const io::ArmCommand& command) {
    for (int i = 0; i < io::kArmDof; ++i) {
      obs_.joints.velocity[i] = (command.position[i] - obs_.joints.position[i]) / dt_s_;
      obs_.joints.position[i] = command.position[i];
    }
    const double free_width = kOpenWidth * (1.0 - std::clamp(command.gripper_closing, 0.0, 1.0));
    obs_.joints.gripper_width_m = std::max(free_width, object_width_m_);
    obs_.time_s += dt_s_;
    ++obs_.tick;
  }
  static constexpr double kOpenWidth = 0.085;

 private:
  io::Observation obs_;
  double object_width_m_;
  double dt_s_;
};

}  // namespace irl::agent::fake
