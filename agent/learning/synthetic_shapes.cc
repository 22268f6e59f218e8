#include "agent/learning/synthetic_shapes.h"

#include <cmath>

namespace irl::agent::learning {
namespace {

double Uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

Primitive Rect(double cx, double cy, double hx, double hy, double angle = 0.0, bool solid = true,
               std::int8_t label = 0) {
  Primitive p;
  p.kind = Primitive::Kind::kRect;
  p.centre = {cx, cy};
  p.half = {hx, hy};
  p.angle_rad = angle;
  p.solid = solid;
  p.label = label;
  return p;
}

Primitive Disc(double cx, double cy, double r, bool solid = true, std::int8_t label = 0) {
  Primitive p;
  p.kind = Primitive::Kind::kDisc;
  p.centre = {cx, cy};
  p.half = {r, r};
  p.solid = solid;
  p.label = label;
  return p;
}

}  // namespace

bool Inside(const Primitive& p, const Eigen::Vector2d& point) {
  const Eigen::Vector2d d = point - p.centre;
  if (p.kind == Primitive::Kind::kDisc) return d.squaredNorm() <= p.half.x() * p.half.x();
  const double c = std::cos(p.angle_rad), s = std::sin(p.angle_rad);
  const double lx = c * d.x() + s * d.y(), ly = -s * d.x() + c * d.y();
  return std::abs(lx) <= p.half.x() && std::abs(ly) <= p.half.y();
}

TrainingExample Rasterize(const PlacedShape& shape, int size, double metres_per_px) {
  TrainingExample ex;
  ex.shape.size = size;
  ex.shape.stride = 1;
  ex.shape.metres_per_px = metres_per_px;
  ex.shape.pixels.assign(static_cast<std::size_t>(size) * size, 0);
  ex.labels.size = size;
  ex.labels.labels.assign(static_cast<std::size_t>(size) * size, 0);
  const double c = std::cos(shape.yaw_rad), s = std::sin(shape.yaw_rad);
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const Eigen::Vector2d d(col - shape.position.x(), row - shape.position.y());
      const Eigen::Vector2d q(c * d.x() + s * d.y(), -s * d.x() + c * d.y());  // crop -> object frame
      bool solid = false;
      std::int8_t label = 0;
      for (const Primitive& p : shape.primitives) {
        if (!Inside(p, q)) continue;
        if (p.solid) solid = true;
        if (p.label != 0) label = p.label;
      }
      const std::size_t i = static_cast<std::size_t>(row) * size + col;
      ex.shape.pixels[i] = solid ? 1 : 0;
      ex.labels.labels[i] = solid ? label : 0;
    }
  }
  return ex;
}

PlacedShape HammerShape(double handle_length, double handle_width, double head_length, double head_width,
                        std::int8_t handle_end_label, bool label_head) {
  PlacedShape s;
  const double x0 = -handle_length / 2.0;  // handle from x0 to -x0; head centred at -x0
  s.primitives.push_back(Rect(0, 0, handle_length / 2.0, handle_width / 2.0));
  s.primitives.push_back(Rect(-x0, 0, head_width / 2.0, head_length / 2.0));
  if (handle_end_label != 0)
    s.primitives.push_back(
        Rect(x0 + handle_length / 6.0, 0, handle_length / 6.0, handle_width, 0.0, false, handle_end_label));
  if (label_head)
    s.primitives.push_back(Rect(-x0, 0, head_width, head_length, 0.0, false,
                                static_cast<std::int8_t>(-handle_end_label)));
  return s;
}

PlacedShape RandomPretrainShape(std::mt19937_64& rng, int size) {
  // Proportions in crop pixels for a 64-pixel crop; scaled for other sizes.
  const double k = size / 64.0;
  PlacedShape s;
  const int family = std::uniform_int_distribution<int>(0, 4)(rng);
  switch (family) {
    case 0: {  // bar: middle band +1, both ends -1
      const double l = Uniform(rng, 20, 44) * k, w = Uniform(rng, 4, 12) * k;
      s.primitives.push_back(Rect(0, 0, l / 2, w / 2));
      s.primitives.push_back(Rect(0, 0, l / 8, w, 0, false, 1));
      s.primitives.push_back(Rect(-l / 2 + l / 10, 0, l / 10, w, 0, false, -1));
      s.primitives.push_back(Rect(l / 2 - l / 10, 0, l / 10, w, 0, false, -1));
      break;
    }
    case 1: {  // L: corner +1, the two tips -1
      const double a = Uniform(rng, 16, 30) * k, b = Uniform(rng, 12, 26) * k, w = Uniform(rng, 4, 10) * k;
      s.primitives.push_back(Rect(a / 2, 0, a / 2 + w / 2, w / 2));
      s.primitives.push_back(Rect(0, b / 2, w / 2, b / 2 + w / 2));
      s.primitives.push_back(Rect(0, 0, w, w, 0, false, 1));
      s.primitives.push_back(Rect(a, 0, w / 2 + 1, w, 0, false, -1));
      s.primitives.push_back(Rect(0, b, w, w / 2 + 1, 0, false, -1));
      for (Primitive& p : s.primitives) p.centre -= Eigen::Vector2d(a / 3, b / 3);
      break;
    }
    case 2: {  // T / hammer: end of the stem +1, the cross bar -1
      const double l = Uniform(rng, 22, 40) * k, w = Uniform(rng, 4, 9) * k;
      const double hl = Uniform(rng, 12, 26) * k, hw = Uniform(rng, 4, 10) * k;
      PlacedShape h = HammerShape(l, w, hl, hw, 1, true);
      s.primitives = h.primitives;
      break;
    }
    case 3: {  // stick and blob: the stick's far half +1, the blob -1
      const double l = Uniform(rng, 16, 34) * k, w = Uniform(rng, 4, 9) * k, r = Uniform(rng, 6, 12) * k;
      s.primitives.push_back(Rect(-l / 2, 0, l / 2, w / 2));
      s.primitives.push_back(Disc(r * 0.6, 0, r));
      s.primitives.push_back(Rect(-l + l / 4, 0, l / 4, w, 0, false, 1));
      s.primitives.push_back(Disc(r * 0.6, 0, r, false, -1));
      break;
    }
    default: {  // dumbbell: the small blob +1, the big blob -1, the bar neutral
      const double l = Uniform(rng, 16, 30) * k, w = Uniform(rng, 3, 6) * k;
      const double r1 = Uniform(rng, 4, 7) * k, r2 = Uniform(rng, 8, 12) * k;
      s.primitives.push_back(Rect(0, 0, l / 2, w / 2));
      s.primitives.push_back(Disc(-l / 2, 0, r1, true, 1));
      s.primitives.push_back(Disc(l / 2, 0, r2, true, -1));
      break;
    }
  }
  const double t = 6.0 * k;
  s.position += Eigen::Vector2d((size - 1) / 2.0 + Uniform(rng, -t, t), (size - 1) / 2.0 + Uniform(rng, -t, t));
  s.yaw_rad = Uniform(rng, 0.0, 2.0 * M_PI);
  return s;
}

}  // namespace irl::agent::learning
