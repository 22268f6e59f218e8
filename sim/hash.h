// 64-bit FNV-1a: the frame and recording checksums. Not cryptographic; it detects changed
// pixels and corrupted files, which is all the recording needs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace irl::sim {

inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;

std::uint64_t Fnv1a64(const void* data, std::size_t size, std::uint64_t h = kFnvOffset);
std::string HashHex(std::uint64_t h);  // 16 lower-case hex digits

}  // namespace irl::sim
