// Ground truth, for operators and metrics only (never handed to the agent).
// Frames: W = MuJoCo world; B = robot base (body base_link). Metres, radians.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::sim {

// A contact between a finger pad and a part of an object.
struct PadContact {
  std::string pad;     // "left" or "right"
  int object = -1;     // index into World::objects()
  std::string part;
};

// Pad-object contacts in the state's current contact list (after a step).
std::vector<PadContact> PadContacts(const World& world, const SimState& state);

Eigen::Isometry3d BodyPose(const World& world, const SimState& state, int body);  // X_W_body
Eigen::Isometry3d BaseInWorld(const World& world, const SimState& state);        // X_WB
Eigen::Isometry3d CameraPose(const World& world, const SimState& state, int camera);  // MuJoCo camera frame in W (looks along -z)
// The scene camera's pose in B in the OpenCV optical convention (+z forward, +x right,
// +y down), X_BS: what the runner hands the agent as the scene camera's calibration.
// (MuJoCo's camera frame looks along -z with +y up: X_WS = CameraPose * diag(1, -1, -1).)
Eigen::Isometry3d SceneCameraPoseInBase(const World& world, const SimState& state);
// The same for any camera (X_B_camera, optical convention).
Eigen::Isometry3d OpticalCameraPoseInBase(const World& world, const SimState& state, int camera);
Eigen::Isometry3d SitePose(const World& world, const SimState& state, int site);
Eigen::Isometry3d GeomPose(const World& world, const SimState& state, int geom);

// Half-extent of a geom along a unit direction u (W): its support function.
double GeomHalfExtent(const World& world, const SimState& state, int geom, const Eigen::Vector3d& u);

// Signed distance from point p_W (W, metres) to a geom's surface: > 0 outside, < 0 inside.
// Exact for spheres, capsules, cylinders and boxes; for an ellipsoid, |p| minus its half-extent
// along the direction to p (an approximation).
double GeomSurfaceDistance(const World& world, const SimState& state, int geom, const Eigen::Vector3d& p_W);

// The scenario's grasp of a named part (stand-in for the learned affordance): the TCP at the
// part's centre (height clamped so the fingers stay 3 mm above the table), the jaws closing
// along the horizontal direction in which the part is narrowest. In B. Returns false if the
// part is wider than the 85 mm stroke in every direction.
bool GraspForPart(const World& world, const SimState& state, int object, const std::string& part,
                  io::Grasp* grasp_B, double* width_m);

}  // namespace irl::sim
