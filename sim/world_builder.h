// Assembles the cell's MJCF text from a WorldSpec: the robot file plus the table, the
// operator, the scene camera and the scenario's objects, inserted at its CELL marker.
#pragma once

#include <string>

#include "sim/world_spec.h"

namespace irl::sim {

// Naming of generated elements (ground truth finds them by these names).
std::string ObjectBodyName(const std::string& object_id);                          // "obj:<id>"
std::string PartGeomName(const std::string& object_id, const std::string& part);   // "obj:<id>:<part>"

// Throws SimError if the robot file cannot be read or has no CELL marker.
std::string BuildWorldXml(const WorldSpec& spec);

}  // namespace irl::sim
