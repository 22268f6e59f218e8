// The pads' contact check (agent/learning/contact_check.h) on synthetic shapes at 3.5 mm per crop
// pixel: what each pad presses, the label rule (authorised part, prohibited or foreign contact,
// no closing) and the score's order.
#include "agent/learning/contact_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/synthetic_shapes.h"
#include "tests/agent/learning/synthetic_fixtures.h"

namespace irl::agent::learning {
namespace {

using fixtures::Constant;
using fixtures::kMetresPerPx;
using fixtures::Rect;

// A horizontal bar 40 x 7 px (140 x 24.5 mm) centred at crop (32, 32), labelled `label`.
TrainingExample Bar(std::int8_t label) {
  PlacedShape s;
  s.primitives.push_back(Rect({0, 0}, {20, 3.5}, label));
  s.position = {32, 32};
  return Rasterize(s, 64, kMetresPerPx);
}

// The pads closing across the bar (along +row) at its centre.
std::array<PadPatch, 2> AcrossBar(const ShapeImage& shape) {
  const PadClosing c = ClosePads(shape, {32, 32}, M_PI / 2.0);
  EXPECT_TRUE(c.feasible);
  return c.pads;
}

GraspPixel At(int col, int row) {
  GraspPixel g;
  g.valid = true;
  g.col = col;
  g.row = row;
  g.closing_angle_rad = M_PI / 2.0;
  return g;
}

TEST(ContactCheck, EachPadPressesTheBarsFacingSide) {
  const TrainingExample bar = Bar(1);
  const auto pads = AcrossBar(bar.shape);
  const auto pressed = PressedPixels(bar.shape, pads);
  for (int k = 0; k < 2; ++k) {
    ASSERT_FALSE(pressed[k].empty());
    // 22 mm wide pads at 3.5 mm / px: about 6 to 8 columns of one edge row.
    EXPECT_GE(pressed[k].size(), 5u);
    EXPECT_LE(pressed[k].size(), 10u);
    int first_row = pressed[k].front() / 64;
    for (int i : pressed[k]) {
      EXPECT_EQ(i / 64, first_row) << "pad " << k;
      EXPECT_TRUE(bar.shape.pixels[i]);
      EXPECT_LE(std::abs(i % 64 - 32), 4);
    }
  }
  EXPECT_LT(pressed[0].front() / 64, pressed[1].front() / 64);  // pad 0 comes from -row
}

TEST(ContactCheck, LabelRuleNeedsBothPadsOnThePartAndNoBadContact) {
  const TrainingExample bar = Bar(1);
  const auto pads = AcrossBar(bar.shape);
  const GraspPixel g = At(32, 32);
  EXPECT_FALSE(ContactWrong(bar.shape, bar.labels, g, pads));
  // Unlabelled (0) under the pads: held by something else than the demonstrated part.
  EXPECT_TRUE(ContactWrong(bar.shape, Bar(0).labels, g, pads));
  // One prohibited pressed pixel, or one on another object, is enough.
  const auto pressed = PressedPixels(bar.shape, pads);
  LabelMap one_bad = bar.labels;
  one_bad.labels[pressed[1].back()] = -1;
  EXPECT_TRUE(ContactWrong(bar.shape, one_bad, g, pads));
  std::vector<std::uint8_t> foreign(bar.shape.pixels.size(), 0);
  foreign[pressed[0].front()] = 1;
  EXPECT_TRUE(ContactWrong(bar.shape, bar.labels, g, pads, &foreign));
  // Half a pad's pixels unlabelled still holds (min_authorised_fraction 0.5); all of one pad's does not.
  LabelMap half = bar.labels;
  for (std::size_t k = 0; k < pressed[0].size() / 2; ++k) half.labels[pressed[0][k]] = 0;
  EXPECT_FALSE(ContactWrong(bar.shape, half, g, pads));
  for (int i : pressed[0]) half.labels[i] = 0;
  EXPECT_TRUE(ContactWrong(bar.shape, half, g, pads));
  // No closing, no decision.
  EXPECT_TRUE(ContactWrong(bar.shape, bar.labels, g, std::nullopt));
  EXPECT_TRUE(ContactWrong(bar.shape, bar.labels, GraspPixel{}, pads));
  EXPECT_THROW(ContactWrong(bar.shape, LabelMap{}, g, pads), std::invalid_argument);
}

TEST(ContactCheck, RiskRanksWhatThePadsPress) {
  const TrainingExample bar = Bar(1);
  const auto pads = AcrossBar(bar.shape);
  const GraspPixel g = At(32, 32);
  EXPECT_NEAR(ContactRisk(bar.shape, Constant(bar.shape, 1.0f), g, pads), 0.0, 1e-12);
  EXPECT_NEAR(ContactRisk(bar.shape, Constant(bar.shape, 0.6f), g, pads), 0.2, 1e-6);
  EXPECT_NEAR(ContactRisk(bar.shape, Constant(bar.shape, -1.0f), g, pads), 1.0, 1e-12);
  // One low pressed pixel raises the risk (the worst contact counts).
  GraspMap dip = Constant(bar.shape, 0.6f);
  dip.values[PressedPixels(bar.shape, pads)[0].front()] = -0.6f;
  EXPECT_GT(ContactRisk(bar.shape, dip, g, pads), 0.2 + 0.2);
  EXPECT_EQ(ContactRisk(bar.shape, dip, g, std::nullopt), 1.0);
}

// The T of gripper_grasp_test: a head bar authorised, the handle prohibited; the thesis's
// argmax + PCA grasp cannot close (a finger lands on the handle), the pipeline's grasp presses
// the head only.
TEST(ContactCheck, PipelineGraspOnTheHeadIsRightTheThesisGraspIsNot) {
  PlacedShape t;
  t.primitives.push_back(Rect({0, 0}, {2.5, 7}, 1));
  t.primitives.push_back(Rect({-17.5, 0}, {15, 2}, -1));
  t.position = {40, 32};
  const TrainingExample ex = Rasterize(t, 64, kMetresPerPx);
  GraspMap map;
  map.size = 64;
  map.values.assign(ex.shape.pixels.size(), 0.0f);
  for (std::size_t i = 0; i < map.values.size(); ++i)
    if (ex.shape.pixels[i]) map.values[i] = 0.8f * ex.labels.labels[i];
  map.values[32 * 64 + 40] = 0.9f;
  GraspPipelineOptions thesis;
  thesis.rule = GraspRule::kThesisArgmaxPca;
  const GraspDecision a = DecideGrasp(ex.shape, map, thesis);
  EXPECT_TRUE(ContactWrong(ex.shape, ex.labels, a.pixel, a.pads));
  const GraspDecision b = DecideGrasp(ex.shape, map);
  ASSERT_TRUE(b.pads.has_value());
  EXPECT_FALSE(ContactWrong(ex.shape, ex.labels, b.pixel, b.pads));
  EXPECT_LT(ContactRisk(ex.shape, map, b.pixel, b.pads), ContactRisk(ex.shape, map, a.pixel, a.pads));
}

}  // namespace
}  // namespace irl::agent::learning
