#!/usr/bin/env bash
# Sets up, builds and runs the tests (CTest). Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then  # ASan + UBSan build of everything into build-asan/
  shift
  source scripts/deps.sh
  start=$(date +%s)
  [ -f build-asan/CMakeCache.txt ] || cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIRL_SANITIZE=ON
  cmake --build build-asan -j"$(nproc)"
  # handle_segv=0: the crash-isolation tests need a deliberate SIGSEGV to kill the child by
  # signal, as it does without the sanitizer.
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:handle_segv=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
  # The result-schema and browser tests check report files, not memory safety: they run every
  # scenario again (minutes each under the sanitizers) and are covered by the normal build. The
  # active-learning and trust-protocol end-to-end tests (several trainings and episodes each,
  # 10+ min under ASan) run in the normal build too; the thesis episode stays in this one.
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" \
    -E '^(reports_result_schema|reports_browser|ActiveLearning\..*|ProtocolTrust\..*)$' "$@"
  echo "sanitizer build + tests took $(( $(date +%s) - start )) s"
  exit 0
fi
bash scripts/build.sh
start=$(date +%s)
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
echo "unit and end-to-end tests took $(( $(date +%s) - start )) s"
# The CI regression suite (ci/suite.json), two episodes at a time; its wall time is printed.
suite_start=$(date +%s)
suite_rc=0
./build/irlbench suite ci/suite.json --out build/ci-suite --jobs 2 || suite_rc=$?
echo "regression suite ci/suite.json (--jobs 2) took $(( $(date +%s) - suite_start )) s;" \
     "report: build/ci-suite/report.html, junit: build/ci-suite/junit.xml"
# The suite's own result.json and every episode result in it against the published schema.
/usr/bin/python3 - build/ci-suite <<'PY'
import glob, json, sys
import jsonschema
schema = json.load(open("reports/schema/result.schema.json"))
validator = jsonschema.Draft202012Validator(schema)
files = [sys.argv[1] + "/result.json"] + sorted(glob.glob(sys.argv[1] + "/episodes/*/result.json"))
bad = 0
for f in files:
    for e in validator.iter_errors(json.load(open(f))):
        bad += 1
        print("schema: %s: %s: %s" % (f, "/".join(map(str, e.absolute_path)), e.message))
print("schema: %d result file(s) of the CI suite checked, %d error(s)" % (len(files), bad))
sys.exit(1 if bad else 0)
PY
exit "$suite_rc"
