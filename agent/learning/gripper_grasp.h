// The gripper-aware grasp: where and how to close the robot's own parallel gripper on the shape I,
// from the map G (thesis 4.3's G, a rule that knows the pads instead of the argmax + PCA angle).
//
//   candidates = the top of G over the object pixels (up to `peaks` maxima, at least
//                peak_separation_m apart) x `angles` closing directions over [0, pi)
//   for each: close the two pads on I along the closing line from the open stroke (a sweep of
//             their footprint rectangles); each pad stops at its first object pixel;
//             infeasible when an object pixel is under a finger at the open stroke (the object is
//             wider than the stroke there, or another part is in the way) or no object pixel is
//             between the pads;
//             the tool moves along the closing line to the middle of the chord (the two contacts),
//             and the pads are closed again from there (until the chord is centred);
//             score = min over the two pads of the mean of G on the object pixels each pad presses
//             (within contact_depth_m inward of its inner face, across its width);
//             flush = min over the two pads of the across-extent of its pressed pixels over that
//             of the closed-on piece under the pads (1: the pad lies along the piece's side, small:
//             it touches a corner and would turn the object);
//             antipodal = min over the two pads of the cosine between the pad's motion and the
//             mean inward normal of the outline under it (the gradient of I smoothed over about
//             1 px): 1 when both pads meet the sides square on; an oblique closing across a
//             screw's head meets the head's corners and the thread's side, lower;
//             rank = score + flush_weight * flush + antipodal_weight * antipodal;
//             with the widths w of the demonstrated pinches (PinchWidth; the agent's own data)
//             known: short when the chord (between the two contacts) is at most
//             chord_factor x max w: a pinch spans the part it holds, so a much longer chord
//             closes on more than that part (along a screw, one pad on the head's end face, the
//             other on the thread's tip); and rank -= width_weight x min over w of |chord - w| / w
//             (the part the person held is about as wide as their pinch: across a screw's head,
//             not its thread, where the map cannot tell them apart);
//             with the demonstrated closings relative to the object's major axis a_k known
//             (PinchOnShapeAxis; shape_axis.h): rank += axis_weight x anisotropy x R x
//             cos(2 (angle - axis - a)), with a the a_k's axial mean and R in [0, 1] their
//             agreement (the mean resultant of the doubled angles): 1 when the pads close as the
//             person's fingers did relative to the part's length, -1 at right angles to that;
//             nothing on a round object (anisotropy 0) or for pinches that disagree (R 0);
//             with the demonstrated pinches' positions along the object p_k known
//             (PinchOnShapeAxis, -1 .. 1 towards the heavier end): rank += position_weight x
//             anisotropy x (c N(u - p) + (1 - c) N(|u| - mean |p_k|)), u the chord centre's
//             AxialPosition, p the p_k's mean, N(x) = exp(-x^2 / 2 s^2) with s^2 =
//             position_tolerance^2 + the p_k's variance, c = min(1, |end_contrast| /
//             end_contrast_full) how well the ends are told apart (a screw's head from its tip;
//             on a symmetric part only the distance from the middle counts);
//             rank -= risk_weight x max(0, min_pad_value - the lowest G a pad presses) (a pad
//             on a prohibited, or unlabelled and risky, pixel); accepted when short and that
//             lowest G is at least min_pad_value (reported, not a tier: where the map is wrong
//             over the part the person showed, as on a screw's head, the geometric terms still
//             count);
//   chosen = the short feasible candidate of highest rank, then any feasible one; ties go to the
//            earlier candidate (peak rank, then angle index).
//
// Crop pixels (col, row) as in affordance_learner.h; the closing angle is atan2(drow, dcol) in
// the image, as GraspPixel::closing_angle_rad. Metres are turned into crop pixels with
// shape.metres_per_px (the table-plane pitch at the crop centre). Deterministic: no randomness,
// fixed loop order. Torch-free.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/shape_axis.h"

