#!/usr/bin/env bash
# Sets up, builds and runs the tests. Idempotent. Each phase prints its wall time.
#
#   scripts/test.sh             the default tier, what CI runs: unit tests, end-to-end tests
#                               (label e2e), the CI regression suite ci/suite.json checked against
#                               the result schema and compared with the last green run
#   scripts/test.sh --full      the pre-release check: the default tier, then every heavy test
#                               (label full) and the full protocols (tables 4.2-4.6, the trust
#                               methods) and the long active-learning scenario, into build/full/
#   scripts/test.sh --sanitize  the AddressSanitizer + UndefinedBehaviorSanitizer build (clang) of
#                               the libraries that parse input or manage memory, their tests and
#                               one end-to-end episode, into build-asan/ (shared with the fuzzers
#                               of scripts/fuzz.sh: scripts/sanitize_build.sh)
#
# Extra arguments go to ctest (e.g. -R Protocol). The budget of each phase is in the README
# ("CI: phases and budgets"); .ci/run prints the table.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/phases.sh

mode=default
case "${1:-}" in
  --full) mode=full; shift ;;
  --sanitize) mode=sanitize; shift ;;
esac

irl_phase "packages" source scripts/deps.sh

if [ "$mode" = sanitize ]; then
  # The targets of the sanitizer run: every library that parses input (scenario, object,
  # interaction, protocol, suite, metrics CSV, recording, agent state, training-example bytes)
  # or manages memory by hand (recording buffers, frames, the BT engine), through their tests,
  # plus one real episode (the smoke scenario, rendered, through the binary).
  ASAN_TESTS=(runner_scenario_tests runner_metrics_csv_tests runner_fuzz_regression_tests
              runner_interaction_tests runner_episode_tests sim_tests agent_bt_tests
              agent_cognition_tests agent_language_memory_tests agent_knowledge_memory_tests
              agent_learning_tests reports_tests reports_junit_tests reports_html_tests irlbench)
  source scripts/sanitize_build.sh
  irl_phase "sanitizer build" irl_asan_build "${ASAN_TESTS[@]}"
  # handle_segv=0: a deliberate SIGSEGV (fault injection) must kill a child by signal, as
  # without the sanitizer.
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:handle_segv=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
  # Exactly the test executables built above (each is one CTest test named after it:
  # tests/CMakeLists.txt); tests labelled full stay out.
  # The bad interaction fixtures go through the library under the sanitizers; through the
  # binary (two processes per fixture) only in the normal build: the binary adds no reader.
  # Of the affordance-model training cases, the sanitizers run the ones that exercise distinct
  # code (one training from a demonstration, online augmentation, the encoder's pretraining and
  # the model bytes); the others repeat that training loop with other data or seeds to check
  # learned results and determinism (libtorch itself is not instrumented), more than half of
  # that executable's sanitized time, and run in the normal build only.
  asan_run() {
    local names=("${ASAN_TESTS[@]/irlbench}")
    local repeats='AffordanceModel.SameSeedSameWeightsDifferentSeedDifferentWeights'
    repeats+=':AffordanceModel.LearnsTheHeadWhenThatIsWhatWasDemonstrated'
    repeats+=':AffordanceModel.TuplesAndStepsGrowWithTheDemonstrations'
    repeats+=':AffordanceModel.FrozenEncoder*'
    export GTEST_FILTER="-ErrorClasses/BadInteraction.Binary*:$repeats"
    local re
    re="^($(printf '%s\n' "${names[@]}" | grep . | paste -sd'|'))\$"
    IRL_TEST_PREFIX="asan: " irl_ctest build-asan/ctest.log build-asan -j"$(nproc)" -LE '^full$' -R "$re" "$@"
  }
  irl_phase "sanitizer tests" asan_run "$@"
  asan_episode() {
    local out
    out=$(mktemp -d)
    build-asan/irlbench run scenarios/smoke/pick_by_part.json --out "$out/run" --render-threads 1
    local rc=$?
    rm -rf "$out"
    return $rc
  }
  irl_phase "sanitizer episode (pick_by_part)" asan_episode
  exit 0
fi

irl_phase "configure + build" bash scripts/build.sh

if [ -z "${IRL_TEST_TIMES:-}" ]; then
  export IRL_TEST_TIMES=build/test_times.tsv
  : > "$IRL_TEST_TIMES"
fi
irl_phase "unit tests" irl_ctest build/ctest_unit.log build -j"$(nproc)" -LE '^(e2e|full)$' "$@"
irl_phase "end-to-end tests" irl_ctest build/ctest_e2e.log build -j"$(nproc)" -L '^e2e$' -LE '^full$' "$@"

# The CI regression suite (ci/suite.json), two episodes at a time.
suite_rc=0
irl_phase "CI suite" ./build/irlbench suite ci/suite.json --out build/ci-suite --jobs 2 || suite_rc=$?
echo "CI suite report: build/ci-suite/report.html, junit: build/ci-suite/junit.xml"
# The suite's own result.json and every episode result in it against the published schema.
irl_phase "CI suite schema" /usr/bin/python3 tests/reports/validate_dir.py \
  --schema reports/schema/result.schema.json build/ci-suite
if [ -x scripts/compare_baseline.sh ]; then
  irl_phase "CI suite vs last green run" bash scripts/compare_baseline.sh build/ci-suite "$suite_rc"
fi

if [ "$mode" = full ]; then
  irl_phase "heavy tests (label full)" irl_ctest build/ctest_full.log build -j"$(nproc)" -L '^full$' "$@"
  full_protocols() {
    local rc=0 p
    mkdir -p build/full
    for p in table_4_2 table_4_3 table_4_4 table_4_5 table_4_6 trust_methods; do
      ./build/irlbench protocol "scenarios/protocols/$p.json" --out "build/full/$p" $(protocol_jobs) || rc=1
    done
    ./build/irlbench run scenarios/active_learning/active_learning.json --out build/full/active_learning || rc=1
    return $rc
  }
  protocol_jobs() { ./build/irlbench protocol --help 2>/dev/null | grep -q -- '--jobs' && echo "--jobs $(nproc)"; }
  irl_phase "full protocols" full_protocols
fi
echo "slowest tests:"
irl_slowest 10 "$IRL_TEST_TIMES"
exit "$suite_rc"
