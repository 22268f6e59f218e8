// Tests of operators/: the virtual person's pinch (operators/pinch.h) and the smoke scenario's
// scripted operator (operators/scripted_operator.h) on a world with the library screwdriver
// (handle: a lying cylinder of radius 14 mm; shaft: radius 3 mm). Ground truth is what these
// people may read; the tests check it against the part geometry.
#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "operators/pinch.h"
#include "operators/scripted_operator.h"
#include "runner/input/object_library.h"
#include "sim/ground_truth.h"
#include "sim/world.h"
#include "sim/world_spec.h"
#include "tests/operators/settled_cell.h"
#include "tests/support/build_paths.h"

namespace irl::operators {
namespace {

// The library screwdriver, settled at the yaw.
struct Cell : test_support::SettledCell {
  explicit Cell(double yaw_deg)
      : SettledCell(runner::ObjectLibrary(irl::test_support::AssetsDir() + "/objects").Load("screwdriver"), yaw_deg) {}

  Eigen::Vector3d PartCentre(const std::string& part) const {
    const auto& ids = world->objects()[0];
    for (std::size_t i = 0; i < ids.part_names.size(); ++i) {
      if (ids.part_names[i] == part) return sim::GeomPose(*world, *state, ids.part_geoms[i]).translation();
    }
    return Eigen::Vector3d::Constant(NAN);
  }
};

class PinchAtYaw : public ::testing::TestWithParam<double> {};

TEST_P(PinchAtYaw, FingertipsStraddleTheHandleAcrossItsNarrowSide) {
  const Cell cell(GetParam());
  Eigen::Vector3d thumb, index;
  ASSERT_TRUE(PinchPoints(*cell.world, *cell.state, 0, "handle", nullptr, &thumb, &index));
  const Eigen::Vector3d centre = cell.PartCentre("handle");
  const Eigen::Vector3d mid = 0.5 * (thumb + index);
  EXPECT_LT((mid - centre).head<2>().norm(), 0.01) << "midpoint " << mid.transpose() << ", part " << centre.transpose();
  // Across the narrowest horizontal side: the fingers are on both sides of the 28 mm diameter,
  // perpendicular to the handle's long axis (the object's x axis turned by yaw).
  const Eigen::Vector3d span = index - thumb;
  const double yaw = GetParam() * M_PI / 180.0;
  const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
  EXPECT_LT(std::abs(span.head<2>().normalized().dot(axis)), 0.1) << span.transpose();
  EXPECT_GT(span.head<2>().norm(), 0.028 - 1e-3);
  EXPECT_LT(span.head<2>().norm(), 0.028 + 0.03);
  EXPECT_GT(thumb.z(), sim::kTableTopZ);
  EXPECT_GT(index.z(), sim::kTableTopZ);
}

INSTANTIATE_TEST_SUITE_P(Yaws, PinchAtYaw, ::testing::Values(0.0, 35.0, 90.0, 200.0));

TEST(Pinch, JitterIsAddedToEachFingertip) {
  const Cell cell(0.0);
  Eigen::Vector3d thumb0, index0, thumb, index;
  ASSERT_TRUE(PinchPoints(*cell.world, *cell.state, 0, "shaft", nullptr, &thumb0, &index0));
  int calls = 0;
  const auto jitter = [&calls] {
    ++calls;
    return Eigen::Vector3d(0.002 * calls, 0.0, 0.0);
  };
  ASSERT_TRUE(PinchPoints(*cell.world, *cell.state, 0, "shaft", jitter, &thumb, &index));
  EXPECT_EQ(calls, 2);
  EXPECT_NEAR(thumb.x() - thumb0.x(), 0.002, 1e-12);
  EXPECT_NEAR(index.x() - index0.x(), 0.004, 1e-12);
}

TEST(Pinch, UnknownPartIsRefused) {
  const Cell cell(0.0);
  Eigen::Vector3d thumb, index;
  EXPECT_FALSE(PinchPoints(*cell.world, *cell.state, 0, "blade", nullptr, &thumb, &index));
}

TEST(ScriptedOperator, InstructsOnceAtItsTimeWithTheGraspOfThePart) {
  const Cell cell(30.0);
  ScriptedOperator op("operator_1", {"screwdriver_1", "handle", 1.0});
  EXPECT_TRUE(op.Tick(0.98, *cell.world, *cell.state).instructions.empty());
  EXPECT_FALSE(op.instructed());
  const io::Heard heard = op.Tick(1.0, *cell.world, *cell.state);
  ASSERT_EQ(heard.instructions.size(), 1u);
  ASSERT_EQ(heard.speech.size(), 1u);
  EXPECT_EQ(heard.speech[0].text, "pick up the screwdriver by the handle");
  EXPECT_EQ(heard.speech[0].speaker, "operator:operator_1");
  const io::Instruction& ins = heard.instructions[0];
  EXPECT_EQ(ins.verb, "pickup");
  EXPECT_EQ(ins.object, "screwdriver");
  io::Grasp g;
  double width = 0;
  ASSERT_TRUE(sim::GraspForPart(*cell.world, *cell.state, 0, "handle", &g, &width));
  EXPECT_EQ(ins.grasp.x, g.x);
  EXPECT_EQ(ins.grasp.y, g.y);
  EXPECT_EQ(ins.grasp.theta, g.theta);
  EXPECT_TRUE(op.part_graspable());
  EXPECT_DOUBLE_EQ(op.part_width_m(), width);
  EXPECT_DOUBLE_EQ(op.instructed_at_s(), 1.0);
  EXPECT_TRUE(op.Tick(1.02, *cell.world, *cell.state).instructions.empty());  // once
}

TEST(ScriptedOperator, UnknownObjectSaysNothing) {
  const Cell cell(0.0);
  ScriptedOperator op("operator_1", {"cup_9", "body", 0.0});
  EXPECT_TRUE(op.Tick(1.0, *cell.world, *cell.state).speech.empty());
  EXPECT_FALSE(op.instructed());
}

}  // namespace
}  // namespace irl::operators
