// The object's major axis in a crop, and a demonstrated pinch's closing direction relative to it:
// the angle the person closed their fingers at, relative to the part's length, carries over to
// any pose of the object (a screw's head is pinched across the screw, whatever its yaw).
//
// Crop pixels (col, row) and angles atan2(drow, dcol) as in affordance_learner.h; angles of
// lines (mod pi) in (-pi/2, pi/2]. Torch-free, deterministic.
#pragma once

#include <optional>

#include "agent/learning/affordance_learner.h"

namespace irl::agent::learning {

struct ShapeAxis {
  bool valid = false;     // false: no object pixel
  double angle_rad = 0.0;  // the principal axis of the object's pixels, (-pi/2, pi/2]
  // (l1 - l2) / (l1 + l2) of the pixels' second moments, in [0, 1]: 0 for a disc (no axis), near 1
  // for a long thin part.
  double anisotropy = 0.0;
};

// The principal axis of the object pixels 4-connected to the object pixel nearest the crop's
// centre (the object the crop is centred on, not a neighbour in the crop).
ShapeAxis MajorAxis(const ShapeImage& shape);

// The closing line of a pinch (thumb -> index, full-image pixels) relative to the shape's major
// axis, (-pi/2, pi/2]; none when the shape has no object pixel or the fingertips coincide.
std::optional<double> PinchAxisAngle(const ShapeImage& shape, const FingertipGesture& gesture);

}  // namespace irl::agent::learning
