// Assembles the cell's MJCF text from a WorldSpec: the robot file plus the table, the
// operator, the scene camera and the scenario's objects, inserted at its CELL marker.
#pragma once

#include <filesystem>
#include <string>

#include "sim/world_spec.h"

namespace irl::sim {

// Naming of generated elements (ground truth finds them by these names).
std::string ObjectBodyName(const std::string& object_id);                          // "obj:<id>"
std::string TagBodyName(const std::string& operator_id);                           // "tag:<operator_id>"
std::string PartGeomName(const std::string& object_id, const std::string& part);   // "obj:<id>:<part>"

// Where the tag textures (<TagTextureName(id)>.png) are: <assets>/tags/, <assets> = the robot
// file's grandparent folder. The MJCF names them without a folder; World reads them from
// here into MuJoCo's VFS when it compiles, so the MJCF (and a recording) does not depend on
// where the checkout is.
std::filesystem::path TagTextureDir(const WorldSpec& spec);
std::string TagTextureName(int aruco_id);  // "aruco_4x4_50_<id>"

// Props (identity tags, fingertip markers) follow the objects; their materials and the tag
// textures go in an <asset> section before the worldbody.
// Throws SimError if the robot file cannot be read or has no CELL marker, or if a tag is
// invalid (empty or repeated operator id, ArUco id outside 0..kMaxTagId, texture missing).
std::string BuildWorldXml(const WorldSpec& spec);

}  // namespace irl::sim
