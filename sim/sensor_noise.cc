#include "sim/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace irl::sim {

void ApplyDepthNoise(const DepthNoise& noise, std::uint64_t seed, io::RgbdFrame* frame) {
  const int w = frame->intrinsics.width, h = frame->intrinsics.height;
  if (w <= 0 || h <= 0 || frame->depth.size() != static_cast<std::size_t>(w) * h) return;
  const std::vector<float> d0 = frame->depth;  // edges on the depth as rendered
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const auto jump = [&](int a, int b) {
    const double da = d0[a], db = d0[b];
    return (da > 0) != (db > 0) || std::abs(da - db) > kDepthEdgeM;
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      // Four draws for every pixel, used or not: the stream does not depend on the scene.
      const double r_edge = u01(rng), r_speckle = u01(rng), r_value = u01(rng), z = gauss(rng);
      const double d = d0[i];
      if (d <= 0) continue;
      const bool edge = (u > 0 && jump(i, i - 1)) || (u + 1 < w && jump(i, i + 1)) || (v > 0 && jump(i, i - w)) ||
                        (v + 1 < h && jump(i, i + w));
      if (edge && r_edge < noise.edge_dropout) {
        frame->depth[i] = 0.0f;
        continue;
      }
      if (r_speckle < noise.speckle) {
        frame->depth[i] = static_cast<float>(d * (0.5 + r_value));
        continue;
      }
      if (noise.sigma_m > 0) frame->depth[i] = static_cast<float>(std::max(1e-4, d + noise.sigma_m * z));
    }
  }
}

}  // namespace irl::sim
