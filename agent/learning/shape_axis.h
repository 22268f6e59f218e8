// The object's major axis in a crop, and a demonstrated pinch's closing direction and position
// relative to it: the angle the person closed their fingers at, relative to the part's length, and
// where along the part they pinched (at its heavier end, in its middle, ...), carry over to any
// pose of the object (a screw's head is pinched across the screw at its wide end, whatever its
// yaw).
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
  // The object's extent along the axis direction (cos angle, sin angle): its middle (crop px) and
  // half its length (crop px, pixel squares included).
  Eigen::Vector2d middle_crop{0, 0};
  double half_length_px = 0.0;
  // Which end is the heavier one: (a - b) / (a + b) with a and b the object pixels in the quarter
  // of the length at the +axis and at the -axis end, in [-1, 1]; near 0 for a symmetric part,
  // whose ends cannot be told apart. A screw lying on the table: about 0.2 towards its head.
  double end_contrast = 0.0;
};

// The principal axis of the object pixels 4-connected to the object pixel nearest the crop's
// centre (the object the crop is centred on, not a neighbour in the crop).
ShapeAxis MajorAxis(const ShapeImage& shape);

// Where a crop point lies along the object: its projection on the axis from the middle, over the
// half length, signed towards the heavier end (+1 at that end's tip, -1 at the other; the +axis
// direction when end_contrast is 0). 0 for an invalid axis.
double AxialPosition(const ShapeAxis& axis, const Eigen::Vector2d& crop_px);

// A demonstrated pinch relative to the object's major axis, in the crop it was seen in.
struct PinchOnAxis {
  // The closing line (thumb -> index, full-image pixels) relative to the axis, (-pi/2, pi/2];
  // none when the fingertips coincide.
  std::optional<double> closing_rad;
  // Where along the object the pinch is: the AxialPosition of the fingertips' midpoint.
  double position = 0.0;
};

// The pinch on the shape's major axis (one axis for both); none when the shape has no object
// pixel.
std::optional<PinchOnAxis> PinchOnShapeAxis(const ShapeImage& shape, const FingertipGesture& gesture);

}  // namespace irl::agent::learning
