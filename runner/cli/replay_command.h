// `irlbench replay RECORDING --out DIR`: re-renders recorded ticks, checks their hashes, writes
// frames as PNG, prints the timeline and, on request, writes the replay page.
#pragma once

#include <cstdint>
#include <string>

namespace irl::runner {

int CmdReplay(const std::string& rec, const std::string& out, int64_t frame, int64_t from,
              int64_t to, int render_threads, bool print_timeline, bool events,
              const std::string& html, int html_every, int html_quality, int html_shrink,
              const std::string& assets);

}  // namespace irl::runner
