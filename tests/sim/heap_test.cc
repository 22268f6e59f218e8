// The bin cell and its heaps (sim/world_builder.cc, sim/heap.h): the bin is only in worlds that
// ask for it, drop poses are seeded and start clear of each other, a small heap settles inside
// the bin and settles the same twice.
#include "sim/heap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sim/world_builder.h"
#include "tests/sim/bin_cell.h"

namespace irl::sim {
namespace {

using testing::BinCell;
using testing::BinSpecWithHeap;

TEST(BinCell, TheTableCellHasNoBinAndTheBinCellAddsOnlyWallsAndTheDropZone) {
  WorldSpec table;
  table.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  WorldSpec bin = table;
  bin.cell = CellKind::kBin;
  const std::string a = BuildWorldXml(table), b = BuildWorldXml(bin);
  EXPECT_EQ(a.find("bin_wall"), std::string::npos);
  const auto start = b.find("    <!-- bin:");
  const auto end = b.find("    </body>\n", start);
  ASSERT_NE(start, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string block = b.substr(start, end + 12 - start);
  for (const char* wall : {"bin_wall_+x", "bin_wall_-x", "bin_wall_+y", "bin_wall_-y", "drop_zone"}) {
    EXPECT_NE(block.find(wall), std::string::npos) << wall;
  }
  EXPECT_EQ(std::string(b).erase(start, block.size()), a);  // nothing else differs
  // The walls' inner faces are at the workspace's border and the walls are 5 cm high.
  auto world = World::Create(bin);
  const int wall = mj_name2id(world->model(), mjOBJ_GEOM, "bin_wall_+x");
  ASSERT_GE(wall, 0);
  SimState state(*world);
  RefreshKinematics(*world, state);
  const double* p = state.data()->geom_xpos + 3 * wall;
  EXPECT_NEAR(p[0] - world->model()->geom_size[3 * wall], kWorkspaceCentreX + kWorkspaceHalfSize, 1e-12);
  EXPECT_NEAR(p[2] + world->model()->geom_size[3 * wall + 2], kTableTopZ + 0.05, 1e-12);
}

TEST(HeapDrop, SeededPosesStartClearOfEachOtherAndOfTheTable) {
  const auto a = BinSpecWithHeap({"screw", "bolt", "nut", "screw", "screw", "bolt"}, 7, {}).objects;
  const auto b = BinSpecWithHeap({"screw", "bolt", "nut", "screw", "screw", "bolt"}, 7, {}).objects;
  const auto c = BinSpecWithHeap({"screw", "bolt", "nut", "screw", "screw", "bolt"}, 8, {}).objects;
  ASSERT_EQ(a.size(), 6u);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, a[i].model.model + "_" + std::to_string(i));
    EXPECT_EQ(std::memcmp(&a[i].x, &b[i].x, sizeof(double)), 0);
    EXPECT_EQ(a[i].z, b[i].z);
    EXPECT_EQ(a[i].pitch_deg, b[i].pitch_deg);
    differs = differs || a[i].x != c[i].x;
    EXPECT_LE(std::abs(a[i].x), 0.06);
    EXPECT_LE(std::abs(a[i].y), 0.06);
    EXPECT_LE(std::abs(a[i].pitch_deg), 30.0);
    const double ri = BoundingRadius(a[i].model);
    EXPECT_GE(a[i].z, ri);
    for (std::size_t j = 0; j < i; ++j) {
      const double d = std::sqrt(std::pow(a[i].x - a[j].x, 2) + std::pow(a[i].y - a[j].y, 2) + std::pow(a[i].z - a[j].z, 2));
      EXPECT_GE(d, ri + BoundingRadius(a[j].model)) << i << " " << j;
    }
  }
  EXPECT_TRUE(differs);
}

TEST(HeapSettle, ThreePartsSettleInsideTheBinAndTheSameTwice) {
  const BinCell one({"screw", "bolt", "nut"}, 3);
  const BinCell two({"screw", "bolt", "nut"}, 3);
  EXPECT_TRUE(one.settle.settled) << one.settle.ticks << " ticks, " << one.settle.last_shift_m << " m";
  EXPECT_EQ(one.settle.ticks, two.settle.ticks);
  for (int o = 0; o < 3; ++o) {
    EXPECT_TRUE(ObjectInBin(*one.world, *one.state, o)) << o;
    const FreePose p = ObjectPose(*one.world, *one.state, o), q = ObjectPose(*two.world, *two.state, o);
    EXPECT_EQ(std::memcmp(p.data(), q.data(), sizeof(p)), 0) << o;
    EXPECT_LT(p[2], kTableTopZ + 0.04) << o << ": resting low on the floor or on another part";
    EXPECT_GT(p[2], kTableTopZ - 0.002) << o;
  }
  EXPECT_EQ(one.state->physics_warnings, 0);
}

}  // namespace
}  // namespace irl::sim
