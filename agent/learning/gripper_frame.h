// What the failure predictor sees of one grasp decision, in the gripper's frame: a square window
// of the shape I, the map G, the sensed height above the table and the two pads' patches, rotated
// so that its first axis is the closing direction and centred on the executed grasp, large enough
// for the whole closing sweep (the 85 mm open stroke, the two fingers behind the pads and a
// margin); plus a few scalars of the decision (its height against the local top, the missing
// depth returns under the sweep, the object's width against the opening).
//
//   frame cell (i, j), i = 0..size-1 along the closing direction d (pad 0 starts at small i, pad
//   1 at large i), j = 0..size-1 across it (n = d rotated by +90 degrees in the image):
//     offset (a, b) = ((i - (size-1)/2) pitch_m, (j - (size-1)/2) pitch_m) on the table plane, m
//     crop point    = centre + (a d + b n) / shape.metres_per_px   (nearest crop pixel)
//   centre = the decision's exact crop point (ImageToCrop of GraspPixel::image_px), d = its
//   closing angle; outside the crop every channel is 0.
//
// Channels (row-major [channel][j][i], values):
//   0 shape   1 on an object pixel, else 0
//   1 map     G on an object pixel, else 0
//   2 height  sensed height above the table / height_scale_m, clamped to [0, 1] (0: table, or no
//             height known)
//   3 pads    1 inside either pad's footprint at first contact (ClosePads from the open stroke
//             along d, gripper_grasp.h), else 0 (and 0 everywhere when they do not close on it)
// Scalars (kGripperFrameScalars):
//   0 heights known: 1 when a SensedHeights was given, else 0 (then 1 and 2 are 0)
//   1 grasp height against the local top: (z above table - the highest sensed height between the
//     pads' contacts under their width) / height_scale_m, clamped to [-1, 1]
//   2 missing returns: the mean missing fraction of the crop pixels under the sweep (within the
//     pads' half width of the closing line, out to the open stroke plus a finger)
//   3 width against the opening: (pad 1's contact - pad 0's contact) / the open stroke, in
//     [0, 1]; 1 when a finger lands on the object at the open stroke (wider than the opening or
//     another part in the way), 0 when nothing is between the pads
// Deterministic, torch-free. Frames and pixels as affordance_learner.h; metres, radians.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/gripper_grasp.h"
#include "sim/io/types.h"

namespace irl::agent::learning {

// The depth the agent sensed around a decision, on the crop of its shape I (same layout).
struct SensedHeights {
  std::vector<float> height_m;  // per crop pixel: median height above the table of its returns, m (>= 0)
  std::vector<float> missing;   // per crop pixel: fraction of its full-image pixels with no return, [0, 1]
  // The executed grasp's z above the table (io::Grasp::z - table_z_B), m; none: derived from
  // height_m by GraspHeightAboveTable.
  std::optional<double> grasp_z_above_table_m;
};

// The heights of every crop pixel of `shape` from the frame it was cut from: each of its
// stride x stride full-image pixels is back-projected to B; a return's height is its z above
// table_z_B (0 when within table_margin_m of the plane). Throws std::invalid_argument on an
// invalid frame or shape.
SensedHeights SenseHeights(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC, const ShapeImage& shape,
                           double table_z_B, double table_margin_m = 0.004);

// The grasp pipeline's height rule (ToBaseGrasp: max(top / 2, min_above_table_m), top = the
// highest height within window_px full-image pixels) on the crop: top = the highest height_m of
// the object crop pixels within round(window_px / stride) crop pixels (Chebyshev) of the decision.
double GraspHeightAboveTable(const SensedHeights& sensed, const ShapeImage& shape, const GraspPixel& decision,
                             const GraspHeightOptions& height = {});

struct GripperFrameOptions {
  int size = 40;                 // cells per side
  double pitch_m = 0.003;        // cell pitch on the table plane: 40 x 3 mm = 120 mm > 85 + 2 x 12 mm
  double height_scale_m = 0.1;   // heights and z differences are divided by this
  GripperGeometry gripper = kRobotiq2F85;
};

inline constexpr int kGripperFrameChannels = 4;
inline constexpr int kGripperFrameScalars = 4;

struct GripperFrame {
  int size = 0;
  std::vector<float> channels;  // kGripperFrameChannels x size x size
  std::array<float, kGripperFrameScalars> scalars{};
  std::optional<std::array<PadPatch, 2>> pads;  // the pads the frame drew (crop pixels)
};

// The frame of `decision` (an invalid decision: the crop centre, closing along +col, no pads).
// `sensed` may be null (no height known). Throws std::invalid_argument on mismatched sizes or
// bad options.
GripperFrame MakeGripperFrame(const ShapeImage& shape, const GraspMap& map, const GraspPixel& decision,
                              const SensedHeights* sensed, const GripperFrameOptions& options = {});

}  // namespace irl::agent::learning
