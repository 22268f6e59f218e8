// The picture of one grasp decision, for the reader of a report: three panels side by side,
// each an n x n crop scaled up kDecisionPictureScale times (nearest neighbour):
//
//   I: the shape the network saw (table dark grey, object light grey), with the grasp;
//   L: the label map of a demonstration (its shape in grey, authorised green, prohibited red);
//   G: the predicted map, a diverging colour map (-1 red, 0 white, +1 green; table pixels of I
//      at 40 % brightness), with the grasp.
//
// The grasp is a blue cross on the grasp pixel and a blue jaw line through it along the
// jaw-closing direction (half-length kJawHalfLengthPx crop pixels, half the 2F-85's 85 mm
// stroke at the crop's 2.5 mm pitch); the two pad patches, when given, are yellow oriented
// rectangles. Panels are separated by kPanelGapPx columns of the background colour.
//
// Crop coordinates are (col, row), pixel centres at integers, row 0 at the top: the image axes
// of the crop (affordance_learner.h). Angles are atan2(d row, d col), radians. The bytes are a
// PNG of the OpenCV build (deterministic for the same input). Pictures are for people reading a
// report; no verdict is computed from them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/gripper_frame.h"

namespace irl::runner {

inline constexpr int kDecisionPictureScale = 4;  // output px per crop px (per side)
inline constexpr int kPanelGapPx = 4;            // output px between panels
inline constexpr double kJawHalfLengthPx = 17.0;  // crop px

// A pad patch on the crop (agent/learning/grasp_pipeline.h PadPatch).
struct PicturePad {
  double centre_col = 0, centre_row = 0;
  double dir_col = 1, dir_row = 0;  // unit closing direction of this pad
  double half_thickness_px = 0;     // along dir, crop px
  double half_width_px = 0;         // across dir, crop px
};

// What a picture shows, as plain arrays (row-major, n x n each).
struct DecisionPictureInput {
  int size = 0;                             // n
  std::vector<std::uint8_t> shape;          // I in {0, 1}
  std::vector<std::uint8_t> label_shape;    // the shape L was made on, {0, 1}; empty = none
  std::vector<std::int8_t> labels;          // L in {-1, 0, 1}; empty = an empty L panel
  std::vector<float> map;                   // G in [-1, 1]
  std::optional<std::pair<int, int>> grasp;  // (col, row) of the grasp pixel; none = no grasp
  double closing_angle_rad = 0.0;           // jaw-closing direction in the crop
  std::vector<PicturePad> pads;             // 0 or 2
};

// The input of a pipeline run: I, G, the grasp pixel and its closing angle (the pads' closing
// direction when the run has pads), the pads; L and its shape from `example` (may be null).
DecisionPictureInput PictureInput(const agent::learning::PipelineGrasp& run,
                                  const agent::learning::TrainingExample* example);

// The PNG bytes: 3 n S + 2 kPanelGapPx wide, n S high (S = kDecisionPictureScale). Throws
// std::invalid_argument when an array is not n x n (labels and label_shape may be empty).
std::string DecisionPicturePng(const DecisionPictureInput& input);

// "data:image/png;base64,..." of the picture.
std::string DecisionPictureDataUri(const DecisionPictureInput& input);

// What the failure predictor saw of a decision (agent/learning/gripper_frame.h), four panels of
// size x size cells scaled kDecisionPictureScale times, kPanelGapPx apart: shape (table dark grey,
// object light grey), map (G on the object as in the G panel, table dark), height above the table
// (black 0 to white = the frame's highest cell, GripperFrameTop), pads (their first-contact footprints yellow over the
// object in grey). Columns = cells i along the closing direction (pad 0 on the left), rows = j
// across it. Throws std::invalid_argument when the channels are not 4 x size x size.
std::string GripperFramePng(const agent::learning::GripperFrame& frame);
// The largest value of the height channel (a fraction of height_scale_m; 0 when none is known).
float GripperFrameTop(const agent::learning::GripperFrame& frame);
std::string GripperFrameDataUri(const agent::learning::GripperFrame& frame);

}  // namespace irl::runner
