// Heaps of parts in the bin cell (thesis 4.2: clear a heap of screws and bolts). A heap is
// dropped from seeded poses and settled by stepping the physics; everything here is a pure
// function of its inputs and the seed, so the same seed gives the same settled heap bit for bit.
// Frames: W = MuJoCo world; K = workspace frame (sim/world_spec.h). Metres, degrees in specs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/world.h"
#include "sim/world_spec.h"

namespace irl::sim {

struct HeapOptions {
  // Drop positions: O's origin uniform in the square of this half-size about K's origin.
  double spread_half_size_m = 0.06;
  // Orientations: yaw uniform in [0, 360), roll uniform in [0, 360), pitch uniform in
  // [-max_pitch_deg, max_pitch_deg].
  double max_pitch_deg = 30.0;
  // Bounding spheres (BoundingRadius about O's origin) are kept this far apart and this far
  // above the table: parts start without contact and fall at most a few centimetres.
  double clearance_m = 0.004;
  double height_step_m = 0.002;  // search step of a part's drop height
};

// Radius (m) of a sphere about O's origin holding every part (each part's centre distance plus
// its largest half-extent): conservative, for drop spacing only.
double BoundingRadius(const ObjectModel& model);

// Drop poses for `models` in order (ids "<model>_<i>", i = index in `models`): x, y, yaw, roll,
// pitch from the stream io::MakeStream(seed, "heap"); each part's z is the lowest multiple of
// height_step_m at which its bounding sphere clears the table and every earlier part's sphere.
std::vector<ObjectInstance> HeapDrop(const std::vector<ObjectModel>& models, std::uint64_t seed,
                                     const HeapOptions& options = HeapOptions());

// Settled: over the last window_ticks control ticks, the centre of every part of every object
// moved less than max_shift_m. (A displacement test on the parts' centres, not a velocity one:
// cylinders lying on each other keep creeping at well under 1 mm/s under MuJoCo's soft contacts,
// and a nut may keep spinning slowly about its own axis, which leaves its parts' centres, and
// the heap as a camera sees it, in place.)
struct SettleOptions {
  int window_ticks = 25;       // 0.5 s at 20 ms ticks
  double max_shift_m = 0.001;
  int max_ticks = 500;         // 10 s of simulated time at 20 ms ticks
};

struct SettleResult {
  bool settled = false;
  int ticks = 0;              // control ticks stepped
  double last_shift_m = 0.0;  // the largest part-centre shift over the last full window
};

// Steps whole control ticks (the arm holding its commanded joints) in windows of window_ticks
// until the objects are settled or max_ticks have passed.
SettleResult SettleObjects(const World& world, SimState& state, const SettleOptions& options = SettleOptions());

// A heap settled before an episode starts: simulated time and the tick counter back to 0, so
// that the settled state is the episode's first (the episode's clock and limits start there).
void RestartClock(SimState& state);

// Whether object `object`'s origin O lies over the bin's inner square (in x, y of K); for a
// world without a bin, over the workspace square. Ground truth: for graders and tests only.
bool ObjectInBin(const World& world, const SimState& state, int object);

}  // namespace irl::sim
