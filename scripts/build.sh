#!/usr/bin/env bash
# Installs what is missing (Debian packages only), configures and builds into build/.
# Idempotent: a second run only rebuilds what changed. ccache (scripts/deps.sh) lets a fresh
# checkout elsewhere reuse the objects of an earlier build of the same sources (same generator:
# the compile commands, hence the cache keys, differ between Makefiles and Ninja).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
BUILD_TYPE="${IRL_BUILD_TYPE:-RelWithDebInfo}"
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE="$BUILD_TYPE"
fi
cmake --build build -j"$(nproc)"
