// An object of the library (assets/objects/*.json), built from named parts so that finger-pad
// contacts can be attributed to a part. Plain data; read by runner/ (JSON), assembled into
// MJCF by sim::WorldBuilder.
//
// Frame O: the object's own frame. The object rests on the table with O's origin on the
// table top (z = 0) and O's z axis up; a scenario places O by (x, y, yaw) in the workspace.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace irl::sim {

enum class PartShape { kBox, kCylinder, kCapsule, kSphere, kEllipsoid };

struct PartModel {
  std::string name;                  // e.g. "handle"; unique within the object
  PartShape shape = PartShape::kBox;
  std::array<double, 3> size{};      // MuJoCo geom size (half-sizes / radius, half-length), m
  std::array<double, 3> pos{};       // part centre in O, m
  std::array<double, 3> euler_deg{}; // part orientation in O: extrinsic x, y, z rotations, deg
  std::array<double, 4> rgba{0.5, 0.5, 0.5, 1.0};
  double mass_kg = 0.01;
};

struct ObjectModel {
  std::string model;        // library name, e.g. "screwdriver"
  std::string description;
  std::vector<PartModel> parts;
  std::string default_grasp_part;  // the part a user would normally hold it by
  double friction = 0.8;           // sliding friction with the table and pads
};

const char* PartShapeName(PartShape shape);

}  // namespace irl::sim
