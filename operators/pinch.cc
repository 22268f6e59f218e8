#include "operators/pinch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/ground_truth.h"
#include "sim/world_spec.h"

namespace irl::operators {

bool PinchPoints(const sim::World& world, const sim::SimState& state, int object, const std::string& part,
                 const std::function<Eigen::Vector3d()>& jitter, Eigen::Vector3d* thumb_W,
                 Eigen::Vector3d* index_W) {
  const sim::ObjectIds& ids = world.objects().at(object);
  const auto it = std::find(ids.part_names.begin(), ids.part_names.end(), part);
  if (it == ids.part_names.end()) return false;
  const int geom = ids.part_geoms[it - ids.part_names.begin()];
  const Eigen::Vector3d centre_W = sim::GeomPose(world, state, geom).translation();
  // A person pinches a part across its narrowest side; among near-equal sides (a round
  // part) they pinch where their fingers stay farthest from the object's other parts.
  struct Candidate {
    double width, clearance;
    Eigen::Vector3d dir;
  };
  std::vector<Candidate> candidates;
  double narrowest = 1e9;
  for (int k = 0; k < 72; ++k) {
    const double th = k * M_PI / 72.0;
    const Eigen::Vector3d dir(std::cos(th), std::sin(th), 0.0);
    const double w = 2.0 * sim::GeomHalfExtent(world, state, geom, dir);
    double clearance = 1e9;
    for (int side : {-1, 1}) {
      const Eigen::Vector3d tip = centre_W + side * (0.5 * w + sim::kFingertipMarkerRadius) * dir;
      for (std::size_t g = 0; g < ids.part_geoms.size(); ++g) {
        if (ids.part_geoms[g] == geom) continue;
        clearance = std::min(clearance, (sim::GeomPose(world, state, ids.part_geoms[g]).translation() - tip).norm());
      }
    }
    candidates.push_back({w, clearance, dir});
    narrowest = std::min(narrowest, w);
  }
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (c.width > narrowest + 0.002) continue;
    if (!best || c.clearance > best->clearance + 1e-9) best = &c;
  }
  const double half = 0.5 * best->width + sim::kFingertipMarkerRadius + 0.002;
  Eigen::Vector3d centre = centre_W;
  centre.z() = std::max(centre.z(), sim::kTableTopZ + 0.013);
  *thumb_W = centre - half * best->dir;
  if (jitter) *thumb_W += jitter();
  *index_W = centre + half * best->dir;
  if (jitter) *index_W += jitter();
  const double z_min = sim::kTableTopZ + sim::kFingertipMarkerRadius + 0.001;
  thumb_W->z() = std::max(thumb_W->z(), z_min);
  index_W->z() = std::max(index_W->z(), z_min);
  return true;
}

}  // namespace irl::operators
