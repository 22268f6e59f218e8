// Shape from depth, grasp from the map (argmax + PCA angle) and the conversion to B, cross-checked
// against agent/geometry/camera_geometry.h.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/synthetic_shapes.h"
#include "agent/geometry/camera_geometry.h"
#include "tests/support/build_paths.h"

namespace irl::agent::learning {
namespace {

double AngleDiffHalfTurn(double a, double b) {  // distance between two axis directions
  return std::abs(std::remainder(a - b, M_PI));
}

GraspMap PeakAt(int n, int col, int row) {
  GraspMap m;
  m.size = n;
  m.values.assign(n * n, -0.2f);
  m.values[row * n + col] = 0.9f;
  return m;
}

TEST(GraspFromMap, PcaAngleOfBarsAtKnownAngles) {
  for (double deg : {0.0, 30.0, 90.0, 135.0}) {
    PlacedShape bar;
    Primitive r;
    r.half = {20, 3};
    bar.primitives.push_back(r);
    bar.position = {31.5, 31.5};
    bar.yaw_rad = deg * M_PI / 180.0;  // the bar's axis at this angle in the image, atan2(dv, du)
    const TrainingExample ex = Rasterize(bar, 64);
    // Peak on the bar, off its centre along the axis.
    const int col = static_cast<int>(std::lround(31.5 + 8 * std::cos(bar.yaw_rad)));
    const int row = static_cast<int>(std::lround(31.5 + 8 * std::sin(bar.yaw_rad)));
    ASSERT_TRUE(ex.shape.at(col, row));
    const GraspPixel g = GraspFromMap(ex.shape, PeakAt(64, col, row));
    ASSERT_TRUE(g.valid);
    EXPECT_EQ(g.col, col);
    EXPECT_EQ(g.row, row);
    EXPECT_LT(AngleDiffHalfTurn(g.axis_angle_rad, bar.yaw_rad), 3.0 * M_PI / 180.0) << deg;
    EXPECT_LT(AngleDiffHalfTurn(g.closing_angle_rad, bar.yaw_rad + M_PI / 2), 3.0 * M_PI / 180.0) << deg;
    EXPECT_GT(g.closing_angle_rad, -M_PI / 2);
    EXPECT_LE(g.closing_angle_rad, M_PI / 2);
  }
}

TEST(GraspFromMap, TablePixelsNeverWinAndEmptyShapeIsInvalid) {
  PlacedShape bar;
  Primitive r;
  r.half = {10, 3};
  bar.primitives.push_back(r);
  bar.position = {31.5, 31.5};
  const TrainingExample ex = Rasterize(bar, 64);
  const GraspPixel g = GraspFromMap(ex.shape, PeakAt(64, 2, 2));  // peak on the table
  ASSERT_TRUE(g.valid);
  EXPECT_TRUE(ex.shape.at(g.col, g.row));
  EXPECT_FLOAT_EQ(g.value, -0.2f);
  ShapeImage empty = ex.shape;
  std::fill(empty.pixels.begin(), empty.pixels.end(), 0);
  EXPECT_FALSE(GraspFromMap(empty, PeakAt(64, 2, 2)).valid);
  GraspMap wrong;
  wrong.size = 32;
  wrong.values.assign(32 * 32, 0.f);
  EXPECT_THROW(GraspFromMap(ex.shape, wrong), std::invalid_argument);
}

// A wrist frame: camera 0.55 m above the table (z_B = 0.1), looking straight down, rotated by
// 20 deg about the vertical; a 40 mm tall box 120 x 24 mm centred at (0.78, -0.03) in B, its long
// axis at 35 deg in B's x-y plane, and a second small box elsewhere (another object).
struct Scene {
  io::RgbdFrame frame;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  double table_z = 0.1;
  Eigen::Vector2d centre{0.78, -0.03};
  double yaw = 35.0 * M_PI / 180.0;
};

Scene MakeScene() {
  Scene s;
  auto& k = s.frame.intrinsics;
  k.width = 640;
  k.height = 360;
  k.fx = k.fy = 469.0;
  k.cx = 319.5;
  k.cy = 179.5;
  Eigen::Matrix3d down;
  down << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  s.X_BC.linear() = Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * down;
  s.X_BC.translation() = Eigen::Vector3d(0.75, 0.0, s.table_z + 0.55);
  s.frame.rgb.assign(3 * 640 * 360, 0);
  s.frame.depth.assign(640 * 360, 0.0f);
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  for (int v = 0; v < 360; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray = s.X_BC.linear() * agent::geometry::PixelToCamera(u, v, 1.0, k);
      double depth = (s.table_z - s.X_BC.translation().z()) / ray.z();
      const double t = (s.table_z + 0.04 - s.X_BC.translation().z()) / ray.z();
      const Eigen::Vector3d p = s.X_BC.translation() + t * ray;
      const double dx = p.x() - s.centre.x(), dy = p.y() - s.centre.y();
      const double ox = c * dx + sn * dy, oy = -sn * dx + c * dy;
      if (std::abs(ox) < 0.06 && std::abs(oy) < 0.012) depth = t;
      if (std::abs(p.x() - 0.66) < 0.01 && std::abs(p.y() - 0.12) < 0.01) depth = t;  // the other object
      if (u < 3 && v < 3) depth = 0.0;  // no return: table
      s.frame.depth[v * 640 + u] = static_cast<float>(depth);
    }
  return s;
}

TEST(ShapeFromDepth, CropsTheObjectAndKeepsTheCropTransform) {
  const Scene s = MakeScene();
  ShapeOptions o;
  o.table_z_B = s.table_z;
  const Eigen::Vector3d centre_C = s.X_BC.inverse() * Eigen::Vector3d(s.centre.x(), s.centre.y(), s.table_z + 0.04);
  const Eigen::Vector2d centre_px = *agent::geometry::ProjectToPixel(centre_C, s.frame.intrinsics);
  const ShapeImage shape = ShapeFromDepth(s.frame, s.X_BC, o, centre_px);
  ASSERT_EQ(shape.size, 64);
  ASSERT_EQ(shape.stride, 3);
  EXPECT_NEAR(shape.metres_per_px, 3 * 0.55 / 469.0, 1e-4);
  // The box: 120 x 24 mm at 0.51 m from the camera ~ 110 x 22 full px ~ 37 x 7.4 crop px.
  EXPECT_NEAR(shape.ObjectPixels(), 37 * 7.4, 40);
  // The crop centre maps back to the object centre; the small box is dropped (largest component).
  const Eigen::Vector2d c_img = shape.CropToImage(31.5, 31.5);
  EXPECT_LT((c_img - centre_px).norm(), 2.0);
  // Every object crop pixel, seen through the crop transform, is on the box in B.
  int checked = 0;
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) {
      if (!shape.at(c, r)) continue;
      const Eigen::Vector2d uv = shape.CropToImage(c, r);
      const Eigen::Vector3d p = agent::geometry::PixelToBase(uv.x(), uv.y(), 0.51, s.frame.intrinsics, s.X_BC);
      const double dx = p.x() - s.centre.x(), dy = p.y() - s.centre.y();
      const double ox = std::cos(s.yaw) * dx + std::sin(s.yaw) * dy, oy = -std::sin(s.yaw) * dx + std::cos(s.yaw) * dy;
      EXPECT_LT(std::abs(ox), 0.06 + 0.004);
      EXPECT_LT(std::abs(oy), 0.012 + 0.004);
      ++checked;
    }
  EXPECT_GT(checked, 200);
  // Without a centre: the centroid of all object pixels (both boxes), the small one still dropped.
  const ShapeImage auto_centre = ShapeFromDepth(s.frame, s.X_BC, o);
  EXPECT_NEAR(auto_centre.ObjectPixels(), shape.ObjectPixels(), 10);
  io::RgbdFrame bad = s.frame;
  bad.depth.pop_back();
  EXPECT_THROW(ShapeFromDepth(bad, s.X_BC, o), std::invalid_argument);
}

TEST(ToBaseGrasp, PixelAndAngleMapToTheBaseFrame) {
  const Scene s = MakeScene();
  ShapeOptions o;
  o.table_z_B = s.table_z;
  const ShapeImage shape = ShapeFromDepth(s.frame, s.X_BC, o);
  // The target: 30 mm from the box centre along its axis, on the top face.
  const Eigen::Vector3d target_B(s.centre.x() + 0.03 * std::cos(s.yaw), s.centre.y() + 0.03 * std::sin(s.yaw),
                                 s.table_z + 0.04);
  const Eigen::Vector2d uv = *agent::geometry::ProjectToPixel(s.X_BC.inverse() * target_B, s.frame.intrinsics);
  const Eigen::Vector2d crop = shape.ImageToCrop(uv.x(), uv.y());
  const int col = static_cast<int>(std::lround(crop.x())), row = static_cast<int>(std::lround(crop.y()));
  const GraspPixel g = GraspFromMap(shape, PeakAt(64, col, row));
  ASSERT_TRUE(g.valid);
  GraspHeightOptions h;
  h.table_z_B = s.table_z;
  const io::Grasp grasp = ToBaseGrasp(g, s.frame, s.X_BC, h);
  EXPECT_NEAR(grasp.x, target_B.x(), 0.004);  // within about one crop pixel (3.5 mm)
  EXPECT_NEAR(grasp.y, target_B.y(), 0.004);
  EXPECT_NEAR(grasp.z, s.table_z + 0.02, 1e-3);  // object top minus half its height
  // The jaws close across the box's axis: theta = yaw + 90 deg (mod 180).
  EXPECT_LT(AngleDiffHalfTurn(grasp.theta, s.yaw + M_PI / 2), 5.0 * M_PI / 180.0) << grasp.theta;
  EXPECT_GT(grasp.theta, -M_PI / 2);
  EXPECT_LE(grasp.theta, M_PI / 2);
  // A flat object: z is held at the executor's floor above the table.
  io::RgbdFrame flat = s.frame;
  for (float& d : flat.depth)
    if (d > 0 && d < 0.52f) d = 0.548f;  // 2 mm tall
  h.table_margin_m = 0.001;
  EXPECT_NEAR(ToBaseGrasp(g, flat, s.X_BC, h).z, s.table_z + 0.013, 1e-9);
}

// Speckle (isolated wrong returns, much nearer the camera) around the grasp pixel: the robust
// height is the clean one within 2 mm, (x, y) too, while the raw rule (robust = false) climbs.
TEST(ToBaseGrasp, SpeckleAboveTheObjectDoesNotRaiseTheGrasp) {
  const Scene s = MakeScene();
  ShapeOptions o;
  o.table_z_B = s.table_z;
  const ShapeImage shape = ShapeFromDepth(s.frame, s.X_BC, o);
  const Eigen::Vector3d target_B(s.centre.x(), s.centre.y(), s.table_z + 0.04);
  const Eigen::Vector2d uv = *agent::geometry::ProjectToPixel(s.X_BC.inverse() * target_B, s.frame.intrinsics);
  const Eigen::Vector2d crop = shape.ImageToCrop(uv.x(), uv.y());
  const GraspPixel g = GraspFromMap(
      shape, PeakAt(64, static_cast<int>(std::lround(crop.x())), static_cast<int>(std::lround(crop.y()))));
  ASSERT_TRUE(g.valid);
  GraspHeightOptions h;
  h.table_z_B = s.table_z;
  const io::Grasp clean = ToBaseGrasp(g, s.frame, s.X_BC, h);
  GraspHeightOptions raw = h;
  raw.robust = false;
  const io::Grasp clean_raw = ToBaseGrasp(g, s.frame, s.X_BC, raw);
  EXPECT_NEAR(clean.z, clean_raw.z, 1e-3);  // clean frame: the robust rule is the raw one
  EXPECT_NEAR(clean.x, clean_raw.x, 1e-3);
  EXPECT_NEAR(clean.y, clean_raw.y, 1e-3);
  // Every 7th pixel of the window (isolated: no two neighbours), depth halved; the grasp pixel
  // itself too, so that the raw (x, y) anchor is a wrong return.
  io::RgbdFrame noisy = s.frame;
  const int w = noisy.intrinsics.width;
  const int u0 = static_cast<int>(std::lround(g.image_px.x())), v0 = static_cast<int>(std::lround(g.image_px.y()));
  int speckles = 0;
  for (int dv = -6; dv <= 6; ++dv)
    for (int du = -6; du <= 6; ++du) {
      if (((du + 13) + 3 * (dv + 13)) % 7 != 0 && !(du == 0 && dv == 0)) continue;
      float& d = noisy.depth[static_cast<std::size_t>(v0 + dv) * w + u0 + du];
      d *= 0.5f;
      ++speckles;
    }
  ASSERT_GT(speckles, 15);
  const io::Grasp robust = ToBaseGrasp(g, noisy, s.X_BC, h);
  EXPECT_NEAR(robust.z, clean.z, 0.002);
  EXPECT_NEAR(robust.x, clean.x, 0.002);
  EXPECT_NEAR(robust.y, clean.y, 0.002);
  const io::Grasp climbs = ToBaseGrasp(g, noisy, s.X_BC, raw);
  EXPECT_GT(climbs.z, clean.z + 0.05);  // half of a return ~27 cm above the table
}

TEST(GestureFromBase, ProjectsFingertipsLikeCameraGeometry) {
  const Scene s = MakeScene();
  const Eigen::Vector3d thumb(0.8, -0.02, s.table_z + 0.03), index(0.78, -0.05, s.table_z + 0.03);
  const FingertipGesture g = GestureFromBase(thumb, index, false, s.frame.intrinsics, s.X_BC);
  EXPECT_FALSE(g.authorised);
  EXPECT_LT((g.thumb_px - *agent::geometry::ProjectToPixel(s.X_BC.inverse() * thumb, s.frame.intrinsics)).norm(), 1e-9);
  EXPECT_LT((g.index_px - *agent::geometry::ProjectToPixel(s.X_BC.inverse() * index, s.frame.intrinsics)).norm(), 1e-9);
}

// The one grasp pipeline is the composition of its steps, with either rule: the thesis's is
// GraspFromMap, the default the gripper-aware grasp; the protocols and the agent run it.
TEST(GraspPipeline, IsShapePredictRuleAndBaseGrasp) {
  const Scene s = MakeScene();
  PlacedShape bar;
  Primitive r;
  r.half = {17, 3};
  bar.primitives.push_back(r);
  bar.position = {31.5, 31.5};
  TrainOptions t;
  t.encoder_file = std::string(irl::test_support::AssetsDir()) + "/learning/encoder.pt";
  t.tuples_per_demonstration = 64;
  t.epochs = 1;
  const AffordanceModel model = AffordanceModel::Train({Rasterize(bar, 64)}, t);

  GraspPipelineOptions po = PipelineOnTable(s.table_z);
  EXPECT_EQ(po.shape.table_z_B, s.table_z);
  EXPECT_EQ(po.height.table_z_B, s.table_z);
  EXPECT_EQ(po.rule, GraspRule::kGripperAware);
  ShapeOptions so;
  so.table_z_B = s.table_z;
  const ShapeImage shape = ShapeFromDepth(s.frame, s.X_BC, so);
  const GraspMap map = model.Predict(shape);
  GraspHeightOptions h;
  h.table_z_B = s.table_z;

  po.rule = GraspRule::kThesisArgmaxPca;
  const PipelineGrasp p = RunGraspPipeline(model, s.frame, s.X_BC, po);
  EXPECT_EQ(p.shape.pixels, shape.pixels);
  EXPECT_EQ(p.map.values, map.values);
  const GraspPixel g = GraspFromMap(shape, map);
  ASSERT_TRUE(p.pixel.valid);
  EXPECT_EQ(p.pixel.col, g.col);
  EXPECT_EQ(p.pixel.row, g.row);
  EXPECT_EQ(p.pixel.value, g.value);
  EXPECT_EQ(p.pixel.closing_angle_rad, g.closing_angle_rad);
  const io::Grasp expected = ToBaseGrasp(g, s.frame, s.X_BC, h);
  ASSERT_TRUE(p.grasp.has_value());
  EXPECT_EQ(p.grasp->x, expected.x);
  EXPECT_EQ(p.grasp->y, expected.y);
  EXPECT_EQ(p.grasp->z, expected.z);
  EXPECT_EQ(p.grasp->theta, expected.theta);
  EXPECT_FALSE(p.fell_back);

  po.rule = GraspRule::kGripperAware;
  const PipelineGrasp q = RunGraspPipeline(model, s.frame, s.X_BC, po);
  const GripperGrasp gg = GripperAwareGrasp(shape, map);
  ASSERT_TRUE(gg.pixel.valid);
  ASSERT_TRUE(q.pixel.valid);
  EXPECT_EQ(q.pixel.image_px, gg.pixel.image_px);
  EXPECT_EQ(q.pixel.closing_angle_rad, gg.pixel.closing_angle_rad);
  EXPECT_EQ(q.accepted, gg.accepted);
  EXPECT_FALSE(q.fell_back);
  ASSERT_TRUE(q.pads.has_value());
  EXPECT_EQ((*q.pads)[0].centre_crop, gg.pads[0].centre_crop);
  const io::Grasp eg = ToBaseGrasp(gg.pixel, s.frame, s.X_BC, h);
  ASSERT_TRUE(q.grasp.has_value());
  EXPECT_EQ(q.grasp->x, eg.x);
  EXPECT_EQ(q.grasp->theta, eg.theta);
  // The box is 120 mm long: the jaws never close along it (the stroke is 85 mm).
  EXPECT_GT(std::abs(std::remainder(q.grasp->theta - s.yaw, M_PI)), M_PI / 6);

  // Nothing of an object in view: no grasp pixel, no grasp, with either rule.
  io::RgbdFrame empty = s.frame;
  for (float& d : empty.depth) d = 0.0f;
  for (GraspRule rule : {GraspRule::kGripperAware, GraspRule::kThesisArgmaxPca}) {
    po.rule = rule;
    const PipelineGrasp none = RunGraspPipeline(model, empty, s.X_BC, po);
    EXPECT_FALSE(none.pixel.valid);
    EXPECT_FALSE(none.grasp.has_value());
    EXPECT_FALSE(none.pads.has_value());
    EXPECT_FALSE(none.fell_back);
  }
}

}  // namespace
}  // namespace irl::agent::learning
