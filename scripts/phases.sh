# Phase timing for scripts/test.sh, scripts/fuzz.sh and .ci/run (sourced, not run).
#
#   irl_phase NAME CMD...    runs CMD, prints "phase NAME: S s", and appends
#                            "NAME<TAB>S<TAB>exit status" to $IRL_PHASE_LOG when it is set
#   irl_ctest LOG BUILD ARGS...  ctest ARGS on BUILD with --output-on-failure, its output also
#                            kept in LOG; then the skipped tests, each with the reason it printed;
#                            each test's time is appended to $IRL_TEST_TIMES when it is set
#   irl_slowest N FILE...    the N slowest tests of such time files
#
# Wall times are whole seconds of `date +%s`: the phases are minutes long.

irl_phase() {
  local name=$1
  shift
  local t0 rc=0
  t0=$(date +%s)
  echo "== $name"
  "$@" || rc=$?
  local dt=$(( $(date +%s) - t0 ))
  echo "== $name: ${dt} s$([ "$rc" = 0 ] || echo " (exit $rc)")"
  if [ -n "${IRL_PHASE_LOG:-}" ]; then
    printf '%s\t%s\t%s\n' "$name" "$dt" "$rc" >> "$IRL_PHASE_LOG"
  fi
  return "$rc"
}

irl_ctest() {
  local log=$1 build=$2
  shift 2
  local rc=0
  # ctest's own status (the pipeline's is tee's once ctest has failed).
  ctest --test-dir "$build" --output-on-failure "$@" 2>&1 | tee "$log" || rc=${PIPESTATUS[0]}
  if grep -q "No tests were found" "$log"; then
    echo "ctest: no test matched $*: the tier labels are wrong" >&2
    return 1
  fi
  local last="$build/Testing/Temporary/LastTest.log"
  if [ -f "$last" ]; then
    python3 scripts/ctest_report.py skipped "$last"
    if [ -n "${IRL_TEST_TIMES:-}" ]; then python3 scripts/ctest_report.py times "$last" "${IRL_TEST_PREFIX:-}" >> "$IRL_TEST_TIMES"; fi
  fi
  return "$rc"
}

irl_slowest() {
  python3 scripts/ctest_report.py slowest "$@"
}
