// The exit codes of irlbench and its subcommands, defined once.
#pragma once

namespace irl::runner {

inline constexpr int kExitOk = 0;        // ran; every threshold met (or nothing to check)
inline constexpr int kExitFailed = 1;    // ran; a threshold, an episode or a comparison failed
inline constexpr int kExitBadInput = 2;  // bad input or usage: the file and key are named, nothing written
inline constexpr int kExitInternal = 3;  // an internal error (a bug): what failed, not the user's input

}  // namespace irl::runner
