// Larger heaps (the full tier): heaps of 6 and 10 parts over three seeds settle inside the bin,
// the same twice, and the agent's heightmap of each shows its parts. Prints, per heap, the ticks
// to settle and the agent's proto-objects and dispersion.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "agent/geometry/kinematics.h"
#include "agent/perception/heap_measures.h"
#include "agent/perception/heightmap.h"
#include "sim/renderer.h"
#include "tests/sim/bin_cell.h"

namespace irl::sim {
namespace {

std::vector<std::string> Mix(int n) {
  static const char* kCycle[] = {"screw", "bolt", "screw", "nut", "screw"};
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back(kCycle[i % 5]);
  return out;
}

TEST(HeapFull, SixAndTenPartsSettleInsideTheBinOverSeeds) {
  const agent::geometry::RobotModel robot(testing::UrdfPath());
  std::printf("%5s %5s %6s %8s %6s %12s\n", "parts", "seed", "ticks", "settled", "blobs", "dispersion_m");
  for (int n : {6, 10}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      testing::BinCell one(Mix(n), seed);
      testing::BinCell two(Mix(n), seed);
      EXPECT_TRUE(one.settle.settled) << n << " parts, seed " << seed << ": the last window moved " << one.settle.last_shift_m << " m";
      EXPECT_EQ(one.settle.ticks, two.settle.ticks);
      for (int o = 0; o < n; ++o) {
        EXPECT_TRUE(ObjectInBin(*one.world, *one.state, o)) << n << " parts, seed " << seed << ", part " << o;
        const FreePose p = ObjectPose(*one.world, *one.state, o), q = ObjectPose(*two.world, *two.state, o);
        EXPECT_EQ(std::memcmp(p.data(), q.data(), sizeof(p)), 0);
      }
      EXPECT_EQ(one.state->physics_warnings, 0);
      Renderer renderer(*one.world);
      const io::RgbdFrame frame = renderer.Render(*one.state, one.world->wrist_camera(), "wrist");
      const Eigen::Isometry3d X_BC = agent::geometry::ForwardKinematics(
          robot, ReadJoints(*one.world, *one.state).position, agent::geometry::Frame::kWristCamera);
      const agent::BinLayout bin = testing::CalibratedBin(*one.world, *one.state);
      agent::perception::HeightmapSpec spec;
      spec.centre_B = bin.centre_B;
      spec.floor_z_B = bin.floor_z_B;
      const auto blobs = agent::perception::HeapBlobs(agent::perception::HeightmapFromDepth(frame, X_BC, spec));
      EXPECT_GE(blobs.size(), 1u);
      std::printf("%5d %5llu %6d %8s %6zu %12.4f\n", n, static_cast<unsigned long long>(seed), one.settle.ticks,
                  one.settle.settled ? "yes" : "no", blobs.size(), agent::perception::Dispersion(blobs));
    }
  }
}

}  // namespace
}  // namespace irl::sim
