// Assembles the cell's MJCF text from a WorldSpec: the robot file plus the table, the
// operator, the scene camera and the scenario's objects, inserted at its CELL marker.
#pragma once

#include <string>

#include "sim/world_spec.h"

namespace irl::sim {

// Naming of generated elements (ground truth finds them by these names).
std::string ObjectBodyName(const std::string& object_id);                          // "obj:<id>"
std::string TagBodyName(const std::string& operator_id);                           // "tag:<operator_id>"
std::string PartGeomName(const std::string& object_id, const std::string& part);   // "obj:<id>:<part>"

// Props (identity tags, fingertip markers) follow the objects; their materials and the tag
// textures (<assets>/tags/aruco_4x4_50_<id>.png, <assets> = the robot file's grandparent
// folder, absolute paths in the MJCF) go in an <asset> section before the worldbody.
// Throws SimError if the robot file cannot be read or has no CELL marker, or if a tag is
// invalid (empty or repeated operator id, ArUco id outside 0..kMaxTagId, texture missing).
std::string BuildWorldXml(const WorldSpec& spec);

}  // namespace irl::sim
