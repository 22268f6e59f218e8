#!/usr/bin/env bash
# Installs what is missing (Debian packages only), configures and builds into build/.
# Idempotent: a second run only rebuilds what changed. Ninja (ninja-build) schedules the
# two cores and keeps per-file build times in build/.ninja_log; ccache (scripts/deps.sh) lets a
# fresh checkout elsewhere reuse the objects of an earlier build of the same sources.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
BUILD_TYPE="${IRL_BUILD_TYPE:-RelWithDebInfo}"
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE"
fi
cmake --build build -j"$(nproc)"
