#include "runner/protocols/trust_layout.h"

#include <cmath>

namespace irl::runner::protocol_detail {

std::optional<ProtocolPose> TouchingPose(const Footprint& object, const ProtocolPose& object_pose,
                                         const Footprint& occluder, double gap_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0), yaw(0.0, 360.0);
  const Segment s = PlacedSegment(object, object_pose);
  Eigen::Vector2d axis = s.b - s.a;
  if (axis.norm() < 1e-9) {
    const double th = object_pose.yaw_deg * kPi / 180.0;
    axis = Eigen::Vector2d(std::cos(th), std::sin(th));
  }
  axis.normalize();
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  const double mid = 0.5 * (occluder.x0 + occluder.x1);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double t = u01(rng), side = u01(rng) < 0.5 ? -1.0 : 1.0, y = yaw(rng);
    const Eigen::Vector2d at = s.a + t * (s.b - s.a);
    const double th = y * kPi / 180.0;
    const Eigen::Vector2d u(std::cos(th), std::sin(th));
    const auto pose_at = [&](double d) {
      const Eigen::Vector2d c = at + side * d * normal - mid * u;  // occluder origin
      return ProtocolPose{c.x(), c.y(), y};
    };
    const auto clear = [&](double d) {
      const Segment o = PlacedSegment(occluder, pose_at(d));
      return SegmentDistance(s, o) >= s.w + o.w + gap_m;
    };
    double lo = 0.0, hi = 0.0;
    while (!clear(hi) && hi < 0.3) lo = hi, hi += 0.001;
    if (hi >= 0.3) continue;
    for (int i = 0; i < 4 && hi - lo > 1e-4; ++i) {
      const double m = 0.5 * (lo + hi);
      (clear(m) ? hi : lo) = m;
    }
    const ProtocolPose p = pose_at(hi);
    if (InWorkspace(PlacedSegment(occluder, p))) return p;
  }
  return std::nullopt;
}

}  // namespace irl::runner::protocol_detail
