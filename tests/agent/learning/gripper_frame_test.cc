// The gripper frame of a decision (agent/learning/gripper_frame.h) on synthetic bars at 3.5 mm per
// crop pixel, and the heights sensed on a synthetic wrist frame.
#include "agent/learning/gripper_frame.h"

#include <gtest/gtest.h>

#include <cmath>

#include "agent/geometry/camera_geometry.h"
#include "agent/learning/synthetic_shapes.h"
#include "tests/agent/learning/synthetic_fixtures.h"

namespace irl::agent::learning {
namespace {

using fixtures::Constant;
using fixtures::kMetresPerPx;

// A bar 2 half_x x 2 half_y px centred at crop (32, 32).
ShapeImage Bar(double half_x, double half_y) {
  PlacedShape s;
  s.primitives.push_back(fixtures::Rect({0, 0}, {half_x, half_y}, 1));
  s.position = {32, 32};
  return Rasterize(s, 64, kMetresPerPx).shape;
}

GraspPixel Decision(const ShapeImage& shape, double angle) {
  GraspPixel g;
  g.valid = true;
  g.col = g.row = 32;
  g.image_px = shape.CropToImage(32, 32);
  g.closing_angle_rad = angle;
  return g;
}

SensedHeights Flat(const ShapeImage& shape, float height_m, float missing) {
  SensedHeights h;
  h.height_m.assign(shape.pixels.size(), 0.0f);
  h.missing.assign(shape.pixels.size(), missing);
  for (std::size_t i = 0; i < h.height_m.size(); ++i)
    if (shape.pixels[i]) h.height_m[i] = height_m;
  return h;
}

int Count(const GripperFrame& f, int channel) {
  int k = 0;
  const std::size_t plane = static_cast<std::size_t>(f.size) * f.size;
  for (std::size_t i = 0; i < plane; ++i) k += f.channels[channel * plane + i] > 0.0f;
  return k;
}

TEST(GripperFrame, IsRotatedToTheClosingDirectionAndCentredOnTheGrasp) {
  // A horizontal bar closed across (+row) and a vertical bar closed across (+col): the same frame.
  const ShapeImage h = Bar(20, 3.5), v = Bar(3.5, 20);
  const GripperFrame fh = MakeGripperFrame(h, Constant(h, 0.5f), Decision(h, M_PI / 2.0), nullptr);
  const GripperFrame fv = MakeGripperFrame(v, Constant(v, 0.5f), Decision(v, 0.0), nullptr);
  ASSERT_EQ(fh.size, 40);
  ASSERT_EQ(fh.channels.size(), 4u * 40 * 40);
  int differ = 0;
  for (std::size_t i = 0; i < fh.channels.size(); ++i) differ += fh.channels[i] != fv.channels[i];
  EXPECT_LE(differ, 40);  // nearest-pixel rounding on the bars' edges
  // Along the closing direction (i) the bar is 24.5 mm ~ 8 cells wide; across (j) it spans the frame.
  const int mid = 20;
  int along = 0, across = 0;
  for (int k = 0; k < 40; ++k) {
    along += fv.channels[mid * 40 + k] > 0.0f;   // row j = mid, cells i
    across += fv.channels[k * 40 + mid] > 0.0f;  // column i = mid, cells j
  }
  EXPECT_NEAR(along, 8, 1);
  EXPECT_EQ(across, 40);
  EXPECT_FLOAT_EQ(fv.channels[40 * 40 + mid * 40 + mid], 0.5f);  // G
  // The pads: both drawn, one each side of the bar, none beyond the open stroke.
  ASSERT_TRUE(fv.pads.has_value());
  EXPECT_GT(Count(fv, 3), 0);
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i)
      if (fv.channels[3 * 1600 + j * 40 + i] > 0.0f) {
        EXPECT_GE(std::abs(i - 19.5) * 3.0, 12.0 - 4.0);  // outside the bar's half width (12 mm)
        EXPECT_LE(std::abs(i - 19.5) * 3.0, 12.0 + 6.0 + 4.0);
        EXPECT_LE(std::abs(j - 19.5) * 3.0, 11.0 + 3.0);  // within the pad's half width
      }
}

TEST(GripperFrame, ScalarsHeightsMissingReturnsAndWidth) {
  const ShapeImage v = Bar(3.5, 20);
  const GraspMap m = Constant(v, 0.2f);
  const GraspPixel d = Decision(v, 0.0);
  // No heights known: channel 2 and scalars 0-2 are 0; the width is the bar's over the stroke.
  const GripperFrame a = MakeGripperFrame(v, m, d, nullptr);
  EXPECT_EQ(Count(a, 2), 0);
  EXPECT_EQ(a.scalars[0], 0.0f);
  EXPECT_EQ(a.scalars[1], 0.0f);
  EXPECT_EQ(a.scalars[2], 0.0f);
  EXPECT_NEAR(a.scalars[3], 7 * kMetresPerPx / 0.085, 0.05);
  // 30 mm tall, half the returns missing, the grasp at 15 mm: 0.3 on the object, (15 - 30) / 100.
  SensedHeights s = Flat(v, 0.03f, 0.5f);
  s.grasp_z_above_table_m = 0.015;
  const GripperFrame b = MakeGripperFrame(v, m, d, &s);
  EXPECT_EQ(Count(b, 2), Count(b, 0));
  EXPECT_FLOAT_EQ(b.channels[2 * 1600 + 20 * 40 + 20], 0.3f);
  EXPECT_EQ(b.scalars[0], 1.0f);
  EXPECT_NEAR(b.scalars[1], -0.15f, 1e-6);
  EXPECT_NEAR(b.scalars[2], 0.5f, 1e-6);
  // Without the executed z, the pipeline's rule on the crop: max(30 / 2, 13) mm.
  s.grasp_z_above_table_m.reset();
  EXPECT_NEAR(GraspHeightAboveTable(s, v, d), 0.015, 1e-6);
  EXPECT_NEAR(MakeGripperFrame(v, m, d, &s).scalars[1], -0.15f, 1e-6);
  // Closing along a 140 mm bar: the finger lands on it at the open stroke, width 1, no pads.
  const GripperFrame c = MakeGripperFrame(v, m, Decision(v, M_PI / 2.0), nullptr);
  EXPECT_EQ(c.scalars[3], 1.0f);
  EXPECT_FALSE(c.pads.has_value());
  EXPECT_EQ(Count(c, 3), 0);
}

TEST(GripperFrame, BadInputThrows) {
  const ShapeImage v = Bar(3.5, 20);
  GraspMap m = Constant(v, 0.2f);
  SensedHeights s = Flat(v, 0.03f, 0.0f);
  s.missing.pop_back();
  EXPECT_THROW(MakeGripperFrame(v, m, Decision(v, 0.0), &s), std::invalid_argument);
  m.values.pop_back();
  EXPECT_THROW(MakeGripperFrame(v, m, Decision(v, 0.0), nullptr), std::invalid_argument);
  GripperFrameOptions o;
  o.pitch_m = 0.0;
  EXPECT_THROW(MakeGripperFrame(v, Constant(v, 0.2f), Decision(v, 0.0), nullptr, o), std::invalid_argument);
}

TEST(SenseHeights, MedianHeightAndMissingReturnsPerCropPixel) {
  // A camera 0.5 m above the table looking straight down; a 30 mm tall square 60 x 60 mm under it,
  // one full-image pixel of it without a return.
  io::RgbdFrame frame;
  auto& k = frame.intrinsics;
  k.width = 320;
  k.height = 240;
  k.fx = k.fy = 400.0;
  k.cx = 159.5;
  k.cy = 119.5;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d down;
  down << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  X_BC.linear() = down;
  X_BC.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  frame.rgb.assign(3 * 320 * 240, 0);
  frame.depth.assign(320 * 240, 0.5f);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) {
      const Eigen::Vector3d p = X_BC * agent::geometry::PixelToCamera(u, v, 0.47, k);
      if (std::abs(p.x()) < 0.03 && std::abs(p.y()) < 0.03) frame.depth[v * 320 + u] = 0.47f;
    }
  frame.depth[120 * 320 + 160] = 0.0f;
  ShapeOptions so;
  const ShapeImage shape = ShapeFromDepth(frame, X_BC, so);
  const SensedHeights h = SenseHeights(frame, X_BC, shape, 0.0);
  ASSERT_EQ(h.height_m.size(), shape.pixels.size());
  int on = 0;
  for (std::size_t i = 0; i < shape.pixels.size(); ++i) {
    if (!shape.pixels[i]) continue;
    ++on;
    EXPECT_NEAR(h.height_m[i], 0.03, 1e-3);
  }
  EXPECT_GT(on, 100);
  // The hole: one of the 3 x 3 full-image pixels of its crop pixel.
  const Eigen::Vector2d c = shape.ImageToCrop(160, 120);
  const std::size_t hole = static_cast<std::size_t>(std::lround(c.y())) * shape.size + std::lround(c.x());
  EXPECT_NEAR(h.missing[hole], 1.0 / 9.0, 1e-6);
  EXPECT_NEAR(h.height_m[hole], 0.03, 1e-3);
  EXPECT_EQ(h.missing[0], 0.0f);
  EXPECT_EQ(h.height_m[0], 0.0f);  // the table
  io::RgbdFrame bad = frame;
  bad.depth.pop_back();
  EXPECT_THROW(SenseHeights(bad, X_BC, shape, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace irl::agent::learning
