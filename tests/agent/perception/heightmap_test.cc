// The agent's heightmap of the bin (agent/perception/heightmap.h) from its own wrist frame at the
// observation pose matches the simulator's layout: the walls stand at their height on the grid's
// border ring, the floor away from the parts is flat, every part of a settled heap stands above
// the floor where the simulator has it. Plus the grid's cell convention.
#include "agent/perception/heightmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "agent/geometry/kinematics.h"
#include "agent/perception/heap_measures.h"
#include "sim/renderer.h"
#include "tests/sim/bin_cell.h"

namespace irl::agent::perception {
namespace {

TEST(HeightmapGrid, CellsRunAlongXThenYAndRoundTrip) {
  HeightmapSpec spec;
  spec.centre_B = {0.75, 0.0};
  const Heightmap map = EmptyHeightmap(spec);
  EXPECT_NEAR(spec.extent_m(), 0.32, 1e-12);
  const Eigen::Vector2d c00 = map.CellCentre(0, 0);
  EXPECT_NEAR(c00.x(), 0.75 - 0.16 + 0.001, 1e-12);
  EXPECT_NEAR(c00.y(), -0.16 + 0.001, 1e-12);
  EXPECT_NEAR(map.CellCentre(0, 1).x() - c00.x(), 0.002, 1e-12);  // columns along +x_B
  EXPECT_NEAR(map.CellCentre(1, 0).y() - c00.y(), 0.002, 1e-12);  // rows along +y_B
  int r = -1, c = -1;
  ASSERT_TRUE(map.CellOf(map.CellCentre(37, 101), &r, &c));
  EXPECT_EQ(r, 37);
  EXPECT_EQ(c, 101);
  EXPECT_FALSE(map.CellOf({0.75 + 0.17, 0.0}, &r, &c));
  spec.cells = 0;
  EXPECT_THROW(EmptyHeightmap(spec), std::invalid_argument);
  EXPECT_THROW(HeightmapFromDepth(io::RgbdFrame{}, Eigen::Isometry3d::Identity(), HeightmapSpec()), std::invalid_argument);
}

TEST(HeightmapOfTheBin, WallsFloorAndPartsWhereTheSimulatorHasThem) {
  sim::testing::BinCell cell({"screw", "bolt", "nut"}, 3);
  sim::Renderer renderer(*cell.world);
  const io::RgbdFrame frame = renderer.Render(*cell.state, cell.world->wrist_camera(), "wrist");
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  const Eigen::Isometry3d X_BC =
      geometry::ForwardKinematics(robot, sim::ReadJoints(*cell.world, *cell.state).position, geometry::Frame::kWristCamera);
  const BinLayout bin = sim::testing::CalibratedBin(*cell.world, *cell.state);
  HeightmapSpec spec;
  spec.centre_B = bin.centre_B;
  spec.floor_z_B = bin.floor_z_B;
  const Heightmap map = HeightmapFromDepth(frame, X_BC, spec);
  ASSERT_EQ(map.height_m.size(), 160u * 160u);
  // The wall tops: the outer 5 cells of every side (0.15 .. 0.16 m from the centre), away from the corners' shadow.
  for (int i = 20; i < 140; ++i) {
    for (const auto& [r, c] : {std::pair{2, i}, std::pair{157, i}, std::pair{i, 2}, std::pair{i, 157}}) {
      EXPECT_NEAR(map.at(r, c), 0.05, 0.003) << r << " " << c;
    }
  }
  // Each part: the cells within 4 mm of its origin's vertical hold something above 4 mm.
  const Eigen::Isometry3d X_BW = sim::BaseInWorld(*cell.world, *cell.state).inverse();
  std::vector<Eigen::Vector2d> parts;
  for (const sim::ObjectIds& ids : cell.world->objects()) {
    double top = 0.0;
    for (int g : ids.part_geoms) {
      const Eigen::Vector3d p_B = X_BW * Eigen::Vector3d(cell.state->data()->geom_xpos + 3 * g);
      parts.push_back(p_B.head<2>());
      int r = 0, c = 0;
      ASSERT_TRUE(map.CellOf(p_B.head<2>(), &r, &c));
      for (int dr = -2; dr <= 2; ++dr)
        for (int dc = -2; dc <= 2; ++dc) top = std::max(top, static_cast<double>(map.at(r + dr, c + dc)));
    }
    EXPECT_GT(top, 0.004) << ids.id;
    EXPECT_LT(top, 0.05) << ids.id;
  }
  // The floor: every cell inside the walls farther than 5 cm from every part's geoms is flat.
  int floor_cells = 0;
  for (int r = 10; r < 150; ++r) {
    for (int c = 10; c < 150; ++c) {
      const Eigen::Vector2d p = map.CellCentre(r, c);
      bool near = false;
      for (const Eigen::Vector2d& q : parts) near = near || (p - q).norm() < 0.05;
      if (near) continue;
      ++floor_cells;
      EXPECT_LT(map.at(r, c), 0.002) << r << " " << c;
    }
  }
  EXPECT_GT(floor_cells, 10000);
  // The agent's own proto-objects of the heap lie inside the bin, walls left out.
  const std::vector<HeapBlob> blobs = HeapBlobs(map);
  ASSERT_GE(blobs.size(), 1u);
  for (const HeapBlob& b : blobs) EXPECT_TRUE(InsideBin(bin, b.centroid_B)) << b.centroid_B.transpose();
}

}  // namespace
}  // namespace irl::agent::perception
