// Wall-clock time of the testbench's own work (timing.json, progress, timeouts, benches). It
// never enters result.json, and sim/ and agent/ never read it (DESIGN.md §5).
#pragma once

#include <chrono>

namespace irl::runner {

using WallClock = std::chrono::steady_clock;

// A duration in seconds.
inline double Seconds(WallClock::duration d) { return std::chrono::duration<double>(d).count(); }

// Seconds since an arbitrary fixed origin: only differences mean anything.
inline double NowSeconds() { return Seconds(WallClock::now().time_since_epoch()); }

}  // namespace irl::runner
