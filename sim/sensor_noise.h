// The testbench-side depth sensor model: applied to a rendered frame's depth before the agent
// sees it (the trust protocol's "depth_noise" subsets, the interaction scenarios' sensor
// degradation). Ground truth and the physics never see it. Depth is metres along the camera's
// optical axis, 0 = no return.
#pragma once

#include <cstdint>

#include "sim/io/types.h"

namespace irl::sim {

// The noise of one sensor set-up. Each pixel, independently, from a seeded stream:
//   edge_dropout  at a depth edge (a 4-neighbour more than kDepthEdgeM nearer or farther) the
//                 pixel returns nothing (0) with this probability (ragged object borders);
//   speckle       any pixel returns a wrong depth, uniform in [0.5 d, 1.5 d], with this
//                 probability (isolated flying points);
//   sigma_m       every remaining valid depth gets Gaussian noise of this standard deviation, m.
struct DepthNoise {
  double edge_dropout = 0.0;  // probability in [0, 1]
  double speckle = 0.0;       // probability in [0, 1]
  double sigma_m = 0.0;       // m, >= 0
};

// A depth jump to a 4-neighbour larger than this is an edge (m).
inline constexpr double kDepthEdgeM = 0.01;

// Applies `noise` to frame->depth in place, drawing from a std::mt19937_64 seeded with `seed`
// (four draws per pixel, row-major, so the result depends only on the depth, noise and seed).
// Edges are found on the depth as rendered. The RGB image is untouched.
void ApplyDepthNoise(const DepthNoise& noise, std::uint64_t seed, io::RgbdFrame* frame);

}  // namespace irl::sim
