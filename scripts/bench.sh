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
# The thesis scenario end to end (target <= 20 s wall on 2 cores with the real
# affordance learner): wall time, peak memory, agent tick time (median, p99) from timing.json.
/usr/bin/time -v ./build/irlbench run scenarios/thesis/give_h1_h2.json --out "$out/thesis" > "$out/thesis_stdout" 2> "$out/thesis_time"
echo "give_h1_h2: process wall $(grep 'Elapsed (wall clock)' "$out/thesis_time" | awk '{print $NF}') (m:ss), peak RSS $(grep 'Maximum resident' "$out/thesis_time" | awk '{printf "%.0f MiB", $NF/1024}'), $(head -1 "$out/thesis_stdout" | sed 's/.*: //' | cut -d' ' -f1)"
python3 - "$out/thesis/timing.json" <<'PY' || cat "$out/thesis/timing.json"
import json, sys
t = json.load(open(sys.argv[1]))
print("give_h1_h2 timing.json: episode wall %.2f s (physics %.2f, render %.2f, agent %.2f incl. 3 trainings), %d ticks, %.2f x real time; agent tick median %.3f ms, p99 %.2f ms, max %.0f ms"
      % (t["wall_s"], t["physics_s"], t["render_s"], t["agent_s"], t["ticks"], t["real_time_factor"],
         1e3 * t["agent_tick_p50_s"], 1e3 * t["agent_tick_p99_s"], 1e3 * t["agent_tick_max_s"]))
PY
# Episodes against bare physics: each thesis scenario's episode wall time over the bare physics of
# the same ticks (its recorded commands and operators' edits re-stepped on the same compiled world,
# nothing rendered, no agent; runner/tools/episode_ratio_main.cc). Targets: give_h1_h2 <= 3x,
# every variation < 4x. First give_h1_h2 rendering every scheduled frame (the loop before the
# agent said what it looks at), then all of them as they run by default, in one run.
# give_reuse_state starts from the agent state of the scenario before it (give_h1_h2).
thesis=(scenarios/thesis/give_h1_h2.json scenarios/thesis/give_reuse_state.json)
for f in scenarios/thesis/*.json; do
  case "$f" in */give_h1_h2.json|*/give_reuse_state.json) ;; *) thesis+=("$f") ;; esac
done
echo "episode / bare physics, every scheduled frame rendered:"
./build/irlbench_episode_ratio --render-unread scenarios/thesis/give_h1_h2.json
echo "episode / bare physics (default):"
./build/irlbench_episode_ratio "${thesis[@]}"
# Suite throughput: --jobs 2 vs --jobs 1 on the CI suite (target >= 1.8x), results identical.
for j in 1 2; do
  start=$(date +%s.%N)
  ./build/irlbench suite ci/suite.json --out "$out/suite_j$j" --jobs "$j" --quiet > /dev/null 2>&1 || true
  end=$(date +%s.%N)
  python3 -c "print($end - $start)" > "$out/wall_j$j"
done
w1=$(cat "$out/wall_j1"); w2=$(cat "$out/wall_j2")
same=$(cmp -s "$out/suite_j1/result.json" "$out/suite_j2/result.json" && echo identical || echo DIFFERENT)
python3 -c "print('suite ci/suite.json: --jobs 1 %.1f s, --jobs 2 %.1f s, speed-up %.2fx (target >= 1.8), result.json %s' % ($w1, $w2, $w1 / $w2, '$same'))"
# Protocol throughput, every cell a child process: --jobs 2 vs --jobs 1 (target >= 1.8x),
# result.json identical. table_4_2.json with 3 evaluation poses per cell: 21 cells, enough work
# for both cores.
for j in 1 2; do
  start=$(date +%s.%N)
  ./build/irlbench protocol scenarios/protocols/table_4_2.json --out "$out/protocol_j$j" --jobs "$j" \
      --max-evaluations 3 --quiet > /dev/null 2>&1 || true
  end=$(date +%s.%N)
  python3 -c "print($end - $start)" > "$out/pwall_j$j"
