#include "sim/object_model.h"

namespace irl::sim {

// The names used in object files and in MJCF geom types.
const char* PartShapeName(PartShape shape) {
  switch (shape) {
    case PartShape::kBox: return "box";
    case PartShape::kCylinder: return "cylinder";
    case PartShape::kCapsule: return "capsule";
    case PartShape::kSphere: return "sphere";
    case PartShape::kEllipsoid: return "ellipsoid";
  }
  return "box";  // unreachable for valid enum values
}

}  // namespace irl::sim
