// A test world for the operators' tests: the UR10e cell with one library object alone on the
// table at (0.02, -0.03) m in W and the given yaw, stepped 25 ticks so the object settles.
#pragma once

#include <memory>

#include "sim/world.h"
#include "sim/world_spec.h"
#include "tests/support/build_paths.h"

namespace irl::operators::test_support {

struct SettledCell {
  std::unique_ptr<const sim::World> world;
  std::unique_ptr<sim::SimState> state;

  SettledCell(const sim::ObjectModel& model, double yaw_deg) {
    sim::WorldSpec spec;
    spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
    sim::ObjectInstance o;
    o.id = model.model + "_1";
    o.model = model;
    o.x = 0.02;
    o.y = -0.03;
    o.yaw_deg = yaw_deg;
    spec.objects.push_back(o);
    world = sim::World::Create(spec);
    state = std::make_unique<sim::SimState>(*world);
    for (int i = 0; i < 25; ++i) sim::StepTick(*world, *state);  // let the object settle
    sim::RefreshKinematics(*world, *state);
  }
};

}  // namespace irl::operators::test_support
