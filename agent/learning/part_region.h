// The part a person meant by a pinch: the demonstrated area grown over the object from the
// agent's own data (the binary shape I and one fingertip gesture), for label maps that cover
// the whole part (the screwdriver's handle, the cup's handle, the bulb's foot) rather than a
// strip around the fingertips.
//
// Frames and units: everything is in crop pixels of the ShapeImage (col, row), row 0 at the
// top; gestures arrive in full-image pixels and are converted with ShapeImage::ImageToCrop.
// Lengths in options are metres on the table plane, converted with shape.metres_per_px.
//
// The rule, in two stages:
//
// 1. Thickness band (drops neighbours thinner than the pinched part). D(c) is the Euclidean
//    distance from object pixel c to the nearest table pixel (pixels outside the crop are
//    table), and disc(c) = {p : |p - c| < D(c)}, which holds object pixels only. The pinch's
//    thickness r0 is the largest D(c) over the discs that contain the pinch pixel m (the
//    object pixel nearest the fingertips' midpoint): the local thickness of the part pinched.
//    keep = union of disc(c) with D(c) >= thin_scale * r0 (the part and anything thicker: an
//    opening at the part's scale), or every object pixel when thin_scale * r0 < min_opening_px
//    (a thinner neighbour is not resolved at that scale). The opening also rounds the part's
//    own corners off: each 8-connected piece of object \ keep of at most corner_px_per_r2 *
//    (thin_scale r0)^2 pixels is a corner and is put back (a thinner neighbour is a larger
//    piece). The band B is the 8-connected component of the result that contains m (m is in
//    it: its best disc has radius r0).
//
// 2. Chord walk along the part axis. d = unit pinch direction (thumb -> index) and a = d
//    turned +90 deg (the part's axis: a person pinches a part across it). From m, the walk
//    steps one crop pixel at a time along +a and -a; at each step it measures the chord of B
//    along d through the step's point (the connected run of B pixels, length in px; the
//    point follows the previous chord's centre along d). Between the fingertips' inner
//    surfaces (each fingertip centre moved fingertip_radius_m towards the other) the chord
//    is the part's; outside them it is clipped away (the part lies between the fingers). The
//    fingers' gap sits on the fingers' line at the pinch and then on the previous clipped
//    chord's centre; where the part fills the gap (the chord passes both of its sides) it
//    slides onto the chord's own centre, so the line follows the part.
//    The walk stops, on each side:
//      - "end":      the chord is empty (the object ends); the band pixels of the next
//                    step within the last chord are kept (an oblique or rounded end);
//      - "wider":    the chord exceeds jump_ratio times the previous one (a thicker
//                    neighbour: the cup's body after its handle, the screw's head after
//                    its thread), or exceeds rise_ratio times the median of this side's
//                    chords so far, the pinch's included (a neighbour that widens slowly,
//                    often after a neck: the bulb's globe after its foot, the wrench's round
//                    head after its handle); on such a slow rise the last steps that are
//                    more than 1 px wider than the narrowest chord (the neck) go too. Both
//                    also need the chord to grow by more than jump_slack_px (rasterisation
//                    noise);
//      - "narrower": the chord drops below 1/jump_ratio of the previous one (and by more
//                    than jump_slack_px) and the object does not end within rim_steps more
//                    steps (a thinner neighbour: the shaft after the handle). A drop that
//                    ends within rim_steps is the rounded end of the part itself (a disc's
//                    rim, a head's edge) and is kept. Or the chord falls below 1/fall_ratio
//                    of this side's median chord (the same median as "wider", and by more
//                    than jump_slack_px) and then stays at that width (within
//                    jump_slack_px, the object not ending) for rim_steps more steps: a
//                    thinner neighbour reached through a junction column of intermediate
//                    width (the screw's thread after its head pinched across its diameter).
//                    A fall that keeps shrinking is the part's own rounded end: the walk
//                    goes on;
//      - "edge":     the walk leaves the crop.
//    Jumps are judged on the unclipped chords, so a pinch whose span along d also covers a
//    neighbour (the screw's head pinched across its 7 mm thickness, the thread continuing
//    along d) still sees the head's edge as a drop of the chord.
//    The region is the union of the clipped chords (each pixel of B whose centre projects
//    onto an accepted step, rounded, and within half a pixel of its clipped interval), closed
//    with a 3 x 3 square, kept inside B, and its 8-connected component that holds m.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agent/learning/affordance_learner.h"

namespace irl::agent::learning {

struct PartRegionOptions {
  double fingertip_radius_m = 0.007;  // the fingertip markers' sphere radius (prior knowledge of the props)
  double thin_scale = 0.8;            // the band: discs of radius >= thin_scale * r0
  double corner_px_per_r2 = 1.0;      // a piece the opening removed up to this times its radius^2 px is a corner
  double min_opening_px = 2.0;        // below this disc radius the thin-neighbour cut is skipped, crop px
  double jump_ratio = 1.5;            // chord ratio between two steps that ends the part
  double rise_ratio = 1.2;            // chord ratio to the pinch's chord that ends the part (slow widening)
  double fall_ratio = 1.3;            // typical chord to a steady narrower chord that ends the part
  double jump_slack_px = 1.5;         // a jump or rise must also exceed this, crop px (rasterisation)
  int rim_steps = 2;                  // a drop followed by the object's end within this many steps is a rim
  double snap_radius_px = 3.0;        // the pinch pixel m is the object pixel nearest the midpoint within this
};

struct PartRegion {
  int size = 0;
  std::vector<std::uint8_t> mask;  // size*size, 1 = the grown part (always object pixels)
  int pixels = 0;                  // pixels of mask
  bool on_object = false;          // an object pixel was found within snap_radius_px of the midpoint
  int pinch_col = -1, pinch_row = -1;  // m, crop px
  double thickness_px = 0.0;       // r0, crop px
  int band_pixels = 0;             // pixels of the band B
  double chord_px = 0.0;           // unclipped chord of B along d through m, crop px
  int steps_minus = 0, steps_plus = 0;  // accepted steps along -a and +a
  std::string stop_minus, stop_plus;    // "end", "wider", "narrower", "edge"
  std::uint8_t at(int col, int row) const { return mask[static_cast<std::size_t>(row) * size + col]; }
};

// The grown region of one gesture on `shape` (the rule above). A midpoint with no object pixel
// within snap_radius_px gives an empty region (on_object false). Throws std::invalid_argument on
// an invalid shape (size, pixel count, metres_per_px) or options.
PartRegion GrowPartRegion(const ShapeImage& shape, const FingertipGesture& gesture,
                          const PartRegionOptions& options = {});

// Label map from the grown regions of `gestures`: 1 on an authorised gesture's region, -1 on a
// prohibited one's (prohibited wins where they overlap), 0 elsewhere and on table pixels. The
// counterpart of MakeLabelMap with the part region instead of the band around the segment.
LabelMap MakePartLabelMap(const ShapeImage& shape, const std::vector<FingertipGesture>& gestures,
                          const PartRegionOptions& options = {});

}  // namespace irl::agent::learning
