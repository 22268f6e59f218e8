#include "operators/pinch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/ground_truth.h"
#include "sim/world_spec.h"

namespace irl::operators {
namespace {

constexpr double kGapM = 0.002;            // fingertip surface to part surface, metres
constexpr double kNarrowToleranceM = 0.002;  // widths within this of the narrowest are "narrow"
constexpr double kMinCentreAboveTableM = 0.013;
constexpr double kMarkerAboveTableM = 0.001;  // marker bottom above the table top

Eigen::Vector3d AboveTable(Eigen::Vector3d p) {
  p.z() = std::max(p.z(), sim::kTableTopZ + sim::kFingertipMarkerRadius + kMarkerAboveTableM);
  return p;
}

}  // namespace

bool PinchPoints(const sim::World& world, const sim::SimState& state, int object, const std::string& part,
                 const std::function<Eigen::Vector3d()>& jitter, Eigen::Vector3d* thumb_W,
                 Eigen::Vector3d* index_W) {
  const sim::ObjectIds& ids = world.objects().at(object);
  const auto it = std::find(ids.part_names.begin(), ids.part_names.end(), part);
  if (it == ids.part_names.end()) return false;
  const int geom = ids.part_geoms[it - ids.part_names.begin()];
  Eigen::Vector3d centre_W = sim::GeomPose(world, state, geom).translation();
  centre_W.z() = std::max(centre_W.z(), sim::kTableTopZ + kMinCentreAboveTableM);
  struct Candidate {
    double width, half, clearance;
    bool on_part;
    Eigen::Vector3d dir;
  };
  std::vector<Candidate> candidates;
  for (int k = 0; k < 72; ++k) {
    const double th = k * M_PI / 72.0;
    const Eigen::Vector3d dir(std::cos(th), std::sin(th), 0.0);
    const double w = 2.0 * sim::GeomHalfExtent(world, state, geom, dir);
    const double half = 0.5 * w + sim::kFingertipMarkerRadius + kGapM;
    double clearance = 1e9;
    bool on_part = true;
    for (int side : {-1, 1}) {
      const Eigen::Vector3d tip = AboveTable(centre_W + side * half * dir);
      const double own = sim::GeomSurfaceDistance(world, state, geom, tip);
      for (int other : ids.part_geoms) {
        if (other == geom) continue;
        const double d = sim::GeomSurfaceDistance(world, state, other, tip);
        clearance = std::min(clearance, d);
        if (d <= own) on_part = false;
      }
    }
    candidates.push_back({w, half, clearance, on_part, dir});
  }
  const bool any_on_part =
      std::any_of(candidates.begin(), candidates.end(), [](const Candidate& c) { return c.on_part; });
  double narrowest = 1e9;
  for (const Candidate& c : candidates) {
    if (c.on_part || !any_on_part) narrowest = std::min(narrowest, c.width);
  }
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (any_on_part && !c.on_part) continue;
    if (c.width > narrowest + kNarrowToleranceM) continue;
    if (!best || c.clearance > best->clearance + 1e-9) best = &c;
  }
  *thumb_W = centre_W - best->half * best->dir;
  if (jitter) *thumb_W += jitter();
  *index_W = centre_W + best->half * best->dir;
  if (jitter) *index_W += jitter();
  *thumb_W = AboveTable(*thumb_W);
  *index_W = AboveTable(*index_W);
  return true;
}

}  // namespace irl::operators
