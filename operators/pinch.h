// How a person pinches a part of an object with the thumb and index fingertips (the
// fingertip-marker demonstrations of thesis 4.3.2-I). Ground truth: for operators and
// protocols only, never the agent. Frame W (MuJoCo world), metres.
//
// The rule. For each horizontal direction dir (72 steps over [0, 180 deg)), the part's width
// w(dir) is twice its support along dir, and the two fingertip markers (spheres of
// sim::kFingertipMarkerRadius) are placed where the pinch would put them: at the part's centre
// (lifted to at least 13 mm above the table) +-(w/2 + marker radius + 2 mm) dir, each kept at
// least 1 mm above the table. Then:
//   1. on the part: keep only the directions where each fingertip is nearer to the surface of
//      the pinched part than to the surface of any other part of the object (signed surface
//      distances, sim::GeomSurfaceDistance), so both fingertips touch the part the person
//      means: the screw's head is pinched across its 18 mm diameter, not across its 7 mm
//      thickness (where the index would sit over the thread). If no direction qualifies (a
//      part buried in its neighbours), every direction is kept;
//   2. narrowest: among those, the ones within 2 mm of the narrowest width (a person pinches a
//      part across its narrow side);
//   3. clearance: among those, the one whose nearer fingertip is farthest from the surface of
//      any other part (a round part is pinched where the fingers stay clear of the rest).
#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "sim/world.h"

namespace irl::operators {

// Thumb and index fingertip-marker centres (W) pinching `part` of object `object` (an index
// into World::objects()) by the rule above. jitter(), if set, is called once for the thumb and
// then once for the index and added to each (a person's hand is not exact); the points are
// then lifted so the markers stay above the table. Returns false if the object has no such part.
bool PinchPoints(const sim::World& world, const sim::SimState& state, int object, const std::string& part,
                 const std::function<Eigen::Vector3d()>& jitter, Eigen::Vector3d* thumb_W,
                 Eigen::Vector3d* index_W);

}  // namespace irl::operators
