// The object's major axis in a crop and a pinch's closing and position relative to it
// (agent/learning/shape_axis.h), and the gripper grasp's axis and position terms
// (GripperGraspOptions::axis_weight, position_weight).
#include <gtest/gtest.h>

#include <cmath>

#include "agent/learning/gripper_grasp.h"
#include "agent/learning/shape_axis.h"
#include "tests/agent/learning/synthetic_fixtures.h"

namespace irl::agent::learning {
namespace {

using fixtures::Rect;

// A screw (head 2 x 5 px, thread 11 x 3 px) lying at `yaw` about crop (32, 32), with `other`
// a second object in the crop when true (a long bar far from the centre).
TrainingExample Screw(double yaw, bool other = false) {
  PlacedShape s;
  s.primitives.push_back(Rect({0, 0}, {1, 2.5}, 1));
  s.primitives.push_back(Rect({6.5, 0}, {5.5, 1.5}, -1));
  s.position = {32, 32};
  s.yaw_rad = yaw;
  TrainingExample ex = Rasterize(s, 64, fixtures::kMetresPerPx);
  if (other) {  // a bar across the crop's top rows, at right angles to nothing in particular
    for (int row = 2; row < 6; ++row)
      for (int col = 4; col < 60; ++col) ex.shape.pixels[static_cast<std::size_t>(row) * 64 + col] = 1;
  }
  return ex;
}

double AxialDiff(double a, double b) { return std::abs(std::remainder(a - b, M_PI)); }

TEST(ShapeAxis, FollowsTheObjectUnderTheCentreNotItsNeighbour) {
  for (double yaw : {0.0, 0.5, 1.2, 2.4}) {
    const ShapeAxis a = MajorAxis(Screw(yaw).shape);
    ASSERT_TRUE(a.valid);
    EXPECT_LT(AxialDiff(a.angle_rad, yaw), 0.08) << yaw;
    EXPECT_GT(a.anisotropy, 0.7);
    const ShapeAxis b = MajorAxis(Screw(yaw, true).shape);
    EXPECT_NEAR(b.angle_rad, a.angle_rad, 1e-12);  // the bar is another component
  }
  EXPECT_LT(MajorAxis(fixtures::DiscAtCentre(8).shape).anisotropy, 0.05);
  ShapeImage empty = Screw(0).shape;
  std::fill(empty.pixels.begin(), empty.pixels.end(), 0);
  EXPECT_FALSE(MajorAxis(empty).valid);
}

TEST(ShapeAxis, PinchAngleIsRelativeToTheAxis) {
  // A pinch across the head (at right angles to the screw) reads pi/2 whatever the screw's yaw.
  for (double yaw : {0.0, 0.7, 2.0}) {
    const TrainingExample ex = Screw(yaw);
    FingertipGesture g;
    const Eigen::Vector2d across(-std::sin(yaw), std::cos(yaw));
    g.thumb_px = ex.shape.CropToImage(32 - 4 * across.x(), 32 - 4 * across.y());
    g.index_px = ex.shape.CropToImage(32 + 4 * across.x(), 32 + 4 * across.y());
    const std::optional<PinchOnAxis> a = PinchOnShapeAxis(ex.shape, g);
    ASSERT_TRUE(a.has_value() && a->closing_rad.has_value());
    EXPECT_LT(AxialDiff(*a->closing_rad, M_PI / 2), 0.08) << yaw;
    g.index_px = g.thumb_px;
    ASSERT_TRUE(PinchOnShapeAxis(ex.shape, g).has_value());
    EXPECT_FALSE(PinchOnShapeAxis(ex.shape, g)->closing_rad.has_value());
  }
}

// Under a map that cannot tell head from thread, the axis term makes the pads close as the
// person did relative to the screw (across it), at a yaw the angle grid does not contain.
TEST(ShapeAxis, AxisTermClosesAsThePersonDidRelativeToThePart) {
  const double yaw = 0.6;
  const TrainingExample ex = Screw(yaw);
  const GraspMap flat = fixtures::Constant(ex.shape, 0.1f);
  GripperGraspOptions o;
  o.pinch_axis_angles_rad = {M_PI / 2};
  o.axis_weight = 1.0;
  const GripperGrasp across = GripperAwareGrasp(ex.shape, flat, o);
  ASSERT_TRUE(across.pixel.valid);
  EXPECT_LT(AxialDiff(across.pixel.closing_angle_rad, yaw + M_PI / 2), M_PI / 16 + 1e-9);
  o.pinch_axis_angles_rad = {0.0};  // a person who pinched the screw end to end
  const GripperGrasp along = GripperAwareGrasp(ex.shape, flat, o);
  ASSERT_TRUE(along.pixel.valid);
  EXPECT_LT(AxialDiff(along.pixel.closing_angle_rad, yaw), M_PI / 8);
}

// Crop point `along` px from the screw's head centre along the screw (thread side +).
Eigen::Vector2d OnScrew(double yaw, double along) {
  return Eigen::Vector2d(32 + along * std::cos(yaw), 32 + along * std::sin(yaw));
}

TEST(ShapeAxis, PositionIsTowardsTheHeavierEndWhateverTheYaw) {
  for (double yaw : {0.0, 0.7, 2.0, 3.5, 5.0}) {
    const ShapeAxis a = MajorAxis(Screw(yaw).shape);
    ASSERT_TRUE(a.valid);
    EXPECT_GT(std::abs(a.end_contrast), 0.1) << yaw;
    EXPECT_NEAR(a.half_length_px, 6.5, 1.0) << yaw;
    EXPECT_GT(AxialPosition(a, OnScrew(yaw, 0.0)), 0.7) << yaw;     // the head
    EXPECT_LT(AxialPosition(a, OnScrew(yaw, 11.0)), -0.7) << yaw;   // the thread's tip
    EXPECT_NEAR(AxialPosition(a, OnScrew(yaw, 5.5)), 0.0, 0.2) << yaw;
  }
  EXPECT_EQ(AxialPosition(ShapeAxis{}, {32, 32}), 0.0);
}

// Under a map that cannot tell head from tip, the position term closes where the person pinched.
TEST(ShapeAxis, PositionTermClosesWhereThePersonPinched) {
  for (double yaw : {0.4, 3.6}) {
    const TrainingExample ex = Screw(yaw);
    const GraspMap flat = fixtures::Constant(ex.shape, 0.1f);
    for (double at : {0.0, 10.0}) {  // the head, then near the thread's tip
      FingertipGesture g;
      const Eigen::Vector2d c = OnScrew(yaw, at), across(-std::sin(yaw), std::cos(yaw));
      g.thumb_px = ex.shape.CropToImage(c.x() - 4 * across.x(), c.y() - 4 * across.y());
      g.index_px = ex.shape.CropToImage(c.x() + 4 * across.x(), c.y() + 4 * across.y());
      const std::optional<PinchOnAxis> on = PinchOnShapeAxis(ex.shape, g);
      ASSERT_TRUE(on.has_value());
      const std::optional<double> u = on->position;
      GripperGraspOptions o;
      o.pinch_axis_angles_rad = {M_PI / 2};
      o.pinch_axis_positions = {*u};
      o.position_weight = 1.0;
      o.peaks = 16;
      o.peak_separation_m = 2 * fixtures::kMetresPerPx;
      const GripperGrasp chosen = GripperAwareGrasp(ex.shape, flat, o);
      ASSERT_TRUE(chosen.pixel.valid);
      const Eigen::Vector2d at_px = ex.shape.ImageToCrop(chosen.pixel.image_px.x(), chosen.pixel.image_px.y());
      const double along = (at_px - OnScrew(yaw, 0.0)).dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
      EXPECT_NEAR(along, at, 2.5) << "yaw " << yaw << " pinched at " << at;
    }
  }
  // A map slightly negative over the head, slightly positive over the thread (a wrong map): the
  // lowest pressed G costs the head candidates a little rank, not their place; a strongly
  // negative head is left alone.
  const double yaw = 0.4;
  const TrainingExample ex0 = Screw(yaw);
  FingertipGesture g;
  const Eigen::Vector2d across(-std::sin(yaw), std::cos(yaw));
  g.thumb_px = ex0.shape.CropToImage(32 - 4 * across.x(), 32 - 4 * across.y());
  g.index_px = ex0.shape.CropToImage(32 + 4 * across.x(), 32 + 4 * across.y());
  GripperGraspOptions o;
  o.pinch_axis_angles_rad = {M_PI / 2};
  o.pinch_axis_positions = {PinchOnShapeAxis(ex0.shape, g)->position};
  for (float head : {-0.05f, -1.0f}) {
    GraspMap wrong = fixtures::Constant(ex0.shape, 0.05f);
    for (int i = 0; i < 64 * 64; ++i)
      if (ex0.labels.labels[static_cast<std::size_t>(i)] > 0) wrong.values[static_cast<std::size_t>(i)] = head;
    const GripperGrasp chosen = GripperAwareGrasp(ex0.shape, wrong, o);
    ASSERT_TRUE(chosen.pixel.valid);
    const Eigen::Vector2d at_px = ex0.shape.ImageToCrop(chosen.pixel.image_px.x(), chosen.pixel.image_px.y());
    const double along = (at_px - OnScrew(yaw, 0.0)).dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
    if (head > -0.5f) {
      EXPECT_LT(along, 2.5);
      EXPECT_FALSE(chosen.accepted);
    } else {
      EXPECT_GT(along, 3.0);
    }
  }
  GripperGraspOptions bad;
  bad.position_tolerance = 0.0;
  const TrainingExample ex = Screw(0.0);
  EXPECT_THROW(GripperAwareGrasp(ex.shape, fixtures::Constant(ex.shape, 0.1f), bad), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::learning
