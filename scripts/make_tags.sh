#!/usr/bin/env bash
# Regenerates assets/tags/aruco_4x4_50_<id>.png (ids 0..9) with sim/tools/make_aruco_tags.cc.
# The PNGs are committed; this script rewrites them bit for bit (same OpenCV dictionary,
# same libpng/zlib settings). Usage: scripts/make_tags.sh [BUILD_DIR]   (default build/)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja >/dev/null
cmake --build "$build" --target irl_make_aruco_tags
"$build/sim/irl_make_aruco_tags" "$root/assets/tags"
