#!/usr/bin/env bash
# Sets up, builds and runs the main scenario. Usage: scripts/run.sh [SCENARIO] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
SCENARIO="${1:-scenarios/thesis/give_h1_h2.json}"
OUT="${2:-out/$(basename "$SCENARIO" .json)}"
set +e
./build/irlbench run "$SCENARIO" --out "$OUT"
rc=$?
set -e
echo "report: $OUT/report.html, result: $OUT/result.json (timing: $OUT/timing.json, recording: $OUT/episode.rec)"
echo "replay a frame: ./build/irlbench replay $OUT/episode.rec --frame 0 --out $OUT/frames"
exit $rc
