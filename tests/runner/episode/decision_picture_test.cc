// The decision pictures (runner/episode/decision_picture.h): the PNG decodes back to three
// scaled panels, the panels' colours say what the arrays hold (a prohibited label is red, an
// authorised one green, the map's -1 / 0 / +1 red / white / green), the grasp cross is blue at
// the grasp pixel and the pads are yellow outlines where given, on I and on G only.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "runner/episode/decision_picture.h"

namespace irl::runner {
namespace {

constexpr int kN = 64;
constexpr int kS = kDecisionPictureScale;
constexpr int kLabelsX = kN * kS + kPanelGapPx;      // first output column of the L panel
constexpr int kMapX = 2 * (kN * kS + kPanelGapPx);   // of the G panel

int At(int col, int row) { return row * kN + col; }

// An object square with a table corner, one prohibited and one authorised label pixel, three map
// values on the object and one on the table; a grasp at (50, 12) closing along the columns.
DecisionPictureInput Input() {
  DecisionPictureInput in;
  in.size = kN;
  in.shape.assign(kN * kN, 0);
  for (int row = 5; row < 60; ++row)
    for (int col = 5; col < 60; ++col) in.shape[At(col, row)] = 1;
  in.label_shape = in.shape;
  in.labels.assign(kN * kN, 0);
  in.labels[At(20, 20)] = -1;
  in.labels[At(24, 20)] = 1;
  in.map.assign(kN * kN, 0.5f);
  in.map[At(10, 30)] = -1.0f;
  in.map[At(12, 30)] = 0.0f;
  in.map[At(14, 30)] = 1.0f;
  in.map[At(2, 2)] = 1.0f;
  in.grasp = std::make_pair(50, 12);
  in.closing_angle_rad = 0.0;
  return in;
}

cv::Mat Decode(const std::string& png) {
  const std::vector<unsigned char> buf(png.begin(), png.end());
  return cv::imdecode(buf, cv::IMREAD_COLOR);
}

// RGB of output pixel (x, y).
std::array<int, 3> Rgb(const cv::Mat& img, int x, int y) {
  const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
  return {p[2], p[1], p[0]};
}

// RGB at the centre of crop pixel (col, row) of the panel starting at column x0.
std::array<int, 3> CropRgb(const cv::Mat& img, int x0, int col, int row) {
  return Rgb(img, x0 + col * kS + kS / 2, row * kS + kS / 2);
}

using C = std::array<int, 3>;
const C kYellow{255, 220, 0};

// Whether a yellow pixel lies within r output px of (x, y).
bool YellowNear(const cv::Mat& img, int x, int y, int r) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (Rgb(img, x + dx, y + dy) == kYellow) return true;
  return false;
}

int YellowPixels(const cv::Mat& img) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) n += Rgb(img, x, y) == kYellow;
  return n;
}

TEST(DecisionPicture, DecodesToThreeScaledPanels) {
  const cv::Mat img = Decode(DecisionPicturePng(Input()));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.rows, kN * kS);
  EXPECT_EQ(img.cols, 3 * kN * kS + 2 * kPanelGapPx);
  EXPECT_EQ(DecisionPicturePng(Input()), DecisionPicturePng(Input()));  // the same bytes again
  EXPECT_EQ(DecisionPictureDataUri(Input()).rfind("data:image/png;base64,", 0), 0u);
}

TEST(DecisionPicture, PanelColoursSayWhatTheArraysHold) {
  const cv::Mat img = Decode(DecisionPicturePng(Input()));
  // I: object light grey, table dark grey.
  EXPECT_EQ(CropRgb(img, 0, 30, 40), (C{200, 200, 200}));
  EXPECT_EQ(CropRgb(img, 0, 2, 2), (C{40, 40, 40}));
  // L: prohibited red, authorised green, the demonstration's shape grey, table dark grey.
  EXPECT_EQ(CropRgb(img, kLabelsX, 20, 20), (C{220, 0, 0}));
  EXPECT_EQ(CropRgb(img, kLabelsX, 24, 20), (C{0, 200, 0}));
  EXPECT_EQ(CropRgb(img, kLabelsX, 30, 40), (C{110, 110, 110}));
  EXPECT_EQ(CropRgb(img, kLabelsX, 2, 2), (C{40, 40, 40}));
  // G: -1 red, 0 white, +1 green on the object; a table pixel dimmed to 40 %.
  EXPECT_EQ(CropRgb(img, kMapX, 10, 30), (C{215, 48, 39}));
  EXPECT_EQ(CropRgb(img, kMapX, 12, 30), (C{247, 247, 247}));
  EXPECT_EQ(CropRgb(img, kMapX, 14, 30), (C{26, 152, 80}));
  EXPECT_EQ(CropRgb(img, kMapX, 2, 2), (C{10, 61, 32}));
}

