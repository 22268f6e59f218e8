#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz/ (scenario reader, object-file reader, recording
# reader, suite reader, metrics CSV reader with the trust metrics of what it accepts, protocol
# reader, IrlAgent::LoadState on agent-state files, the tolerance files of `irlbench compare`),
# each for SECONDS (default 60), as many at a time as there are cores. They are built in the
# clang + ASan + UBSan sanitizer build, build-asan/ (scripts/sanitize_build.sh, shared with
# scripts/test.sh --sanitize); their corpora, crashes and logs live in build-fuzz/ (the normal
# build/ is untouched). Fails if any target finds a crash, a sanitizer report, an unexpected
# exception or a leak; the offending input is kept in build-fuzz/crashes/<target>/ and the
# command that reproduces it is printed. Fix the reader, then add the input under
# tests/data/fuzz_regressions/<kind>/ (tests/runner/input/fuzz_regression_test.cc feeds them all;
# agent_state/ is fed by tests/agent/cognition/agent_state_test.cc);
# for the metrics CSV reader, add it as a tests/data/metrics/bad_*.csv or good_*.csv case of
# tests/runner/input/metrics_csv_test.cc instead.
#
# Seed corpora: scenarios/, tests/data/scenarios/, assets/objects/, tests/data/objects/,
# tests/data/suites/, tests/data/metrics/, scenarios/protocols/, tests/data/protocols/, the regression inputs, and recordings made at run
# time (a 0.1 s smoke-scenario episode run by build/irlbench, plus tiny synthetic ones from
# tests/fuzz/make_recording_seeds.py). The corpus libFuzzer grows is kept in
# build-fuzz/corpus/<target>/, so later runs start further.
#
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH="${1:-60}"
case "$SECONDS_EACH" in
  ''|*[!0-9]*) echo "usage: scripts/fuzz.sh [SECONDS]" >&2; exit 2 ;;
esac

source scripts/deps.sh
source scripts/phases.sh
source scripts/sanitize_build.sh
start=$(date +%s)

TARGETS=(scenario_fuzzer object_fuzzer recording_fuzzer suite_fuzzer metrics_csv_fuzzer
         protocol_fuzzer agent_state_fuzzer tolerance_fuzzer)
irl_phase "fuzz build" irl_asan_build "${TARGETS[@]}"
BIN=build-asan/tests/fuzz
fuzz_start=$(date +%s)

# A real recording: the smoke scenario cut to 0.1 s of simulated time (5 ticks, ~17 kB).
seeds=build-fuzz/seeds
rm -rf "$seeds"
mkdir -p "$seeds/recording" "$seeds/tmp"
if [ ! -x build/irlbench ]; then bash scripts/build.sh; fi
python3 - "$seeds/tmp/short.json" <<'PY'
import json, sys
s = json.load(open("scenarios/smoke/pick_by_part.json"))
s["name"] = "fuzz_seed_recording"
s["limits"] = {"max_sim_time_s": 0.1}
s["task"]["instruct_at_s"] = 0.05
s.pop("expect", None)
json.dump(s, open(sys.argv[1], "w"), indent=1)
PY
build/irlbench run "$seeds/tmp/short.json" --out "$seeds/tmp/run" --render-threads 1 >/dev/null
cp "$seeds/tmp/run/episode.rec" "$seeds/recording/smoke_0.1s.rec"
python3 tests/fuzz/make_recording_seeds.py "$seeds/recording"
rm -rf "$seeds/tmp"

# The first directory is the working corpus (libFuzzer adds to it); the others are read only.
declare -A CORPORA=(
  [scenario_fuzzer]="scenarios tests/data/scenarios tests/data/fuzz_regressions/scenario"
  [object_fuzzer]="assets/objects tests/data/objects tests/data/fuzz_regressions/object"
  [recording_fuzzer]="$seeds/recording tests/data/fuzz_regressions/recording"
  [suite_fuzzer]="tests/data/suites"
  [metrics_csv_fuzzer]="tests/data/metrics"
  [protocol_fuzzer]="scenarios/protocols tests/data/protocols"
  [agent_state_fuzzer]="tests/data/agent_state tests/data/fuzz_regressions/agent_state"
  [tolerance_fuzzer]="tests/data/compare/tolerance tests/data/fuzz_regressions/tolerance"
)
declare -A DICTS=(
  [scenario_fuzzer]="-dict=tests/fuzz/json.dict"
  [object_fuzzer]="-dict=tests/fuzz/json.dict"
  [recording_fuzzer]=""
  [suite_fuzzer]="-dict=tests/fuzz/json.dict"
  [metrics_csv_fuzzer]="-dict=tests/fuzz/csv.dict"
  [protocol_fuzzer]="-dict=tests/fuzz/json.dict"
  [agent_state_fuzzer]="-dict=tests/fuzz/json.dict"
  [tolerance_fuzzer]="-dict=tests/fuzz/json.dict"
)

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# suite_fuzzer writes each input to a scratch folder under TMPDIR: keep it inside build-fuzz/.
export TMPDIR="$PWD/build-fuzz/tmp"
mkdir -p "$TMPDIR"
# One target: its summary goes to build-fuzz/<target>.report, its verdict to .status.
fuzz_one() {
  local target=$1
  local corpus="build-fuzz/corpus/$target" crashes="build-fuzz/crashes/$target"
  local log="build-fuzz/$target.log" report="build-fuzz/$target.report"
  mkdir -p "$corpus" "$crashes"
  local before after rc=0 seed_dirs="" d f
  before=$(ls "$crashes" | wc -l)
  # Seed folders that exist (git keeps no empty folder: a kind with no regression yet has none).
  for d in ${CORPORA[$target]}; do [ -d "$d" ] && seed_dirs="$seed_dirs $d"; done
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: runaway allocation.
  # shellcheck disable=SC2086
  "$BIN/$target" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$crashes/" ${DICTS[$target]} \
      "$corpus" $seed_dirs >"$log" 2>&1 || rc=$?
  after=$(ls "$crashes" | wc -l)
  {
    echo "fuzz: $target for ${SECONDS_EACH} s (log: $log)"
    grep -a -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)" "$log" | sed 's/^/  /' || true
    if [ "$rc" != 0 ] || [ "$after" != "$before" ]; then
      echo "fuzz: $target FAILED (exit $rc); last lines of $log:"
      grep -a -E "FUZZ BUG|ERROR|SUMMARY|runtime error|Test unit written" "$log" | head -20 || true
      for f in $(ls -t "$crashes" | head -5); do
        echo "  reproduce: $BIN/$target $crashes/$f"
      done
    fi
  } > "$report"
  if [ "$rc" != 0 ] || [ "$after" != "$before" ]; then echo failed; else echo ok; fi > "build-fuzz/$target.status"
}

# As many targets at a time as there are cores (each fuzzer is one process on one core).
for target in "${TARGETS[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n || true; done
  fuzz_one "$target" &
done
wait
failed=()
for target in "${TARGETS[@]}"; do
  cat "build-fuzz/$target.report"
  [ "$(cat "build-fuzz/$target.status" 2>/dev/null)" = ok ] || failed+=("$target")
done

echo "fuzzing took $(( $(date +%s) - start )) s"
if [ -n "${IRL_PHASE_LOG:-}" ]; then
  printf 'fuzzing\t%s\t%s\n' "$(( $(date +%s) - fuzz_start ))" "${#failed[@]}" >> "$IRL_PHASE_LOG"
fi
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: no crash in ${SECONDS_EACH} s per target"
