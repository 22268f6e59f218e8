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
  // A drop pose (heaps, sim/heap.h): O's origin z metres above its resting pose on the table,
  // rotated by extrinsic x (roll), y (pitch), then z (yaw) rotations. All zero: resting on the
  // table, the one pose a scenario's objects take.
  double z = 0.0;
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
};

// The cell's variants. kTable: the bare table (every scenario unless it says otherwise).
// kBin: a bin of four walls standing on the table around the workspace square (the table top
// is the bin floor) and a drop zone beside it, for clearing a heap (thesis 4.2).
enum class CellKind { kTable, kBin };

// The bin and its drop zone, in K (metres). The walls' inner faces are at +-inner_half_size_m
// from K's origin, each wall wall_thickness_m thick and wall_height_m high above the table top.
// The drop zone is a visual-only square mat on the table (no contacts), centred at
// drop_zone_centre_K, drop_zone_half_size_m wide each way: where the robot puts what it took.
struct BinSpec {
  double inner_half_size_m = kWorkspaceHalfSize;
  double wall_height_m = 0.05;
  double wall_thickness_m = 0.01;
  double drop_zone_centre_x_K = 0.0;
  double drop_zone_centre_y_K = -0.32;
  double drop_zone_half_size_m = 0.06;
};

// An operator's identity tag (thesis 6.2.3): an ArUco DICT_4X4_50 marker the operator shows
// the wrist camera. The prop is the mocap body TagBodyName(operator_id), "tag:<operator_id>".
struct TagSpec {
  std::string operator_id;
  int aruco_id = 0;  // 0 .. kMaxTagId (the textures in assets/tags/)
};

// Physical props (metres). Tags: a square plate kTagSide wide whose +z face carries the
// marker (black square kTagMarkerSide, white quiet border around it), kTagThickness thick;
// the body frame is at the plate's centre. Fingertip markers: spheres of radius
// kFingertipMarkerRadius centred on their body. All props are visual only (no contacts)
// and start parked at kParkedZ below the floor, where no camera sees them.
inline constexpr double kTagSide = 0.08;
inline constexpr double kTagMarkerSide = 0.06;
inline constexpr double kTagThickness = 0.004;
inline constexpr int kMaxTagId = 9;
inline constexpr double kFingertipMarkerRadius = 0.007;
inline constexpr double kParkedZ = -1.0;
inline constexpr char kThumbMarkerBody[] = "marker:thumb";  // magenta sphere
inline constexpr char kIndexMarkerBody[] = "marker:index";  // cyan sphere

struct RenderSpec {
  bool wrist = true;  // render the wrist RGB-D camera every tick
  bool scene = true;  // render the scene camera every tick
};

struct WorldSpec {
  std::string robot_mjcf_path;        // assets/robot/ur10e_2f85.xml
  CellKind cell = CellKind::kTable;
  BinSpec bin;                        // used when cell == kBin
  std::vector<ObjectInstance> objects;
  std::vector<TagSpec> tags;          // one prop per entry; operator ids must be unique
  io::JointVector initial_joints{0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0};
  int physics_steps_per_tick = 10;    // 10 x 2 ms = 20 ms control period (50 Hz)
  RenderSpec render;
  std::uint64_t seed = 0;
};

}  // namespace irl::sim
