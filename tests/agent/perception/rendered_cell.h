// The real cell for the perception tests: a World from a WorldSpec with library objects and
// identity tags, the arm at the observation pose, objects settled; render either camera.
// (A test may link the simulator; the agent code under test sees only frames, its own
// kinematics and the calibrations.)
#pragma once

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "agent/agent.h"
#include "agent/geometry/kinematics.h"
#include "runner/input/object_library.h"
#include "sim/ground_truth.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::agent::perception::testing {

struct RenderedCell {
  std::unique_ptr<const sim::World> world;
  std::unique_ptr<sim::SimState> state;
  std::unique_ptr<sim::Renderer> renderer;
  Eigen::Isometry3d X_BC;  // the agent's own wrist camera pose (URDF forward kinematics)
  Eigen::Isometry3d X_WB;

  // objects: (library model, x, y in K, yaw deg). tags: (operator id, ArUco id).
  RenderedCell(const std::vector<std::tuple<std::string, double, double, double>>& objects,
               const std::vector<std::pair<std::string, int>>& tags = {}) {
    const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
    sim::WorldSpec spec;
    spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
    for (const auto& [model, x, y, yaw] : objects) {
      sim::ObjectInstance o;
      o.id = model;
      o.model = lib.Load(model);
      o.x = x;
      o.y = y;
      o.yaw_deg = yaw;
      spec.objects.push_back(o);
    }
    for (const auto& [op, id] : tags) spec.tags.push_back({op, id});
    AgentConfig config;
    config.urdf_path = irl::test_support::AssetsDir() + "/robot/ur10e.urdf";
    const geometry::RobotModel robot(config.urdf_path);
    spec.initial_joints = ObservationPose(robot, config);
    world = sim::World::Create(spec);
    state = std::make_unique<sim::SimState>(*world);
    for (int i = 0; i < 25; ++i) sim::StepTick(*world, *state);  // let the objects settle
    sim::RefreshKinematics(*world, *state);
    renderer = std::make_unique<sim::Renderer>(*world);
    X_BC = geometry::ForwardKinematics(robot, sim::ReadJoints(*world, *state).position, geometry::Frame::kWristCamera);
    X_WB = sim::BaseInWorld(*world, *state);
  }

  void Place(const std::string& body, const Eigen::Vector3d& p_W, double yaw_rad = 0.0) {
    sim::SetMocapPose(*world, *state, body, p_W, Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())));
    sim::RefreshKinematics(*world, *state);
  }
  void Park(const std::string& body) {
    sim::ParkMocap(*world, *state, body);
    sim::RefreshKinematics(*world, *state);
  }
  io::RgbdFrame Wrist() { return renderer->Render(*state, world->wrist_camera(), "wrist"); }
  io::RgbdFrame Scene() { return renderer->Render(*state, world->scene_camera(), "scene"); }
  Eigen::Vector3d ToB(const Eigen::Vector3d& p_W) const { return X_WB.inverse() * p_W; }
};

// The wrist camera's optical centre in W at the observation pose (0.55 m above the table).
inline Eigen::Vector3d WristCameraCentreW(const RenderedCell& c) { return c.X_WB * c.X_BC.translation(); }

}  // namespace irl::agent::perception::testing