done
w1=$(cat "$out/pwall_j1"); w2=$(cat "$out/pwall_j2")
same=$(cmp -s "$out/protocol_j1/result.json" "$out/protocol_j2/result.json" && echo identical || echo DIFFERENT)
python3 -c "print('protocol table_4_2.json --max-evaluations 3: --jobs 1 %.1f s, --jobs 2 %.1f s, speed-up %.2fx (target >= 1.8), result.json %s' % ($w1, $w2, $w1 / $w2, '$same'))"
rm -rf "$out"
# Cold build of everything, tests included, without ccache (target <= 10 min on 2 cores), into a
# scratch folder. IRL_BENCH_COLD_BUILD=0 skips it (it takes minutes).
if [ "${IRL_BENCH_COLD_BUILD:-1}" = 1 ]; then
  cold=$(mktemp -d)
  start=$(date +%s)
  CCACHE_DISABLE=1 cmake -S . -B "$cold" -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
  CCACHE_DISABLE=1 cmake --build "$cold" -j"$(nproc)" > "$cold.log" 2>&1 || echo "cold build FAILED: $cold.log"
  echo "cold build (no ccache, $(nproc) jobs, everything incl. tests): $(( $(date +%s) - start )) s (target <= 600)"
  rm -rf "$cold" "$cold.log"
fi
# Affordance learning (agent/learning/, thesis 4.3), one intra-op thread: training time of one model
# from 1, 2 and 3 demonstrations with the default options (online augmentation, the budget per
# demonstration; target <= 10 s per model for 3 demonstrations, checked below), shape + inference +
# grasp per 640x360 image (target <= 50 ms); then the pretrained-encoder ablation on 3 library
# footprints (all objects: ./build/learning_bench --ablation).
learning_out=$(mktemp)
./build/learning_bench | tee "$learning_out"
python3 - "$learning_out" "$(date -u +%Y-%m-%dT%H:%MZ)" "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r"from 3 demonstration\(s\).*?: ([0-9.]+) s", text)
if not m:
    print("learning target: no 3-demonstration training time in learning_bench's output")
else:
    s = float(m.group(1))
    print("learning target: one model from 3 demonstrations %.2f s on one thread (target <= 10 s): %s [%s, %s]"
          % (s, "met" if s <= 10.0 else "NOT MET", sys.argv[3], sys.argv[2]))
PY
rm -f "$learning_out"
./build/learning_bench --ablation --objects 3 | tail -5
# Counterfactual grasp trial (runner/episode/grasp_trial.h, the labels of declined decisions): wall time
# of one trial of the screwdriver's handle on a copy of the state, no rendering.
./build/irlbench_trial_bench
# Trust methods (agent/learning/trust_*.h): map value, TrustNet, weighted TrustNet ensemble
# (gamma 1 + 100), MC dropout (T = 20), deep ensemble (T = 5) on the library footprints (one
# demonstration per object and part; 36 unseen poses + variants, occlusion, depth noise), a table
# like thesis A.2 with reports/trust_metrics, extra inference per decision and TrustNet training
# time (targets: TrustNet extra inference <= 5 ms per decision, including its gripper frame and the
# sensed heights; the spread methods <= 10 ms; TrustNet training <= 10 s). About 15-20 min on 2
# shared cores; --objects N for fewer. The trust protocol's timing.json "trust" reports the same
# figures on executed decisions (extra_inference_ms_per_decision, trustnet_training_s_max).
# (all objects: about 20 min on this machine; IRL_BENCH_FULL=1 runs them, the default runs 3).
./build/trust_bench $([ "${IRL_BENCH_FULL:-0}" = 1 ] || echo --objects 3)
# Bin picking (docs/bin_picking.md, thesis 4.2): seconds per move of the bench protocol
# bin_picking_bench.json (3-part heaps, 50 training moves of a fresh learner and 3 greedy test
# heaps, the Q-learner on one CPU thread), split
# into the agent's ticks (heightmap, Q-maps, learning step, motion planning), physics and wrist
# renders. Target: 2000 training moves <= 30 min on the 2-core machine, i.e. <= 0.9 s a move.
bin_out=$(mktemp -d)
./build/irlbench protocol scenarios/protocols/bin_picking_bench.json --out "$bin_out" --quiet > /dev/null
python3 - "$bin_out/timing.json" "$(date -u +%Y-%m-%dT%H:%MZ)" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["cells"][0]
m = c["moves"]
s = c["wall_s_per_move"]
print("bin picking bin_picking_bench.json: %d moves, %.2f s a move (agent %.2f, physics %.2f, render %.2f s a move; %.0f ticks a move); 2000 moves: %.1f min (target <= 30): %s [%s]"
      % (m, s, c["agent_s"] / m, c["physics_s"] / m, c["render_s"] / m, c["ticks"] / m, 2000 * s / 60,
         "met" if s <= 0.9 else "NOT MET", sys.argv[2]))
PY
rm -rf "$bin_out"
