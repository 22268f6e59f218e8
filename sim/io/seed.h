// Random streams (DESIGN.md §3): every stream is a local std::mt19937_64 seeded from the
// scenario seed and a stream name through splitmix64. Header-only so the agent can use it.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace irl::io {

inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Seed of the named stream: splitmix64 of the scenario seed and the FNV-1a of the name.
inline std::uint64_t StreamSeed(std::uint64_t scenario_seed, std::string_view stream) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : stream) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return SplitMix64(scenario_seed ^ SplitMix64(h));
}

inline std::mt19937_64 MakeStream(std::uint64_t scenario_seed, std::string_view stream) {
  return std::mt19937_64(StreamSeed(scenario_seed, stream));
}

}  // namespace irl::io
