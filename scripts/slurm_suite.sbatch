#!/usr/bin/env bash
# A Slurm job array running an irlbench suite (or a protocol: a file with "kind": "protocol")
# as N shards (one array task per shard), then a merge job that starts when every task has
# ended. The merged result.json / junit.xml are byte-identical to an unsharded run. An example
# to adapt (partition, account, limits).
#
# Submit both jobs (from the repository, on a node that sees the shared file system):
#   scripts/slurm_suite.sbatch --submit SUITE.json OUT_DIR SHARDS
# which runs:
#   jid=$(sbatch --parsable --array=1-SHARDS scripts/slurm_suite.sbatch SUITE.json OUT_DIR)
#   sbatch --dependency=afterany:$jid --export=ALL,IRL_MERGE=1 --array= \
#          scripts/slurm_suite.sbatch SUITE.json OUT_DIR
# afterany, not afterok: a shard whose thresholds fail exits 1 and must still be merged;
# merge itself refuses (exit 2) if a shard is missing or incomplete. A preempted or failed
# task can be resubmitted alone (sbatch --array=K ...): shards run with --resume.
#
#SBATCH --job-name=irlbench-suite
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=4G
#SBATCH --time=02:00:00
#SBATCH --output=irlbench-suite-%A_%a.out
#SBATCH --requeue
set -euo pipefail

if [ "${1:-}" = "--submit" ]; then
  [ $# -eq 4 ] || { echo "usage: $0 --submit SUITE.json OUT_DIR SHARDS" >&2; exit 2; }
  suite="$2"; out="$3"; shards="$4"
  cmd=suite
  if grep -Eq '"kind"[[:space:]]*:[[:space:]]*"protocol"' "$suite"; then cmd=protocol; fi
  "${IRLBENCH:-build/irlbench}" "$cmd" "$suite" --out "$out" --list >/dev/null  # exit 2 if bad
  jid=$(sbatch --parsable --array=1-"$shards" "$0" "$suite" "$out")
  mid=$(sbatch --parsable --dependency=afterany:"${jid%%;*}" --export=ALL,IRL_MERGE=1,IRL_SHARDS="$shards" \
        --job-name=irlbench-merge --cpus-per-task=1 "$0" "$suite" "$out")
  echo "submitted shards as job array $jid, merge as job $mid; result: $out/result.json"
  exit 0
fi

[ $# -eq 2 ] || { echo "usage: sbatch --array=1-N $0 SUITE.json OUT_DIR" >&2; exit 2; }
suite="$1"; out="$2"
irlbench="${IRLBENCH:-build/irlbench}"   # a binary every node can run (shared file system)

if [ "${IRL_MERGE:-0}" = 1 ]; then
  shards="${IRL_SHARDS:?IRL_SHARDS (the number of shards) is not set}"
  dirs=()
  for k in $(seq 1 "$shards"); do dirs+=("$out/shards/$k"); done
  exec "$irlbench" merge "${dirs[@]}" --out "$out"
fi

cmd=suite
if grep -Eq '"kind"[[:space:]]*:[[:space:]]*"protocol"' "$suite"; then cmd=protocol; fi
k="${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}"
n="${IRL_SHARDS:-${SLURM_ARRAY_TASK_COUNT:-$(( SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1 ))}}"
# One episode (cell) per allocated core; a threshold failure (exit 1) is a result, not a job failure.
rc=0
"$irlbench" "$cmd" "$suite" --out "$out/shards/$k" --shard "$k/$n" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume --quiet || rc=$?
[ "$rc" -le 1 ] && exit 0
exit "$rc"
