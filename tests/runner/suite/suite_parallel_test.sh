#!/usr/bin/env bash
# The GNU parallel path of sharded suites: scripts/suite_parallel.sh with 2 shards gives the same
# result.json and junit.xml, byte for byte, as an unsharded `irlbench suite` run.
# Usage (CTest): suite_parallel_test.sh IRLBENCH SOURCE_DIR
set -euo pipefail
bin="$1"; src="$2"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/irlbench_suite_parallel_test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
suite="$src/tests/data/suites/fast.json"
"$bin" suite "$suite" --out "$tmp/all" --jobs 2 --quiet >/dev/null
IRLBENCH="$bin" "$src/scripts/suite_parallel.sh" "$suite" "$tmp/par" 2 --quiet >/dev/null
cmp "$tmp/all/result.json" "$tmp/par/result.json"
cmp "$tmp/all/junit.xml" "$tmp/par/junit.xml"
[ -f "$tmp/par/shards/1/shard.json" ] && [ -f "$tmp/par/shards/2/shard.json" ]
echo "suite_parallel.sh, 2 shards: result.json and junit.xml identical to the unsharded run"
