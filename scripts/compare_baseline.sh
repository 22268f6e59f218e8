#!/usr/bin/env bash
# Compares a CI suite run with the last green one, then keeps a green run as the new baseline
# (docs/compare.md, "Baseline in CI").
#
#   scripts/compare_baseline.sh NEW_SUITE_DIR [SUITE_EXIT_CODE] [--strict] [--no-update]
#
# The baseline lives outside the clone, beside the ccache folder, so that it survives fresh
# checkouts on the same machine:
#   ${IRL_BASELINE_DIR:-$HOME/.cache/irlbench/baseline}/ci-suite
# It holds the suite's result.json and junit.xml and each episode's result.json, error.json
# and episode.rec (no HTML, no frames).
#
# NEW_SUITE_DIR is the output of `irlbench suite`. SUITE_EXIT_CODE is that command's exit code
# (0 = green); without it the run is green when its result.json says "outcome": "passed".
# The comparison (irlbench compare BASELINE NEW) prints its summary and writes compare.json,
# compare.html and junit.xml to ${IRL_COMPARE_OUT:-NEW_SUITE_DIR-compare}; tolerances come from
# $IRL_BASELINE_TOLERANCE if set (a tolerance file), else the defaults.
#
# Exit status: 0 whatever the comparison found, unless --strict (or IRL_BASELINE_STRICT=1) is
# given, then 1 when something regressed beyond tolerance. The suite's own thresholds are the
# CI gate; the baseline is a machine-local cache whose content depends on which runs came
# before on this machine, so by default a regression against it is reported, not fatal.
# 2: usage errors (no NEW_SUITE_DIR/result.json, no irlbench binary).
# A run that is not green never replaces the baseline; --no-update never replaces it.
set -euo pipefail
cd "$(dirname "$0")/.."

new_dir=""
suite_rc=""
strict="${IRL_BASELINE_STRICT:-0}"
update=1
for arg in "$@"; do
  case "$arg" in
    --strict) strict=1 ;;
    --no-update) update=0 ;;
    -*) echo "compare_baseline: unknown option $arg" >&2; exit 2 ;;
    *)
      if [ -z "$new_dir" ]; then new_dir="$arg"
      elif [ -z "$suite_rc" ]; then suite_rc="$arg"
      else echo "compare_baseline: too many arguments" >&2; exit 2
      fi ;;
  esac
done
if [ -z "$new_dir" ]; then
  echo "usage: scripts/compare_baseline.sh NEW_SUITE_DIR [SUITE_EXIT_CODE] [--strict] [--no-update]" >&2
  exit 2
fi
new_dir="${new_dir%/}"
irlbench="${IRLBENCH:-build/irlbench}"
root="${IRL_BASELINE_DIR:-$HOME/.cache/irlbench/baseline}"
baseline="$root/ci-suite"
out="${IRL_COMPARE_OUT:-$new_dir-compare}"

if [ ! -f "$new_dir/result.json" ]; then
  echo "compare_baseline: $new_dir/result.json is missing (the suite did not finish); nothing compared" >&2
  exit 2
fi
if [ ! -x "$irlbench" ]; then
  echo "compare_baseline: $irlbench is not an executable (set IRLBENCH)" >&2
  exit 2
fi

outcome=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("outcome", ""))' "$new_dir/result.json" \
  2>/dev/null || echo "unreadable")
green=0
if [ "$outcome" = passed ] && { [ -z "$suite_rc" ] || [ "$suite_rc" = 0 ]; }; then green=1; fi

rc=0
if [ -f "$baseline/result.json" ]; then
  echo "compare_baseline: $new_dir against the last green run $baseline ($(cat "$baseline/BASELINE" 2>/dev/null || echo 'origin unknown'))"
  tol=()
  if [ -n "${IRL_BASELINE_TOLERANCE:-}" ]; then tol=(--tolerance "$IRL_BASELINE_TOLERANCE"); fi
  "$irlbench" compare "$baseline" "$new_dir" --out "$out" "${tol[@]}" || rc=$?
  case "$rc" in
    0) echo "compare_baseline: no regression against the baseline" ;;
    1) echo "compare_baseline: REGRESSION against the baseline (see $out/compare.html)$([ "$strict" = 1 ] || echo '; reported, not fatal (--strict makes it fatal)')" ;;
    *) echo "compare_baseline: the baseline could not be compared (exit $rc, e.g. another suite name or an older result format); it is replaced by the next green run" ;;
  esac
else
  echo "compare_baseline: no baseline yet (looked in $baseline); a green run becomes the baseline"
fi

if [ "$update" = 1 ] && [ "$green" = 1 ]; then
  mkdir -p "$root"
  tmp="$root/.ci-suite.partial-$$"
  rm -rf "$tmp"
  mkdir -p "$tmp"
  # Only what the comparison reads: result.json, junit.xml, and per episode its result,
  # error record and recording.
  (cd "$new_dir" && find . -type f \( -path ./result.json -o -path ./junit.xml -o \
      \( -path './episodes/*' \( -name result.json -o -name error.json -o -name '*.rec' \) \) \) | sort) |
    while read -r f; do
      mkdir -p "$tmp/$(dirname "$f")"
      cp "$new_dir/$f" "$tmp/$f"
    done
  echo "commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown), stored $(date -u +%Y-%m-%dT%H:%M:%SZ)" > "$tmp/BASELINE"
  rm -rf "$baseline.old"
  if [ -d "$baseline" ]; then mv "$baseline" "$baseline.old"; fi
  mv "$tmp" "$baseline"
  rm -rf "$baseline.old"
  echo "compare_baseline: $new_dir is the new baseline ($baseline)"
elif [ "$green" != 1 ]; then
  echo "compare_baseline: the run is not green (outcome $outcome${suite_rc:+, suite exit $suite_rc}); the baseline is kept"
fi

if [ "$strict" = 1 ] && [ "$rc" = 1 ]; then exit 1; fi
exit 0
