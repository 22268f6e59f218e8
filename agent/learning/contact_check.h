// Whether executing a grasp would hold the object by the demonstrated part, judged from the
// agent's own knowledge: the part regions it was shown (a label map L, part_region.h
// MakePartLabelMap) or, on a new view, its map G of them, and its gripper (both pads of the
// executed grasp as the grasp pipeline closes them, gripper_grasp.h PadPatch). Ground truth
// (contacts, held) stays with the testbench; this is the agent's prediction of it.
//
// What a pad presses: the object pixels under the pad's width (|across| < half width + the
// pixel's half extent) whose square reaches into the first contact_depth_m inward of the pad's
// inner face (the face = the patch centre + half its thickness along its closing direction).
//
// The label rule (ContactWrong, for the calibration views): the grasp is wrong when
//   - there is no decision (no object pixel) or the pads do not both touch the object;
//   - a pad presses a pixel of another object (`foreign`) or a prohibited pixel (L = -1);
//   - or, for either pad, fewer than min_authorised_fraction of its pressed pixels are authorised
//     (L = 1): that pad holds the object by something else than the part.
// The score (ContactRisk, the `contact_check` trust method, no training): the same rule on G
// instead of L, made continuous so that it ranks: per pad the mean of G over its pressed pixels
// and its lowest pressed G; C = min over the pads of the mean of those two (in [-1, 1]), and
// tau = (1 - C) / 2. No pads touching: tau = 1. It is 0 when both pads press only G = 1 pixels.
// Crop pixels as in affordance_learner.h; metres converted with shape.metres_per_px.
// Deterministic, torch-free.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/gripper_grasp.h"

namespace irl::agent::learning {

struct ContactCheckOptions {
  double contact_depth_m = GripperGraspOptions{}.contact_depth_m;  // the grasp rule's, m
  double min_authorised_fraction = 0.5;  // per pad, of its pressed pixels
};

// The row-major indices of the pixels each pad presses (the rule above). Throws
// std::invalid_argument on an invalid shape (pixels not size x size, metres_per_px <= 0).
std::array<std::vector<int>, 2> PressedPixels(const ShapeImage& shape, const std::array<PadPatch, 2>& pads,
                                              const ContactCheckOptions& options = {});

// The label rule. `foreign` (may be null): 1 on other objects' pixels, shape's layout. Throws
// std::invalid_argument on mismatched sizes.
bool ContactWrong(const ShapeImage& shape, const LabelMap& labels, const GraspPixel& pixel,
                  const std::optional<std::array<PadPatch, 2>>& pads, const std::vector<std::uint8_t>* foreign = nullptr,
                  const ContactCheckOptions& options = {});

// The score, tau in [0, 1]. Throws std::invalid_argument on mismatched sizes.
double ContactRisk(const ShapeImage& shape, const GraspMap& map, const GraspPixel& pixel,
                   const std::optional<std::array<PadPatch, 2>>& pads, const ContactCheckOptions& options = {});

}  // namespace irl::agent::learning
