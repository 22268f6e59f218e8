// The testbench's depth sensor model (sim/sensor_noise.h) on a synthetic frame.
#include "sim/sensor_noise.h"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

namespace irl::sim {
namespace {

// A 6 x 4 frame: a 2 x 2 object (0.5 m) on a table (0.55 m), one pixel without return.
io::RgbdFrame SyntheticFrame() {
  io::RgbdFrame f;
  f.camera = "wrist";
  f.intrinsics.width = 6;
  f.intrinsics.height = 4;
  f.rgb.assign(3 * 24, 128);
  f.depth.assign(24, 0.55f);
  for (int v = 1; v <= 2; ++v)
    for (int u = 2; u <= 3; ++u) f.depth[v * 6 + u] = 0.5f;
  f.depth[23] = 0.0f;
  return f;
}

TEST(DepthNoise, NoNoiseIsIdentitySameSeedSameFrame) {
  const io::RgbdFrame clean = SyntheticFrame();
  io::RgbdFrame f = clean;
  ApplyDepthNoise({}, 7, &f);
  EXPECT_EQ(f.depth, clean.depth);
  const DepthNoise n{0.5, 0.2, 0.003};
  io::RgbdFrame a = clean, b = clean, c = clean;
  ApplyDepthNoise(n, 7, &a);
  ApplyDepthNoise(n, 7, &b);
  ApplyDepthNoise(n, 8, &c);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_NE(a.depth, c.depth);
  EXPECT_EQ(a.rgb, clean.rgb);
  EXPECT_EQ(a.depth[23], 0.0f);  // no return stays no return
}

TEST(DepthNoise, EdgeDropoutRemovesEdgesOnlySigmaMovesValidDepths) {
  const io::RgbdFrame clean = SyntheticFrame();
  io::RgbdFrame f = clean;
  ApplyDepthNoise({1.0, 0.0, 0.0}, 3, &f);
  for (int i = 0; i < 24; ++i) {
    const int u = i % 6, v = i / 6;
    const auto d = [&](int uu, int vv) { return clean.depth[vv * 6 + uu]; };
    const float here = clean.depth[i];
    bool edge = false;
    for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int uu = u + du, vv = v + dv;
      if (uu < 0 || uu >= 6 || vv < 0 || vv >= 4) continue;
      edge |= (d(uu, vv) > 0) != (here > 0) || std::abs(d(uu, vv) - here) > kDepthEdgeM;
    }
    EXPECT_EQ(f.depth[i], edge || here == 0 ? 0.0f : here) << i;
  }
  io::RgbdFrame g = clean;
  ApplyDepthNoise({0.0, 0.0, 0.002}, 3, &g);
  int moved = 0;
  for (int i = 0; i < 24; ++i) {
    if (clean.depth[i] == 0) {
      EXPECT_EQ(g.depth[i], 0.0f);
      continue;
    }
    EXPECT_LT(std::abs(g.depth[i] - clean.depth[i]), 0.012f);  // 6 sigma
    moved += g.depth[i] != clean.depth[i];
  }
  EXPECT_EQ(moved, 23);
}

}  // namespace
}  // namespace irl::sim
