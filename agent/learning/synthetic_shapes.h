// Procedurally generated 2D shapes with "part" labels, for pretraining the encoder (and for
// tests and benchmarks). Deliberately NOT the project's object library: bars, L-shapes, T-shapes,
// stick-and-blob and dumbbell shapes with random proportions, each with a fixed labelling rule
// (which part is +1, which is -1) that depends on the geometry only.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "agent/learning/affordance_learner.h"

namespace irl::agent::learning {

// A primitive in the object's own frame (crop pixels, y down like the image).
struct Primitive {
  enum class Kind { kRect, kDisc };
  Kind kind = Kind::kRect;
  Eigen::Vector2d centre{0, 0};
  Eigen::Vector2d half{1, 1};  // rect half extents along its own x, y; disc: half.x() = radius
  double angle_rad = 0.0;      // rect rotation in the object frame
  bool solid = true;           // true: part of the shape I; false: only a label region
  std::int8_t label = 0;       // label given to object pixels inside (0 = none)
};

struct PlacedShape {
  std::vector<Primitive> primitives;
  Eigen::Vector2d position{0, 0};  // object-frame origin in the crop (col, row), continuous
  double yaw_rad = 0.0;            // object frame -> crop rotation
};

// Rasterises at `size` x `size` (stride 1, origin 0, metres_per_px given): I = inside any solid
// primitive; L = label of the last labelled primitive containing an object pixel.
TrainingExample Rasterize(const PlacedShape& shape, int size, double metres_per_px = 0.0025);

// Inside test of one primitive for an object-frame point.
bool Inside(const Primitive& p, const Eigen::Vector2d& point);

// One random pretraining shape (any family, random proportions, pose and yaw).
PlacedShape RandomPretrainShape(std::mt19937_64& rng, int size);

// A hammer-like test shape: a handle (length x width, crop px) along +x ending at the origin side,
// a head bar across its +x end. Labels: `handle_end_label` on the last third of the handle away
// from the head (a demonstration there), -handle_end_label on the head.
PlacedShape HammerShape(double handle_length, double handle_width, double head_length, double head_width,
                        std::int8_t handle_end_label, bool label_head);

}  // namespace irl::agent::learning
