// Where the trust protocol puts an occluder: touching the evaluated object's footprint.
#pragma once

#include <optional>
#include <random>

#include "runner/protocols/protocol_cell.h"

namespace irl::runner::protocol_detail {

// An occluder pose touching the object's footprint capsule: a point drawn along the object's
// segment, a side, a yaw; the occluder's capsule is moved out along the object's normal until
// the capsules are gap_m apart (1 mm scan, then bisection to 0.1 mm). nullopt if no draw fits
// the workspace.
std::optional<ProtocolPose> TouchingPose(const Footprint& object, const ProtocolPose& object_pose,
                                         const Footprint& occluder, double gap_m, std::mt19937_64& rng);

}  // namespace irl::runner::protocol_detail
