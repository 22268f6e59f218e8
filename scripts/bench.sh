#!/usr/bin/env bash
# Benchmark (not a test): irlbench's stepping and rendering vs raw MuJoCo on the same compiled
# scene, and the smoke episode's wall time and peak memory. Prints figures for the README.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
SCENARIO="${1:-scenarios/smoke/pick_by_part.json}"
echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
./build/irlbench_bench "$SCENARIO"
out=$(mktemp -d)
/usr/bin/time -v ./build/irlbench run "$SCENARIO" --out "$out/run" > "$out/stdout" 2> "$out/time"
echo "smoke episode: wall $(grep 'Elapsed (wall clock)' "$out/time" | awk '{print $NF}') (m:ss), peak RSS $(grep 'Maximum resident' "$out/time" | awk '{printf "%.0f MiB", $NF/1024}')"
python3 - "$out/run/timing.json" <<'PY' || cat "$out/run/timing.json"
import json, sys
t = json.load(open(sys.argv[1]))
print("smoke episode timing.json: wall %.2f s (physics %.2f, render %.2f, agent %.2f), %d ticks, %.2f x real time"
      % (t["wall_s"], t["physics_s"], t["render_s"], t["agent_s"], t["ticks"], t["real_time_factor"]))
PY
rm -rf "$out"