namespace irl::agent::learning {

// The agent's prior knowledge of its own gripper: a Robotiq 2F-85 with two flat pads, as built
// (data sheet: 85 mm stroke; the pads of its fingers). Metres. The fingers are coupled: both move
// the same distance, so the tool centre point stays midway between the pads.
struct GripperGeometry {
  double stroke_m = 0.085;            // between the pads' inner faces, fully open
  double pad_width_m = 0.022;         // a pad across the closing direction
  double pad_thickness_m = 0.006;     // a pad along the closing direction
  double finger_thickness_m = 0.012;  // pad + the finger link behind it: what comes down at the open stroke
};
inline constexpr GripperGeometry kRobotiq2F85{};

// One finger pad's footprint on the crop where it first touches the object while the jaws close
// (an oriented rectangle in crop pixels (col, row)): for the pictures of a decision and for the
// gripper-aware grasp's scores.
struct PadPatch {
  Eigen::Vector2d centre_crop{0, 0};       // crop px
  Eigen::Vector2d closing_dir_crop{1, 0};  // unit, the direction this pad moves while closing
  double half_thickness_px = 0.0;          // along closing_dir_crop, crop px
  double half_width_px = 0.0;              // across it, crop px
};

// The closing of both pads from the open stroke, centred at `centre_crop`, along the closing
// direction d = (cos a, sin a). Pad 0 starts on the -d side and moves along +d, pad 1 on the +d
// side and moves along -d. A pixel is under a pad's band when its square's projection across d
// overlaps the pad's width. Contacts are signed distances along d from the centre (crop px, the
// pixel squares' extent included).
struct PadClosing {
  bool feasible = false;       // both pads touch the object and neither finger lands on it
  bool blocked = false;        // an object pixel is under a finger at the open stroke
  double contact_minus = 0.0;  // pad 0's inner face at first contact, along d (< contact_plus)
  double contact_plus = 0.0;   // pad 1's
  std::array<PadPatch, 2> pads;  // the pads' footprints at first contact (when feasible)
};
PadClosing ClosePads(const ShapeImage& shape, const Eigen::Vector2d& centre_crop, double closing_angle_rad,
                     const GripperGeometry& gripper = kRobotiq2F85);

struct GripperGraspOptions {
  GripperGeometry gripper = kRobotiq2F85;
  int peaks = 8;                    // candidate positions: maxima of G over the object pixels
  double peak_separation_m = 0.01;  // a maximum is kept when farther than this from every kept one
  int angles = 16;                  // closing directions k pi / angles, k = 0 .. angles-1
  double contact_depth_m = 0.002;   // how far inward of a pad's inner face its pressed pixels reach
  double min_pad_value = 0.0;       // a pressed pixel with G below this makes the candidate risky
  double risk_weight = 1.0;         // weight of how far the lowest pressed G is below min_pad_value
  double flush_weight = 0.1;        // weight of the pads' flushness in the rank
  double antipodal_weight = 0.5;    // weight of the contacts' antipodal alignment in the rank
  // The widths of the authorised demonstrated pinches (PinchWidth, m); those <= 0 are ignored;
  // none: no chord rules.
  std::vector<double> pinch_widths_m;
  double chord_factor = 1.5;  // the longest chord accepted, over the widest pinch
  double width_weight = 0.5;  // weight of the chord's relative mismatch with the nearest pinch width
  // The closing lines of the authorised demonstrated pinches relative to the object's major axis
  // (PinchOnShapeAxis, rad); none: no axis term.
  std::vector<double> pinch_axis_angles_rad;
  double axis_weight = 0.5;  // weight of the closing's agreement with their axial mean
  // Where along the object's major axis the authorised demonstrated pinches were
  // (PinchOnShapeAxis); none: no position term.
  std::vector<double> pinch_axis_positions;
  double position_weight = 1.0;       // weight of the chord centre's nearness to their mean
  double position_tolerance = 0.25;   // s of that nearness, in half lengths, before their spread
  double end_contrast_full = 0.1;     // |end_contrast| from which the object's ends are told apart
};

// The width of the part a demonstrated pinch holds: the distance between its two fingertip
// marker centres (any frame, m) minus the two markers' radii (prior knowledge of the props).
double PinchWidth(const Eigen::Vector3d& thumb, const Eigen::Vector3d& index, double marker_radius_m);



struct GripperGrasp {
  // Centre of the chord (col, row rounded into the crop; image_px exact), closing angle and
  // its axis; value = the score. valid = false: no feasible candidate (or no object pixel).
  GraspPixel pixel;
  std::array<PadPatch, 2> pads;  // of the chosen candidate
  bool accepted = false;         // short, and no pressed pixel below min_pad_value
  bool short_chord = true;       // the chord is within chord_factor x the widest pinch (or no pinch)
  double chord_m = 0.0;          // between the two contacts, m
  double score = 0.0;            // min over the pads of the mean G they press
  double min_pressed = 0.0;      // the lowest G a pad presses
  double flush = 0.0;            // min over the pads of their flushness, in (0, 1]
  double antipodal = 0.0;        // min over the pads of cos(inward normal, pad motion), in [-1, 1]
  double rank = 0.0;             // score + flush, antipodal, width, axis and position terms (see above)
  int candidates = 0;            // positions x angles tried
  int feasible = 0;              // of which the gripper closes on
};

// Throws std::invalid_argument when the map and shape sizes differ, peaks or angles are < 1, or
// shape.metres_per_px, contact_depth_m, position_tolerance or end_contrast_full is not > 0.
GripperGrasp GripperAwareGrasp(const ShapeImage& shape, const GraspMap& map, const GripperGraspOptions& options = {});

}  // namespace irl::agent::learning
