// How a person pinches a part of an object with the thumb and index fingertips (the
// fingertip-marker demonstrations of thesis 4.3.2-I): across the part's narrowest horizontal
// side, and among near-equal sides (a round part) where the fingers stay farthest from the
// object's other parts. Ground truth: for operators and protocols only, never the agent.
// Frame W (MuJoCo world), metres.
#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "sim/world.h"

namespace irl::operators {

// Thumb and index fingertip-marker centres (W) pinching `part` of object `object` (an index
// into World::objects()). jitter(), if set, is called once for the thumb and then once for
// the index and added to each (a person's hand is not exact); the points are then lifted so
// the markers stay above the table. Returns false if the object has no such part.
bool PinchPoints(const sim::World& world, const sim::SimState& state, int object, const std::string& part,
                 const std::function<Eigen::Vector3d()>& jitter, Eigen::Vector3d* thumb_W,
                 Eigen::Vector3d* index_W);

}  // namespace irl::operators
