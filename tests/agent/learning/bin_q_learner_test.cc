// The bin-picking Q-learner (agent/learning/bin_q_learner.h) and its rotated views
// (bin_rotation.h) on synthetic heightmaps: the views' geometry, feasible cells, the epsilon
// schedule, that a learning step moves the chosen value towards its target, determinism by seed,
// and the weights' round trip through bytes.
#include "agent/learning/bin_q_learner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "agent/learning/bin_rotation.h"
#include "tests/support/build_paths.h"

namespace irl::agent::learning {
namespace {

TEST(BinRotation, ViewsShowTheWorldDirectionAlongTheirX) {
  const int n = 80, m = 120;
  // Rotation 2 (90 deg): the canvas cell at offset (10.5, 0.5) cells from the centre (a corner
  // between cells) shows the grid cell at offset (-0.5, 10.5): +x of the view is +y (rows) of the grid.
  const std::vector<int> src = RotatedViewSource(n, m, 2);
  EXPECT_EQ(src[(m / 2) * m + m / 2 + 10], (n / 2 + 10) * n + n / 2 - 1);
  EXPECT_EQ(src[0], -1);  // the canvas corner is outside the grid
  // Rotation 0 shows the grid unrotated, padded.
  const std::vector<int> id = RotatedViewSource(n, m, 0);
  EXPECT_EQ(id[(m / 2 + 3) * m + m / 2 - 7], (n / 2 + 3) * n + n / 2 - 7);
  // The canvas cell of a grid cell shows it back (exactly at multiples of 90 deg, within one cell
  // at the diagonals).
  for (int k = 0; k < kBinRotations; ++k) {
    const std::vector<int> s = RotatedViewSource(n, m, k), at = RotatedViewCellOf(n, m, k);
    int worst = 0;
    for (int j = 0; j < n * n; ++j) {
      const int back = s[at[j]];
      ASSERT_GE(back, 0) << k << " " << j;
      worst = std::max({worst, std::abs(back / n - j / n), std::abs(back % n - j % n)});
    }
    EXPECT_LE(worst, k % 2 == 0 ? 0 : 1) << k;
  }
  EXPECT_THROW(RotatedViewCellOf(80, 100, 1), std::invalid_argument);
}

std::vector<float> Heap(int parts_at_col) {
  std::vector<float> h(160 * 160, 0.0f);
  for (int r = 70; r < 90; ++r)
    for (int c = parts_at_col; c < parts_at_col + 8; ++c) h[r * 160 + c] = 0.012f;
  for (int i = 0; i < 160; ++i)  // the wall tops on the border ring
    for (int w = 0; w < 5; ++w) h[w * 160 + i] = h[(159 - w) * 160 + i] = h[i * 160 + w] = h[i * 160 + 159 - w] = 0.05f;
  return h;
}

BinQOptions SmallOptions(std::uint64_t seed) {
  BinQOptions o;
  o.seed = seed;
  o.use_pretrained = false;
  return o;
}

TEST(BinQLearner, MapsAreFeasibleOnlyInsideTheBinAndEpsilonDecreases) {
  BinQOptions o = SmallOptions(1);
  o.epsilon_decay_moves = 4;
  BinQLearner l(o);
  EXPECT_EQ(l.q_cells(), 80);
  const auto maps = l.QMaps(Heap(60));
  ASSERT_EQ(maps.size(), 2u);
  ASSERT_EQ(maps[0].size(), 8u);
  double dx = 0, dy = 0;
  l.QCellOffset(0, 79, &dx, &dy);
  EXPECT_NEAR(dx, 0.158, 1e-12);
  EXPECT_NEAR(dy, -0.158, 1e-12);
  EXPECT_TRUE(std::isinf(maps[0][3][0]));        // a corner cell: no push, no grasp
  EXPECT_TRUE(std::isinf(maps[1][3][0]));
  EXPECT_TRUE(std::isinf(maps[0][0][40 * 80 + 6]));   // 0.134 m from the centre: no push start ...
  EXPECT_TRUE(std::isfinite(maps[1][0][40 * 80 + 6]));  // ... but a grasp
  EXPECT_TRUE(std::isfinite(maps[0][5][40 * 80 + 40]));
  EXPECT_DOUBLE_EQ(l.Epsilon(), 0.5);
  const BinAction a = l.Choose(Heap(60), false);
  EXPECT_FALSE(a.explored);
  for (int i = 0; i < 4; ++i) l.Learn(Heap(60), a, 0.0, Heap(60), false);
  EXPECT_EQ(l.moves(), 4);
  EXPECT_DOUBLE_EQ(l.Epsilon(), 0.1);
  EXPECT_THROW(l.QMaps(std::vector<float>(100, 0.0f)), std::invalid_argument);
}

TEST(BinQLearner, LearningMovesTheChosenValueTowardsItsTargetAndExplorationHitsParts) {
  BinQOptions o = SmallOptions(2);
  o.replay_batch = 0;
  o.learning_rate = 1e-2;
  BinQLearner l(o);
  BinAction a;
  a.primitive = BinPrimitive::kGrasp;
  a.rotation = 1;
  a.row = 40;
  a.col = 32;  // on the part (cells 64..71 of the map, 32..35 of the Q grid)
  const std::vector<float> s = Heap(64), empty(160 * 160, 0.0f);
  const float before = l.QMaps(s)[1][1][40 * 80 + 32];
  for (int i = 0; i < 60; ++i) l.Learn(s, a, 1.0, empty, /*terminal=*/true);
  const float after = l.QMaps(s)[1][1][40 * 80 + 32];
  EXPECT_LT(std::abs(after - 1.0f), std::abs(before - 1.0f) * 0.5f) << before << " -> " << after;
  // Explored moves (epsilon 0.5 at the start): grasps land on the part (Q rows 35..44, columns
  // 32..35); pushes start on the floor at least 16 mm (4 cells) from it, with the part within
  // 5 cm (12.5 cells) ahead.
  BinQLearner e(SmallOptions(3));
  int grasps = 0, pushes = 0;
  for (int i = 0; i < 80; ++i) {
    const BinAction x = e.Choose(s, true);
    if (!x.explored) continue;
    if (x.primitive == BinPrimitive::kGrasp) {
      ++grasps;
      EXPECT_GE(x.row, 35);
      EXPECT_LE(x.row, 44);
      EXPECT_GE(x.col, 32);
      EXPECT_LE(x.col, 35);
      continue;
    }
    ++pushes;
    const double dr = x.row < 35 ? 35 - x.row : (x.row > 44 ? x.row - 44 : 0);
    const double dc = x.col < 32 ? 32 - x.col : (x.col > 35 ? x.col - 35 : 0);
    EXPECT_GT(dr * dr + dc * dc, 16.0) << x.row << " " << x.col;
    bool meets = false;
    const double a = x.rotation * M_PI / 4;
    for (int step = 1; step <= 13; ++step) {
      const long r = x.row + std::lround(step * std::sin(a)), c = x.col + std::lround(step * std::cos(a));
      meets = meets || (r >= 35 && r <= 44 && c >= 32 && c <= 35);
    }
    EXPECT_TRUE(meets) << x.row << " " << x.col << " k " << x.rotation;
  }
  EXPECT_GT(grasps, 3);
  EXPECT_GT(pushes, 3);
  // No push starts on or beside the part; a push on the floor far from it is valued.
  const auto maps = e.QMaps(s);
  for (int k = 0; k < kBinRotations; ++k) {
    EXPECT_TRUE(std::isinf(maps[0][k][40 * 80 + 33])) << k;  // on the part
    EXPECT_TRUE(std::isinf(maps[0][k][40 * 80 + 29])) << k;  // 3 cells (12 mm) beside it
    EXPECT_TRUE(std::isfinite(maps[0][k][40 * 80 + 27])) << k;  // 5 cells (20 mm) beside it
    EXPECT_TRUE(std::isfinite(maps[1][k][40 * 80 + 33])) << k;  // a grasp on it
  }
}

TEST(BinQLearner, SameSeedSameMovesAndWeightsAndTheBytesRoundTrip) {
  BinQOptions o = SmallOptions(7);
  o.use_pretrained = true;
  o.encoder_file = irl::test_support::AssetsDir() + "/learning/encoder.pt";
  o.replay_batch = 2;
  o.target_sync_updates = 2;
  BinQLearner a(o), b(o);
  for (int i = 0; i < 5; ++i) {
    const std::vector<float> s = Heap(40 + 10 * i), n = Heap(50 + 10 * i);
    const BinAction x = a.Choose(s, true), y = b.Choose(s, true);
    ASSERT_EQ(x.primitive, y.primitive);
    ASSERT_EQ(x.rotation, y.rotation);
    ASSERT_EQ(x.row, y.row);
    ASSERT_EQ(x.col, y.col);
    EXPECT_EQ(a.Learn(s, x, i % 2 * 0.5, n, false), b.Learn(s, y, i % 2 * 0.5, n, false));
  }
  const std::string bytes = a.SaveBytes();
  EXPECT_EQ(bytes, b.SaveBytes());
  BinQLearner c(SmallOptions(99));
  c.LoadBytes(bytes, "test");
  EXPECT_EQ(c.moves(), 5);
  EXPECT_EQ(c.updates(), 5);
  EXPECT_EQ(c.QMaps(Heap(70)), a.QMaps(Heap(70)));
  EXPECT_THROW(c.LoadBytes("not an archive", "bytes"), std::runtime_error);
  BinQOptions bad = SmallOptions(1);
  bad.use_pretrained = true;
  bad.encoder_file = "/nonexistent/encoder.pt";
  EXPECT_THROW(BinQLearner{bad}, std::runtime_error);
}

}  // namespace
}  // namespace irl::agent::learning
