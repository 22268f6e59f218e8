// The testbench-side depth sensor model of the trust protocol's "depth_noise" subsets
// (DepthNoise, runner/protocols/protocol.h): applied to a rendered frame's depth before the agent sees it.
// Ground truth and the physics never see it. Depth is metres along the camera's optical axis,
// 0 = no return.
#pragma once

#include <cstdint>

#include "runner/protocols/protocol.h"
#include "sim/io/types.h"

namespace irl::runner {

// A depth jump to a 4-neighbour larger than this is an edge (m).
inline constexpr double kDepthEdgeM = 0.01;

// Applies `noise` to frame->depth in place, drawing from a std::mt19937_64 seeded with `seed`
// (four draws per pixel, row-major, so the result depends only on the depth, noise and seed).
// Edges are found on the depth as rendered. The RGB image is untouched.
void ApplyDepthNoise(const DepthNoise& noise, std::uint64_t seed, io::RgbdFrame* frame);

}  // namespace irl::runner
