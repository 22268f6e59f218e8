// The virtual person's pinch (operators/pinch.h) on every library object and every part
// (assets/objects/*.json), each object alone on the table at a few yaws: both fingertip
// markers are nearer to the pinched part's surface than to any other part's surface, and
// they straddle the part. The screw's head is pinched across its diameter. Ground truth is
// what the person may read. Parts stacked on one vertical axis (the lock nut's collar on its
// hex) are the exception: the markers, centred at least their radius above the table, sit
// beside both parts at once, so only "outside the part and within kStackedReachM of it" holds.
#include "operators/pinch.h"

#include <cmath>
#include <memory>
#include <set>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "runner/input/object_library.h"
#include "sim/ground_truth.h"
#include "sim/world.h"
#include "sim/world_spec.h"
#include "tests/operators/settled_cell.h"
#include "tests/support/build_paths.h"

namespace irl::operators {
namespace {

constexpr double kYawsDeg[] = {0.0, 35.0, 110.0, 200.0};

using Cell = test_support::SettledCell;

const std::set<std::string> kStackedParts = {"nut/hex", "nut/collar"};
constexpr double kStackedReachM = sim::kFingertipMarkerRadius + 0.010;

TEST(PinchOnEveryPart, BothFingertipsAreNearerToThePinchedPartThanToAnyOther) {
  const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  int checked = 0;
  for (const std::string& name : lib.ModelNames()) {
    const sim::ObjectModel model = lib.Load(name);
    for (double yaw : kYawsDeg) {
      const Cell cell(model, yaw);
      const sim::ObjectIds& ids = cell.world->objects()[0];
      ASSERT_GE(ids.part_names.size(), 2u) << name;
      for (std::size_t p = 0; p < ids.part_names.size(); ++p) {
        Eigen::Vector3d thumb, index;
        ASSERT_TRUE(PinchPoints(*cell.world, *cell.state, 0, ids.part_names[p], nullptr, &thumb, &index));
        const bool stacked = kStackedParts.count(name + "/" + ids.part_names[p]) > 0;
        for (const Eigen::Vector3d& tip : {thumb, index}) {
          const double own = sim::GeomSurfaceDistance(*cell.world, *cell.state, ids.part_geoms[p], tip);
          EXPECT_GT(own, 0.0) << name << "/" << ids.part_names[p] << " yaw " << yaw;  // outside the part
          if (stacked) {
            EXPECT_LT(own, kStackedReachM) << name << "/" << ids.part_names[p] << " yaw " << yaw;
            continue;
          }
          EXPECT_LT(own, sim::kFingertipMarkerRadius + 0.006) << name << "/" << ids.part_names[p] << " yaw " << yaw;
          for (std::size_t q = 0; q < ids.part_geoms.size(); ++q) {
            if (q == p) continue;
            EXPECT_LT(own, sim::GeomSurfaceDistance(*cell.world, *cell.state, ids.part_geoms[q], tip))
                << name << "/" << ids.part_names[p] << " yaw " << yaw << ": a fingertip is nearer to "
                << ids.part_names[q];
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 2 * 12 * 4);  // 12 library objects of 2 parts, 4 yaws
}

TEST(PinchOnEveryPart, TheScrewHeadIsPinchedAcrossItsDiameter) {
  const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  for (double yaw : kYawsDeg) {
    const Cell cell(lib.Load("screw"), yaw);
    Eigen::Vector3d thumb, index;
    ASSERT_TRUE(PinchPoints(*cell.world, *cell.state, 0, "head", nullptr, &thumb, &index));
    // The screw's axis is the object's x axis turned by yaw; the 18 mm head is pinched across it.
    const Eigen::Vector2d axis(std::cos(yaw * M_PI / 180.0), std::sin(yaw * M_PI / 180.0));
    const Eigen::Vector2d span = (index - thumb).head<2>();
    EXPECT_LT(std::abs(span.normalized().dot(axis)), 0.1) << "yaw " << yaw << ": " << span.transpose();
    EXPECT_GT(span.norm(), 0.018 + 2 * sim::kFingertipMarkerRadius);
  }
}

}  // namespace
}  // namespace irl::operators