TEST(DecisionPicture, TheGraspIsABlueCrossOnIAndGOnly) {
  const cv::Mat img = Decode(DecisionPicturePng(Input()));
  const C blue{0, 90, 255};
  EXPECT_EQ(CropRgb(img, 0, 50, 12), blue);
  EXPECT_EQ(CropRgb(img, kMapX, 50, 12), blue);
  EXPECT_NE(CropRgb(img, kLabelsX, 50, 12), blue);
  // The jaw line runs along the closing direction (the columns here), not across it.
  EXPECT_EQ(CropRgb(img, 0, 40, 12), blue);
  EXPECT_NE(CropRgb(img, 0, 50, 22), blue);
  DecisionPictureInput none = Input();
  none.grasp.reset();
  EXPECT_NE(CropRgb(Decode(DecisionPicturePng(none)), 0, 50, 12), blue);
}

TEST(DecisionPicture, PadsAreYellowOutlinesWhereGiven) {
  const cv::Mat plain = Decode(DecisionPicturePng(Input()));
  EXPECT_EQ(YellowPixels(plain), 0);
  DecisionPictureInput in = Input();
  // A pad at (40, 40) closing along +col: 4 crop px thick (cols 38..42), 8 wide (rows 36..44);
  // the other at (30, 48) closing along +row.
  in.pads.push_back({40, 40, 1, 0, 2, 4});
  in.pads.push_back({30, 48, 0, 1, 2, 4});
  const cv::Mat img = Decode(DecisionPicturePng(in));
  const auto x = [](int x0, double col) { return static_cast<int>(std::lround(x0 + col * kS + 0.5 * (kS - 1))); };
  const auto y = [](double row) { return static_cast<int>(std::lround(row * kS + 0.5 * (kS - 1))); };
  for (int x0 : {0, kMapX}) {
    SCOPED_TRACE(x0);
    EXPECT_TRUE(YellowNear(img, x(x0, 38), y(40), 1));  // first pad: its four edges
    EXPECT_TRUE(YellowNear(img, x(x0, 42), y(40), 1));
    EXPECT_TRUE(YellowNear(img, x(x0, 40), y(36), 1));
    EXPECT_TRUE(YellowNear(img, x(x0, 40), y(44), 1));
    EXPECT_FALSE(YellowNear(img, x(x0, 40), y(40), 3));  // an outline: not filled
    EXPECT_FALSE(YellowNear(img, x(x0, 40), y(48), 3));  // nothing between the pads
    EXPECT_TRUE(YellowNear(img, x(x0, 26), y(48), 1));   // second pad: across its closing direction
    EXPECT_TRUE(YellowNear(img, x(x0, 30), y(46), 1));
  }
  for (int row = 0; row < kN; ++row) {  // not on L
    for (int col = 0; col < kN; ++col) ASSERT_NE(CropRgb(img, kLabelsX, col, row), kYellow) << col << ", " << row;
  }
}

TEST(DecisionPicture, EmptyLabelsGiveAnEmptyPanelAndBadSizesThrow) {
  DecisionPictureInput in = Input();
  in.labels.clear();
  in.label_shape.clear();
  EXPECT_EQ(CropRgb(Decode(DecisionPicturePng(in)), kLabelsX, 20, 20), (C{40, 40, 40}));
  in.map.pop_back();
  EXPECT_THROW(DecisionPicturePng(in), std::invalid_argument);
  DecisionPictureInput labels = Input();
  labels.labels.resize(10);
  EXPECT_THROW(DecisionPicturePng(labels), std::invalid_argument);
}

