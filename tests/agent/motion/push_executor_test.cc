// The push primitive (agent/motion/push_executor.h): its plan inside the bin, and executed on the
// simulated arm in the bin cell: a part in front of the pusher moves in the commanded direction,
// and a push towards a wall touches no wall and leaves every part inside the bin.
#include "agent/motion/push_executor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "agent/geometry/robot_model.h"
#include "agent/motion/drop_zone.h"
#include "agent/motion/motor_controller.h"
#include "sim/heap.h"
#include "tests/sim/bin_cell.h"

namespace irl::agent {
namespace {

TEST(PlanPush, DirectionsHeightAndClippingAtTheWalls) {
  const BinLayout bin;  // centre (0.75, 0), inner half-size 0.15
  for (int k = 0; k < kPushDirections; ++k) EXPECT_NEAR(PushDirectionAngle(k), k * M_PI / 4, 1e-15);
  const auto p = PlanPush({0.75, 0.0, 2}, bin);  // +y_B
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->start_B.z(), 0.015, 1e-12);  // fingertips 5 mm above the floor, 10 mm below the TCP
  EXPECT_NEAR(p->end_B.y(), 0.10, 1e-12);
  EXPECT_NEAR(p->end_B.x(), 0.75, 1e-12);
  EXPECT_NEAR(p->length_m, 0.10, 1e-12);
  EXPECT_FALSE(p->shortened);
  // From 7 cm off the +x wall, diagonally towards it: stops 25 mm inside the inner face.
  const auto q = PlanPush({0.75 + 0.08, 0.0, 1}, bin);
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->shortened);
  EXPECT_NEAR(q->end_B.x(), 0.75 + 0.125, 1e-12);
  EXPECT_NEAR(q->length_m, 0.045 * std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(PlanPush({0.75 + 0.13, 0.0, 4}, bin));  // starts too near the wall
  EXPECT_FALSE(PlanPush({0.75, 0.0, 8}, bin));
  EXPECT_FALSE(PlanPush({0.75, 0.0, -1}, bin));
}

// Runs the push closed-loop on the simulated arm; returns the robot-wall contacts seen.
int RunPush(sim::testing::BinCell& cell, PushExecutor& push, const Push& what) {
  const mjModel* m = cell.world->model();
  std::set<int> walls, others;
  for (const char* w : {"bin_wall_+x", "bin_wall_-x", "bin_wall_+y", "bin_wall_-y"}) walls.insert(mj_name2id(m, mjOBJ_GEOM, w));
  others.insert(mj_name2id(m, mjOBJ_GEOM, "table_top"));
  for (const sim::ObjectIds& ids : cell.world->objects()) others.insert(ids.part_geoms.begin(), ids.part_geoms.end());
  push.Start(what, cell.Observe());
  int robot_wall_contacts = 0;
  for (int tick = 0; tick < 2000 && !push.Done(); ++tick) {
    sim::ApplyCommand(*cell.world, *cell.state, push.Tick(cell.Observe()));
    sim::StepTick(*cell.world, *cell.state);
    const mjData* d = cell.state->data();
    for (int i = 0; i < d->ncon; ++i) {
      const int a = d->contact[i].geom1, b = d->contact[i].geom2;
      if ((walls.count(a) && !others.count(b)) || (walls.count(b) && !others.count(a))) ++robot_wall_contacts;
    }
  }
  return robot_wall_contacts;
}

Eigen::Vector2d ObjectXyB(const sim::testing::BinCell& cell, int object) {
  const sim::FreePose p = sim::ObjectPose(*cell.world, *cell.state, object);
  return (sim::BaseInWorld(*cell.world, *cell.state).inverse() * Eigen::Vector3d(p[0], p[1], p[2])).head<2>();
}

TEST(PushInTheBin, APartInFrontOfThePusherMovesInTheCommandedDirection) {
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  sim::testing::BinCell cell({"nut"}, 11);
  ASSERT_TRUE(cell.settle.settled);
  const BinLayout bin = sim::testing::CalibratedBin(*cell.world, *cell.state);
  const Eigen::Vector2d before = ObjectXyB(cell, 0);
  const int k = 3;  // 135 deg
  const Eigen::Vector2d u(std::cos(PushDirectionAngle(k)), std::sin(PushDirectionAngle(k)));
  const Eigen::Vector2d start = before - 0.035 * u;  // the pusher 35 mm behind the nut's centre
  PushExecutor push(robot, bin);
  EXPECT_EQ(RunPush(cell, push, {start.x(), start.y(), k}), 0);
  ASSERT_EQ(push.Phase(), "done");
  const Eigen::Vector2d moved = ObjectXyB(cell, 0) - before;
  EXPECT_GT(moved.dot(u), 0.04) << moved.transpose();            // most of the 10 cm less the 35 mm gap
  EXPECT_LT(std::abs(moved.x() * u.y() - moved.y() * u.x()), 0.5 * moved.norm()) << moved.transpose();  // within 30 deg
  EXPECT_EQ(cell.state->physics_warnings, 0);
}

TEST(PushInTheBin, TowardsAWallNothingPassesThroughIt) {
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  sim::testing::BinCell cell({"screw"}, 5);
  const BinLayout bin = sim::testing::CalibratedBin(*cell.world, *cell.state);
  // The screw 4 cm from the -y wall; the push runs 10 cm straight at the wall from 2 cm behind it.
  const sim::FreePose p = sim::ObjectPose(*cell.world, *cell.state, 0);
  sim::PlaceObject(*cell.world, *cell.state, 0,
                   sim::YawPose({sim::kWorkspaceCentreX, sim::kWorkspaceCentreY - 0.11, p[2]}, 0.0));
  sim::SettleObjects(*cell.world, *cell.state);
  const Eigen::Vector2d screw = ObjectXyB(cell, 0);
  PushExecutor push(robot, bin);
  EXPECT_EQ(RunPush(cell, push, {screw.x(), screw.y() + 0.03, 6}), 0);  // direction 6: -y_B
  ASSERT_EQ(push.Phase(), "done");
  ASSERT_TRUE(push.plan());
  EXPECT_TRUE(push.plan()->shortened);
  const Eigen::Vector2d after = ObjectXyB(cell, 0);
  EXPECT_LT(after.y(), screw.y() - 0.01);  // pushed towards the wall ...
  EXPECT_TRUE(sim::ObjectInBin(*cell.world, *cell.state, 0)) << after.transpose();  // ... not through it
  EXPECT_GT(after.y(), bin.centre_B.y() - bin.inner_half_size_m);
}

// The full tier: a nut pushed in each of the 8 directions from the same settled start moves along
// it. Prints the displacement along the direction and the angle between them.
TEST(PushFull, EveryDirectionMovesTheNutAlongIt) {
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  std::printf("%4s %10s %9s\n", "dir", "along_m", "err_deg");
  for (int k = 0; k < kPushDirections; ++k) {
    sim::testing::BinCell cell({"nut"}, 11);
    const BinLayout bin = sim::testing::CalibratedBin(*cell.world, *cell.state);
    const Eigen::Vector2d before = ObjectXyB(cell, 0);
    const Eigen::Vector2d u(std::cos(PushDirectionAngle(k)), std::sin(PushDirectionAngle(k)));
    const Eigen::Vector2d start = before - 0.035 * u;
    PushExecutor push(robot, bin);
    EXPECT_EQ(RunPush(cell, push, {start.x(), start.y(), k}), 0) << k;
    EXPECT_EQ(push.Phase(), "done") << k;
    const Eigen::Vector2d moved = ObjectXyB(cell, 0) - before;
    const double err = std::atan2(moved.x() * u.y() - moved.y() * u.x(), moved.dot(u)) * 180.0 / M_PI;
    std::printf("%4d %10.4f %9.2f\n", k, moved.dot(u), err);
    EXPECT_GT(moved.dot(u), 0.04) << k;
    EXPECT_LT(std::abs(err), 30.0) << k;
  }
}

TEST(DropZone, AGraspedPartIsTakenOutOfTheBinAndLetGoOverTheDropZone) {
  const geometry::RobotModel robot(sim::testing::UrdfPath());
  sim::testing::BinCell cell({"nut"}, 11);
  const BinLayout bin = sim::testing::CalibratedBin(*cell.world, *cell.state);
  const Eigen::Vector2d nut = ObjectXyB(cell, 0);
  GraspExecutorOptions grasp_options;
  grasp_options.table_z_B = bin.floor_z_B;
  grasp_options.lift_height_m = bin.wall_height_m + 0.08;  // the part clears the walls on the way out
  MotorController motor(robot, grasp_options);
  motor.Hold(cell.Observe());
  const io::Grasp grasp{nut.x(), nut.y(), bin.floor_z_B + 0.013, 0.0};
  int step = 0;  // 0: grasp, 1: to the drop zone, 2: open, 3: done
  for (int tick = 0; tick < 3000 && step < 3; ++tick) {
    const io::Observation obs = cell.Observe();
    if (!motor.Busy()) {
      if (step == 0 && !motor.grasp_report()) {
        motor.Grasp(grasp, obs);
      } else if (step == 0) {
        ASSERT_TRUE(motor.grasp_report()->sensed_success) << motor.Phase();
        ASSERT_TRUE(motor.MoveTcp(DropToolPose(bin, motor.grasp_report()->grasp.theta), obs, "to_drop_zone"));
        step = 1;
      } else if (step == 1) {
        motor.Gripper(0.0, obs);
        step = 2;
      } else {
        step = 3;
      }
    }
    sim::ApplyCommand(*cell.world, *cell.state, motor.Tick(obs));
    sim::StepTick(*cell.world, *cell.state);
  }
  ASSERT_EQ(step, 3);
  sim::SettleObjects(*cell.world, *cell.state);
  EXPECT_FALSE(sim::ObjectInBin(*cell.world, *cell.state, 0));
  const Eigen::Vector2d at = ObjectXyB(cell, 0);
  EXPECT_LT((at - bin.drop_zone_B).cwiseAbs().maxCoeff(), cell.world->spec().bin.drop_zone_half_size_m) << at.transpose();
}

}  // namespace
}  // namespace irl::agent
