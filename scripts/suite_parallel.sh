#!/usr/bin/env bash
# Runs a suite (or a protocol) as N shards with GNU parallel on this machine, then merges
# them; the merged result.json / junit.xml are byte-identical to an unsharded `irlbench suite`
# (`irlbench protocol`) run. A file with "kind": "protocol" is run as a protocol.
#
#   scripts/suite_parallel.sh FILE.json OUT_DIR [SHARDS] [extra `irlbench suite|protocol` options...]
#
#   SHARDS     number of shards run at once (default: the number of cores)
#   IRLBENCH   the binary (default: build/irlbench next to this script)
#   e.g. scripts/suite_parallel.sh ci/suite.json /tmp/ci 2 --episode-timeout 300
#        scripts/suite_parallel.sh scenarios/protocols/table_4_2.json /tmp/t42 2 --max-evaluations 4
#
# Each shard writes OUT_DIR/shards/K/ (one episode or cell at a time: --jobs 1) and is run with
# --resume, so rerunning this script after an interruption only runs what is missing.
# Exit code: merge's (0 all thresholds met, 1 a threshold failed or an episode errored,
# 2 bad input or an incomplete shard).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if [ $# -lt 2 ]; then
  sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
suite="$1"; out="$2"; shift 2
shards="$(nproc)"
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then shards="$1"; shift; fi
irlbench="${IRLBENCH:-$here/../build/irlbench}"
command -v parallel >/dev/null || { echo "suite_parallel.sh: GNU parallel is missing (apt-get install parallel; scripts/deps.sh installs it)" >&2; exit 2; }

cmd=suite
if grep -Eq '"kind"[[:space:]]*:[[:space:]]*"protocol"' "$suite"; then cmd=protocol; fi
# Validate first (exit 2, nothing written) rather than failing N times in parallel.
"$irlbench" "$cmd" "$suite" --out "$out" --list "$@" >/dev/null
start=$(date +%s)
mkdir -p "$out/shards"
# Shard exit codes 0/1 are results (merge reads them); merge refuses incomplete shards.
set +e
parallel --will-cite --halt never -j "$shards" --line-buffer --tagstring '[shard {}/'"$shards"']' \
  "$irlbench" "$cmd" "$suite" --out "$out/shards/{}" --shard "{}/$shards" --jobs 1 --resume "$@" \
  ::: $(seq 1 "$shards")
set -e
shard_dirs=()
for k in $(seq 1 "$shards"); do shard_dirs+=("$out/shards/$k"); done
rc=0
"$irlbench" merge "${shard_dirs[@]}" --out "$out" || rc=$?
echo "suite_parallel.sh: $shards shard(s), wall $(( $(date +%s) - start )) s"
exit "$rc"
