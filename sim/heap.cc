#include "sim/heap.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include <Eigen/Geometry>

#include "sim/io/seed.h"
#include "sim/sim_error.h"

namespace irl::sim {

double BoundingRadius(const ObjectModel& model) {
  double r = 0.0;
  for (const PartModel& p : model.parts) {
    const double centre = std::sqrt(p.pos[0] * p.pos[0] + p.pos[1] * p.pos[1] + p.pos[2] * p.pos[2]);
    double half = 0.0;
    switch (p.shape) {
      case PartShape::kSphere: half = p.size[0]; break;
      case PartShape::kCylinder: half = std::hypot(p.size[0], p.size[1]); break;
      case PartShape::kCapsule: half = p.size[0] + p.size[1]; break;
      case PartShape::kBox: half = std::sqrt(p.size[0] * p.size[0] + p.size[1] * p.size[1] + p.size[2] * p.size[2]); break;
      case PartShape::kEllipsoid: half = std::max({p.size[0], p.size[1], p.size[2]}); break;
    }
    r = std::max(r, centre + half);
  }
  return r;
}

std::vector<ObjectInstance> HeapDrop(const std::vector<ObjectModel>& models, std::uint64_t seed,
                                     const HeapOptions& options) {
  if (!(options.height_step_m > 0.0)) throw SimError("heap: height_step_m must be > 0");
  std::mt19937_64 rng = io::MakeStream(seed, "heap");
  // Draws from the raw 64-bit stream (not std::uniform_real_distribution, whose algorithm the
  // standard leaves to the library): the same numbers with every standard library.
  auto uniform = [&rng](double lo, double hi) {
    const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
    return lo + (hi - lo) * u;
  };
  std::vector<ObjectInstance> out;
  std::vector<double> radii;
  for (std::size_t i = 0; i < models.size(); ++i) {
    ObjectInstance o;
    o.model = models[i];
    o.id = models[i].model + "_" + std::to_string(i);
    const double s = options.spread_half_size_m;
    o.x = uniform(-s, s);
    o.y = uniform(-s, s);
    o.yaw_deg = uniform(0.0, 360.0);
    o.roll_deg = uniform(0.0, 360.0);
    o.pitch_deg = uniform(-options.max_pitch_deg, options.max_pitch_deg);
    const double r = BoundingRadius(o.model);
    // The sphere's centre is O's origin, at table top + 0.001 + z (world_builder's body pose).
    int step = static_cast<int>(std::ceil((r + options.clearance_m) / options.height_step_m));
    for (;; ++step) {
      const double z = step * options.height_step_m;
      bool clear = true;
      for (std::size_t j = 0; j < out.size() && clear; ++j) {
        const double dx = o.x - out[j].x, dy = o.y - out[j].y, dz = z - out[j].z;
        const double need = r + radii[j] + options.clearance_m;
        clear = dx * dx + dy * dy + dz * dz >= need * need;
      }
      if (clear) {
        o.z = z;
        break;
      }
    }
    radii.push_back(r);
    out.push_back(std::move(o));
  }
  return out;
}

SettleResult SettleObjects(const World& world, SimState& state, const SettleOptions& options) {
  if (options.window_ticks <= 0) throw SimError("settle: window_ticks must be > 0");
  SettleResult result;
  const mjModel* m = world.model();
  // Every part's centre in W, from the free joints' qpos and the geoms' offsets in their bodies.
  auto centres = [&] {
    std::vector<Eigen::Vector3d> c;
    for (const ObjectIds& ids : world.objects()) {
      const double* x = state.data()->qpos + ids.qpos_adr;
      const Eigen::Quaterniond q = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized();
      for (int g : ids.part_geoms) {
        const Eigen::Vector3d offset(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
        c.push_back(Eigen::Vector3d(x[0], x[1], x[2]) + q * offset);
      }
    }
    return c;
  };
  std::vector<Eigen::Vector3d> before = centres();
  while (result.ticks + options.window_ticks <= options.max_ticks) {
    for (int i = 0; i < options.window_ticks; ++i) StepTick(world, state);
    result.ticks += options.window_ticks;
    const std::vector<Eigen::Vector3d> after = centres();
    result.last_shift_m = 0.0;
    for (std::size_t i = 0; i < after.size(); ++i) result.last_shift_m = std::max(result.last_shift_m, (after[i] - before[i]).norm());
    before = after;
    if (result.last_shift_m < options.max_shift_m) {
      result.settled = true;
      break;
    }
  }
  return result;
}

bool ObjectInBin(const World& world, const SimState& state, int object) {
  const double* q = state.data()->qpos + world.objects().at(static_cast<std::size_t>(object)).qpos_adr;
  const double half =
      world.spec().cell == CellKind::kBin ? world.spec().bin.inner_half_size_m : kWorkspaceHalfSize;
  return std::abs(q[0] - kWorkspaceCentreX) <= half && std::abs(q[1] - kWorkspaceCentreY) <= half;
}

void RestartClock(SimState& state) {
  state.data()->time = 0.0;
  state.tick = 0;
}

}  // namespace irl::sim
