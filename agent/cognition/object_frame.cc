#include "agent/cognition/object_frame.h"

#include <cmath>

namespace irl::agent::cognition {

Eigen::Vector2d ToObjectFrame(const perception::ProtoObject& o, const Eigen::Vector3d& p_B) {
  const Eigen::Vector2d d = p_B.head<2>() - o.centroid_B.head<2>();
  const double c = std::cos(o.heading_rad), s = std::sin(o.heading_rad);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Eigen::Vector2d FromObjectFrame(const perception::ProtoObject& o, const Eigen::Vector2d& q_O) {
  const double c = std::cos(o.heading_rad), s = std::sin(o.heading_rad);
  return o.centroid_B.head<2>() + Eigen::Vector2d(c * q_O.x() - s * q_O.y(), s * q_O.x() + c * q_O.y());
}

knowledge::ObjectAppearance AppearanceOf(const perception::ProtoObject& o) {
  knowledge::ObjectAppearance a;
  a.mean_rgb = o.mean_rgb;
  a.height_m = o.height_m;
  a.length_m = o.extent_m.x();
  a.width_m = o.extent_m.y();
  return a;
}

}  // namespace irl::agent::cognition