TEST(DecisionPicture, PipelineRunGivesTheInputAndThePadsCloseTheJaws) {
  agent::learning::PipelineGrasp run;
  run.shape.size = kN;
  run.shape.pixels = Input().shape;
  run.map.size = kN;
  run.map.values = Input().map;
  run.pixel.valid = true;
  run.pixel.col = 50;
  run.pixel.row = 12;
  run.pixel.closing_angle_rad = 0.3;
  agent::learning::TrainingExample ex;
  ex.shape = run.shape;
  ex.labels.size = kN;
  ex.labels.labels = Input().labels;
  DecisionPictureInput in = PictureInput(run, &ex);
  EXPECT_EQ(in.grasp, std::make_pair(50, 12));
  EXPECT_DOUBLE_EQ(in.closing_angle_rad, 0.3);
  EXPECT_EQ(in.labels, ex.labels.labels);
  EXPECT_TRUE(in.pads.empty());
  agent::learning::PadPatch a, b;
  a.centre_crop = {45, 12};
  a.closing_dir_crop = {0, 1};
  a.half_thickness_px = 1.5;
  a.half_width_px = 3;
  b = a;
  b.centre_crop = {55, 12};
  b.closing_dir_crop = {0, -1};
  run.pads = std::array<agent::learning::PadPatch, 2>{a, b};
  in = PictureInput(run, nullptr);
  ASSERT_EQ(in.pads.size(), 2u);
  EXPECT_DOUBLE_EQ(in.pads[1].centre_col, 55);
  EXPECT_DOUBLE_EQ(in.pads[0].half_width_px, 3);
  EXPECT_NEAR(in.closing_angle_rad, M_PI / 2, 1e-12);
  EXPECT_TRUE(in.labels.empty());
  run.pixel.valid = false;
  EXPECT_FALSE(PictureInput(run, nullptr).grasp.has_value());
}

// The gripper frame's four panels: cell (i, j) of each channel at output column c (size S + gap) + i S,
// row j S; shape grey, map coloured on the object, height a grey ramp, pads yellow.
TEST(DecisionPicture, GripperFramePanelsShowTheFourChannels) {
  agent::learning::GripperFrame f;
  f.size = 8;
  const std::size_t plane = 64;
  f.channels.assign(agent::learning::kGripperFrameChannels * plane, 0.0f);
  const auto cell = [&](int c, int i, int j) -> float& { return f.channels[c * plane + j * 8 + i]; };
  cell(0, 2, 3) = 1.0f;  // an object cell
  cell(1, 2, 3) = 1.0f;  // G = +1 on it
  cell(2, 2, 3) = 0.8f;  // the highest cell
  cell(2, 5, 3) = 0.4f;
  cell(3, 6, 1) = 1.0f;  // a pad
  const cv::Mat img = Decode(GripperFramePng(f));
  const int side = 8 * kS, step = side + kPanelGapPx;
  ASSERT_EQ(img.cols, 4 * side + 3 * kPanelGapPx);
  ASSERT_EQ(img.rows, side);
  const auto px = [&](int panel, int i, int j) { return Rgb(img, panel * step + i * kS + 1, j * kS + 1); };
  EXPECT_EQ(px(0, 2, 3), (std::array<int, 3>{200, 200, 200}));  // object
  EXPECT_EQ(px(0, 0, 0), (std::array<int, 3>{40, 40, 40}));     // table
  EXPECT_EQ(px(1, 2, 3), (std::array<int, 3>{26, 152, 80}));    // G = +1
  EXPECT_EQ(px(2, 2, 3), (std::array<int, 3>{255, 255, 255}));  // the frame's top (0.8): white
  EXPECT_EQ(px(2, 5, 3)[0], 128);                               // half of it
  EXPECT_FLOAT_EQ(GripperFrameTop(f), 0.8f);
  EXPECT_EQ(px(3, 6, 1), (std::array<int, 3>{255, 220, 0}));    // pad
  EXPECT_EQ(px(3, 2, 3), (std::array<int, 3>{110, 110, 110}));  // the object under the pads panel
  EXPECT_EQ(GripperFramePng(f), GripperFramePng(f));
  f.channels.pop_back();
  EXPECT_THROW(GripperFramePng(f), std::invalid_argument);
}

}  // namespace
}  // namespace irl::runner
