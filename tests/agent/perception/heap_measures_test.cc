// The push rewards' measures on synthetic heightmaps (agent/perception/heap_measures.h):
// proto-objects, their dispersion, and VPG's image change.
#include "agent/perception/heap_measures.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace irl::agent::perception {
namespace {

Heightmap Map() {
  HeightmapSpec spec;
  spec.centre_B = {0.75, 0.0};
  return EmptyHeightmap(spec);
}

// A square of side `cells` cells of height h, its first cell at (row, col).
void Square(Heightmap& m, int row, int col, int cells, float h) {
  for (int r = row; r < row + cells; ++r)
    for (int c = col; c < col + cells; ++c) m.at(r, c) = h;
}

TEST(HeapBlobs, PartsAreComponentsAboveTheFloorInsideTheWalls) {
  Heightmap m = Map();
  Square(m, 40, 40, 10, 0.012f);    // a part: centre at cell (44.5, 44.5)
  Square(m, 100, 110, 8, 0.02f);    // another
  Square(m, 70, 70, 2, 0.02f);      // 4 cells: noise
  Square(m, 120, 30, 10, 0.003f);   // below min_height_m: floor
  for (int i = 0; i < 160; ++i) m.at(i, 158) = 0.05f;  // a wall's top
  const std::vector<HeapBlob> blobs = HeapBlobs(m);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_EQ(blobs[0].cells, 100);
  EXPECT_NEAR(blobs[0].centroid_B.x(), m.CellCentre(44.5, 44.5).x(), 1e-9);
  EXPECT_NEAR(blobs[0].centroid_B.y(), m.CellCentre(44.5, 44.5).y(), 1e-9);
  EXPECT_NEAR(blobs[0].max_height_m, 0.012, 1e-6);
  EXPECT_EQ(blobs[1].cells, 64);
  EXPECT_NEAR(blobs[1].centroid_B.x(), m.CellCentre(103.5, 113.5).x(), 1e-9);
}

TEST(Dispersion, MeanDistanceOfTheCentroidsFromTheirMean) {
  Heightmap m = Map();
  EXPECT_EQ(Dispersion(m), 0.0);
  Square(m, 75, 60, 10, 0.01f);
  EXPECT_EQ(Dispersion(m), 0.0);  // one part
  Square(m, 75, 90, 10, 0.01f);   // a second, 30 cells (6 cm) along x
  EXPECT_NEAR(Dispersion(m), 0.03, 1e-9);
  Heightmap touching = Map();
  Square(touching, 75, 60, 10, 0.01f);
  Square(touching, 75, 70, 10, 0.01f);  // touching: one component
  EXPECT_EQ(Dispersion(touching), 0.0);
  Heightmap apart = Map();
  Square(apart, 75, 50, 10, 0.01f);
  Square(apart, 75, 100, 10, 0.01f);
  EXPECT_GT(Dispersion(apart), Dispersion(m));
  // Three at the corners of a right triangle: by hand.
  std::vector<HeapBlob> b(3);
  b[0].centroid_B = {0, 0};
  b[1].centroid_B = {0.03, 0};
  b[2].centroid_B = {0, 0.03};
  const Eigen::Vector2d mean(0.01, 0.01);
  const double expected = (mean.norm() + (b[1].centroid_B - mean).norm() + (b[2].centroid_B - mean).norm()) / 3;
  EXPECT_NEAR(Dispersion(b), expected, 1e-15);
}

TEST(ImageChange, VpgThresholdsOnHeightAndArea) {
  const Heightmap before = Map();
  Heightmap after = Map();
  Square(after, 10, 10, 17, 0.02f);  // 289 cells of 4e-6 m^2: 1.156e-3 m^2, under 1.2e-3
  EXPECT_EQ(ChangedCells(before, after), 289);
  EXPECT_FALSE(ImageChanged(before, after));
  after.at(50, 50) = after.at(50, 51) = after.at(50, 52) = 0.02f;
  for (int c = 60; c < 69; ++c) after.at(60, c) = 0.02f;  // 301 cells
  EXPECT_EQ(ChangedCells(before, after), 301);
  EXPECT_TRUE(ImageChanged(before, after));
  Heightmap small = Map();
  Square(small, 10, 10, 40, 0.009f);  // under 1 cm: not a change
  EXPECT_EQ(ChangedCells(before, small), 0);
  Square(small, 10, 10, 40, 0.31f);   // over 0.3 m: an outlier
  EXPECT_EQ(ChangedCells(before, small), 0);
  HeightmapSpec other;
  other.cells = 80;
  EXPECT_THROW(ChangedCells(before, EmptyHeightmap(other)), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::perception
