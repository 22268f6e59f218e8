// Synthetic crops shared by the grasp, contact-check and gripper-frame tests: primitives of the
// shape rasteriser (agent/learning/synthetic_shapes.h) at 3.5 mm per crop pixel (the 64 x 64
// crop), and hand-made grasp maps on them.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/synthetic_shapes.h"

namespace irl::agent::learning::fixtures {

constexpr double kMetresPerPx = 0.0035;

// An axis-aligned rectangle: centre and half sizes in crop pixels, label +1 / 0 / -1.
inline Primitive Rect(Eigen::Vector2d centre, Eigen::Vector2d half, std::int8_t label, bool solid = true) {
  Primitive p;
  p.centre = centre;
  p.half = half;
  p.solid = solid;
  p.label = label;
  return p;
}

// G = v on the object's pixels, 0 on the table.
inline GraspMap Constant(const ShapeImage& shape, float v) {
  GraspMap m;
  m.size = shape.size;
  m.values.assign(shape.pixels.size(), 0.0f);
  for (std::size_t i = 0; i < m.values.size(); ++i)
    if (shape.pixels[i]) m.values[i] = v;
  return m;
}

// A disc of `radius` crop pixels centred at crop (32, 32), labelled +1, rasterised at kMetresPerPx.
inline TrainingExample DiscAtCentre(double radius) {
  PlacedShape disc;
  Primitive p;
  p.kind = Primitive::Kind::kDisc;
  p.half = {radius, radius};
  p.label = 1;
  disc.primitives.push_back(p);
  disc.position = {32, 32};
  return Rasterize(disc, 64, kMetresPerPx);
}

// A screw lying on the table, axis along the crop's columns, its head centred at crop (24, 32):
// head 2-3 x 5 px (about 9 x 17.5 mm) authorised (+1), thread 12 x 3 px (about 42 x 10.5 mm)
// prohibited (-1).
inline TrainingExample ScrewOnTable() {
  PlacedShape screw;
  screw.primitives.push_back(Rect({0, 0}, {1, 2.5}, 1));
  screw.primitives.push_back(Rect({6.5, 0}, {5.5, 1.5}, -1));
  screw.position = {24, 32};
  return Rasterize(screw, 64, kMetresPerPx);
}

}  // namespace irl::agent::learning::fixtures
