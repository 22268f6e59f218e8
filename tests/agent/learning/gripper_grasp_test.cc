// The gripper-aware grasp (agent/learning/gripper_grasp.h) on synthetic shapes at 3.5 mm per crop
// pixel: a pad of the thesis's argmax + PCA grasp lands on a prohibited neighbour where the
// gripper-aware grasp's pads press the authorised part only; the tool is centred on the chord;
// an object wider than the stroke has no grasp; a map with nothing but risky pixels gives a
// feasible but not accepted grasp; the same inputs give the same grasp; on a screw, the
// demonstrated pinch's width keeps the pads off its end faces and picks its head over its thread;
// the antipodal term closes square on the sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/gripper_grasp.h"
#include "agent/learning/synthetic_shapes.h"
#include "tests/agent/learning/synthetic_fixtures.h"

namespace irl::agent::learning {
namespace {

using fixtures::kMetresPerPx;
using fixtures::Rect;
using fixtures::ScrewOnTable;

// G = 0.8 x the label on object pixels, 0 on the table.
GraspMap MapFromLabels(const TrainingExample& ex) {
  GraspMap m;
  m.size = ex.shape.size;
  m.values.assign(ex.shape.pixels.size(), 0.0f);
  for (std::size_t i = 0; i < m.values.size(); ++i)
    if (ex.shape.pixels[i]) m.values[i] = 0.8f * ex.labels.labels[i];
  return m;
}

// A T: a head bar 5 x 15 px (17.5 x 52.5 mm) across the end of a 30 px handle 5 px wide; the
// head is authorised (+1), the handle prohibited (-1); the head's centre at crop (40, 32).
TrainingExample HeadOnHandle() {
  PlacedShape t;
  t.primitives.push_back(Rect({0, 0}, {2.5, 7}, 1));
  t.primitives.push_back(Rect({-17.5, 0}, {15, 2}, -1));
  t.position = {40, 32};
  return Rasterize(t, 64, kMetresPerPx);
}

// The labels of the object pixels a pad presses: centres within the pad's width and within
// `depth` px inward of its inner face.
std::vector<int> PressedLabels(const TrainingExample& ex, const PadPatch& pad, double depth) {
  std::vector<int> out;
  const Eigen::Vector2d d = pad.closing_dir_crop, n(-d.y(), d.x());
  const Eigen::Vector2d face = pad.centre_crop + pad.half_thickness_px * d;
  for (int row = 0; row < ex.shape.size; ++row)
    for (int col = 0; col < ex.shape.size; ++col) {
      if (!ex.shape.at(col, row)) continue;
      const Eigen::Vector2d q = Eigen::Vector2d(col, row) - face;
      if (std::abs(q.dot(n)) <= pad.half_width_px && q.dot(d) >= 0 && q.dot(d) <= depth)
        out.push_back(ex.labels.at(col, row));
    }
  return out;
}

TEST(GripperGrasp, PadsStayOffTheProhibitedNeighbourWhereArgmaxPcaDoesNot) {
  const TrainingExample ex = HeadOnHandle();
  GraspMap map = MapFromLabels(ex);
  map.values[32 * 64 + 40] = 0.9f;  // the argmax: the head's centre

  // The thesis's rule: the head bar dominates the local PCA, so the jaws close along the handle
  // and the pad on the handle's side comes down onto the handle (prohibited).
  const GraspPixel thesis = GraspFromMap(ex.shape, map);
  ASSERT_TRUE(thesis.valid);
  EXPECT_EQ(thesis.col, 40);
  EXPECT_EQ(thesis.row, 32);
  EXPECT_LT(std::abs(std::remainder(thesis.closing_angle_rad, M_PI)), 10.0 * M_PI / 180.0);
  const PadClosing tc = ClosePads(ex.shape, {thesis.col, thesis.row}, thesis.closing_angle_rad);
  EXPECT_TRUE(tc.blocked);
  EXPECT_FALSE(tc.feasible);

  // The gripper-aware rule closes on the head bar (across it at its end, where the pads are
  // clear of the handle, or along it); both pads press authorised pixels only.
  const GripperGrasp g = GripperAwareGrasp(ex.shape, map);
  ASSERT_TRUE(g.pixel.valid);
  EXPECT_TRUE(g.accepted);
  EXPECT_GT(g.feasible, 0);
  EXPECT_EQ(g.candidates, 8 * 16);
  const PadClosing again = ClosePads(ex.shape, g.pixel.image_px, g.pixel.closing_angle_rad);
  EXPECT_TRUE(again.feasible);
  EXPECT_NEAR(again.contact_minus, -again.contact_plus, 1e-9);  // centred on the chord
  for (const PadPatch& pad : g.pads) {
    const std::vector<int> labels = PressedLabels(ex, pad, 1.5);
    ASSERT_FALSE(labels.empty());
    for (int l : labels) EXPECT_EQ(l, 1);
  }
  EXPECT_NEAR(g.score, 0.8, 1e-6);
  EXPECT_FLOAT_EQ(g.pixel.value, static_cast<float>(g.score));
}

TEST(GripperGrasp, CentresTheToolOnTheChord) {
  // A bar 41 x 7 px (rows 29-35) and the map's peak near its lower edge (row 34).
  PlacedShape bar;
  bar.primitives.push_back(Rect({0, 0}, {20, 3}, 1));
  bar.position = {32, 32};
  const TrainingExample ex = Rasterize(bar, 64, kMetresPerPx);
  GraspMap map = MapFromLabels(ex);
  map.values[34 * 64 + 32] = 0.9f;
  GripperGraspOptions o;
  o.peaks = 1;
  o.angles = 2;  // along the bar (41 px: wider than the 24 px stroke) and across it
  const GripperGrasp g = GripperAwareGrasp(ex.shape, map, o);
  ASSERT_TRUE(g.pixel.valid);
  EXPECT_EQ(g.candidates, 2);
  EXPECT_EQ(g.feasible, 1);
  EXPECT_DOUBLE_EQ(g.pixel.closing_angle_rad, M_PI / 2);
  EXPECT_EQ(g.pixel.col, 32);
  EXPECT_EQ(g.pixel.row, 32);  // the chord's middle, not the peak's row
  EXPECT_NEAR(g.pixel.image_px.x(), 32.0, 1e-9);
  EXPECT_NEAR(g.pixel.image_px.y(), 32.0, 1e-9);
  // Pad 0 below row 29's top edge (28.5), pad 1 above row 35's bottom edge (35.5), one pad
  // thickness (6 mm) each, moving towards each other.
  const double ht = 0.5 * 0.006 / kMetresPerPx;
  EXPECT_NEAR(g.pads[0].centre_crop.y(), 28.5 - ht, 1e-9);
  EXPECT_NEAR(g.pads[1].centre_crop.y(), 35.5 + ht, 1e-9);
  EXPECT_NEAR(g.pads[0].closing_dir_crop.y(), 1.0, 1e-12);
  EXPECT_NEAR(g.pads[1].closing_dir_crop.y(), -1.0, 1e-12);
  EXPECT_NEAR(g.pads[0].half_width_px, 0.5 * 0.022 / kMetresPerPx, 1e-12);
  EXPECT_NEAR(g.pads[0].half_thickness_px, ht, 1e-12);
  EXPECT_NEAR(g.flush, 1.0, 1e-9);
}

TEST(GripperGrasp, NoGraspOnAnObjectWiderThanTheStroke) {
  // A disc 31 px across: 108 mm at 3.5 mm per pixel (the stroke is 85 mm), 31 mm at 1 mm.
  PlacedShape disc;
  Primitive p;
  p.kind = Primitive::Kind::kDisc;
  p.half = {15.5, 15.5};
  p.label = 1;
  disc.primitives.push_back(p);
  disc.position = {32, 32};
  // The one candidate position is the map's peak at the centre: every closing direction there
  // puts a finger on the disc at the open stroke.
  GripperGraspOptions o;
  o.peaks = 1;
  const TrainingExample wide = Rasterize(disc, 64, kMetresPerPx);
  GraspMap map = MapFromLabels(wide);
  map.values[32 * 64 + 32] = 0.9f;
  const GripperGrasp none = GripperAwareGrasp(wide.shape, map, o);
  EXPECT_FALSE(none.pixel.valid);
  EXPECT_EQ(none.feasible, 0);
  EXPECT_EQ(none.candidates, 16);
  const PadClosing blocked = ClosePads(wide.shape, {32, 32}, 0.0);
  EXPECT_TRUE(blocked.blocked);
  EXPECT_FALSE(blocked.feasible);
  const TrainingExample small = Rasterize(disc, 64, 0.001);
  map = MapFromLabels(small);
  map.values[32 * 64 + 32] = 0.9f;
  const GripperGrasp some = GripperAwareGrasp(small.shape, map, o);
  EXPECT_TRUE(some.pixel.valid);
  EXPECT_EQ(some.feasible, 16);
}

TEST(GripperGrasp, OnlyRiskyPixelsGiveAFeasibleButRejectedGrasp) {
  PlacedShape bar;
  bar.primitives.push_back(Rect({0, 0}, {8, 3}, 1));
  bar.position = {32, 32};
  const TrainingExample ex = Rasterize(bar, 64, kMetresPerPx);
  GraspMap map = MapFromLabels(ex);
  for (float& v : map.values) v = v > 0 ? 0.05f : 0.0f;  // unlabelled-looking
  GripperGraspOptions o;
  o.min_pad_value = 0.2;
  const GripperGrasp g = GripperAwareGrasp(ex.shape, map, o);
  ASSERT_TRUE(g.pixel.valid);
  EXPECT_FALSE(g.accepted);
  EXPECT_NEAR(g.min_pressed, 0.05, 1e-6);
  o.min_pad_value = 0.0;
  EXPECT_TRUE(GripperAwareGrasp(ex.shape, map, o).accepted);
}

TEST(GripperGrasp, DeterministicWithTiesToTheFirstCandidate) {
  const TrainingExample ex = HeadOnHandle();
  const GraspMap map = MapFromLabels(ex);  // a flat map: many equal scores
  const GripperGrasp a = GripperAwareGrasp(ex.shape, map);
  const GripperGrasp b = GripperAwareGrasp(ex.shape, map);
  ASSERT_TRUE(a.pixel.valid);
  EXPECT_EQ(a.pixel.col, b.pixel.col);
  EXPECT_EQ(a.pixel.row, b.pixel.row);
  EXPECT_EQ(a.pixel.image_px, b.pixel.image_px);
  EXPECT_EQ(a.pixel.closing_angle_rad, b.pixel.closing_angle_rad);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.rank, b.rank);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(a.pads[i].centre_crop, b.pads[i].centre_crop);
  EXPECT_TRUE(a.accepted);
  for (const PadPatch& pad : a.pads)
    for (int l : PressedLabels(ex, pad, 1.5)) EXPECT_EQ(l, 1);
}

// A screw lying on the table, axis along the crop's columns: head 2-3 x 5 px (about 9 x 17.5 mm,
// G 0.8), thread 12 x 3 px (about 42 x 10.5 mm, G -0.8). The map is off at the object's
// boundary, as a network's is: the head's two long sides only 0.3, the thread's tip 0.9. Closing
// along the axis presses the head's end face and the tip: the best rank without a chord limit.
// The person's pinch spans the head (22 mm): with the chord limit of that pinch, the pads close
// across the head.
TEST(GripperGrasp, ChordLimitKeepsThePadsOffTheEndFaces) {
  const TrainingExample ex = ScrewOnTable();
  GraspMap map = MapFromLabels(ex);
  int tip = 0, top = 64, bottom = -1;
  for (int row = 0; row < 64; ++row)
    for (int col = 0; col < 64; ++col)
      if (ex.shape.at(col, row)) {
        tip = std::max(tip, col);
        top = std::min(top, row);
        bottom = std::max(bottom, row);
      }
  for (int row = 0; row < 64; ++row)
    for (int col = 0; col < 64; ++col) {
      float& v = map.values[static_cast<std::size_t>(row) * 64 + col];
      if (ex.shape.at(col, row) && col == tip) v = 0.9f;
      if (ex.shape.at(col, row) && (row == top || row == bottom)) v = 0.3f;
    }

  const GripperGrasp free = GripperAwareGrasp(ex.shape, map);
  ASSERT_TRUE(free.pixel.valid);
  EXPECT_TRUE(free.accepted);
  EXPECT_GT(std::abs(std::cos(free.pixel.closing_angle_rad)), std::cos(M_PI / 4));  // along the axis
  EXPECT_GT(free.chord_m, 0.04);  // head face to thread tip

  GripperGraspOptions o;
  o.pinch_widths_m = {0.022};
  o.width_weight = 0.0;  // the chord limit alone
  const GripperGrasp held = GripperAwareGrasp(ex.shape, map, o);
  ASSERT_TRUE(held.pixel.valid);
  EXPECT_TRUE(held.accepted);
  EXPECT_TRUE(held.short_chord);
  EXPECT_LE(held.chord_m, o.chord_factor * 0.022);
  EXPECT_LT(std::abs(std::cos(held.pixel.closing_angle_rad)), std::cos(M_PI / 4));  // across it
  for (const PadPatch& pad : held.pads)
    for (int l : PressedLabels(ex, pad, 0.5)) EXPECT_EQ(l, 1);

  // A limit no candidate meets: the best chord still closes, not accepted.
  o.pinch_widths_m = {0.003};
  const GripperGrasp none = GripperAwareGrasp(ex.shape, map, o);
  ASSERT_TRUE(none.pixel.valid);
  EXPECT_FALSE(none.accepted);
  EXPECT_FALSE(none.short_chord);
}

// Where the map cannot tell a screw's head from its thread (G flat over the screw), the chord
// that matches the person's pinch width (the head, 17.5 mm) wins over the thread's (10.5 mm).
TEST(GripperGrasp, PinchWidthPicksThePartThePersonHeld) {
  const TrainingExample ex = ScrewOnTable();
  GraspMap flat = MapFromLabels(ex);
  for (std::size_t i = 0; i < flat.values.size(); ++i) flat.values[i] = ex.shape.pixels[i] ? 0.1f : 0.0f;
  GripperGraspOptions o;
  o.pinch_widths_m = {PinchWidth({0, 0, 0}, {0.0175 + 0.014, 0, 0}, 0.007)};
  const GripperGrasp g = GripperAwareGrasp(ex.shape, flat, o);
  ASSERT_TRUE(g.pixel.valid);
  EXPECT_NEAR(g.chord_m, 0.0175, 0.004);
  for (const PadPatch& pad : g.pads)
    for (int l : PressedLabels(ex, pad, 0.5)) EXPECT_EQ(l, 1);
  o.pinch_widths_m = {0.0105};  // a pinch of the thread: the pads close on the thread
  const GripperGrasp t = GripperAwareGrasp(ex.shape, flat, o);
  for (const PadPatch& pad : t.pads)
    for (int l : PressedLabels(ex, pad, 0.5)) EXPECT_EQ(l, -1);
}

TEST(GripperGrasp, PinchWidth) {
  EXPECT_NEAR(PinchWidth({0, 0, 0}, {0.036, 0, 0}, 0.007), 0.022, 1e-12);
  EXPECT_EQ(PinchWidth({0, 0, 0}, {0.01, 0, 0}, 0.007), 0.0);
  const TrainingExample ex = HeadOnHandle();
  GripperGraspOptions o;
  o.pinch_widths_m = {0.0};  // ignored: as if no pinch were known
  const GripperGrasp a = GripperAwareGrasp(ex.shape, MapFromLabels(ex), o);
  const GripperGrasp b = GripperAwareGrasp(ex.shape, MapFromLabels(ex));
  EXPECT_EQ(a.rank, b.rank);
  EXPECT_EQ(a.pixel.image_px, b.pixel.image_px);
}

TEST(GripperGrasp, RejectsBadInput) {
  const TrainingExample ex = HeadOnHandle();
  GraspMap wrong;
  wrong.size = 32;
  wrong.values.assign(32 * 32, 0.f);
  EXPECT_THROW(GripperAwareGrasp(ex.shape, wrong), std::invalid_argument);
  GripperGraspOptions o;
  o.angles = 0;
  EXPECT_THROW(GripperAwareGrasp(ex.shape, MapFromLabels(ex), o), std::invalid_argument);
  ShapeImage empty = ex.shape;
  std::fill(empty.pixels.begin(), empty.pixels.end(), 0);
  EXPECT_FALSE(GripperAwareGrasp(empty, MapFromLabels(ex)).pixel.valid);
}

// The contacts' antipodal alignment: on a disc every closing through the centre meets the outline
// square on; on a screw lying at 45 deg under a map that cannot tell head from thread, the term
// picks the closing across the axis over the oblique ones that catch the head's corners.
TEST(GripperGrasp, AntipodalTermClosesSquareOnTheSides) {
  const TrainingExample round = fixtures::DiscAtCentre(6);
  GripperGraspOptions o;
  o.angles = 8;
  o.antipodal_weight = 1.0;
  const GripperGrasp g = GripperAwareGrasp(round.shape, fixtures::Constant(round.shape, 0.5f), o);
  ASSERT_TRUE(g.pixel.valid);
  EXPECT_GT(g.antipodal, 0.9);

  PlacedShape screw;
  screw.primitives.push_back(Rect({0, 0}, {1.5, 2.5}, 1));
  screw.primitives.push_back(Rect({7, 0}, {5.5, 1.5}, -1));
  screw.position = {28, 28};
  screw.yaw_rad = M_PI / 4;
  const TrainingExample ex = Rasterize(screw, 64, kMetresPerPx);
  const GraspMap flat = fixtures::Constant(ex.shape, 0.1f);
  const GripperGrasp square = GripperAwareGrasp(ex.shape, flat, o);
  ASSERT_TRUE(square.pixel.valid);
  const double off_axis = std::abs(std::cos(square.pixel.closing_angle_rad - screw.yaw_rad));
  EXPECT_LT(off_axis, std::cos(M_PI / 2 - M_PI / 8 - 1e-6));  // within 22.5 deg of across the axis
  EXPECT_GT(square.antipodal, 0.8);
  o.antipodal_weight = 0.0;
  EXPECT_LE(GripperAwareGrasp(ex.shape, flat, o).antipodal, square.antipodal);
}

}  // namespace
}  // namespace irl::agent::learning
