// The object frame O of a proto-object, in which grasp demonstrations are kept so that they
// re-apply to the object wherever it lies: origin at the centroid, x along the heading, in the
// table plane (xy of B, metres). And the appearance features the agent recognises it by.
#pragma once

#include <Eigen/Core>

#include "agent/knowledge/object_appearance.h"
#include "agent/perception/proto_object_detector.h"

namespace irl::agent::cognition {

// A point of B (its xy) in the object frame O of o.
Eigen::Vector2d ToObjectFrame(const perception::ProtoObject& o, const Eigen::Vector3d& p_B);
// A point of O back to the xy of B.
Eigen::Vector2d FromObjectFrame(const perception::ProtoObject& o, const Eigen::Vector2d& q_O);
// Mean colour, height, length and width of o.
knowledge::ObjectAppearance AppearanceOf(const perception::ProtoObject& o);

}  // namespace irl::agent::cognition
