#!/usr/bin/env bash
# Builds two commits in worktrees under /tmp and diffs what every scenario, suite and protocol
# of the repository produces with each (scripts/hash_results.sh, run with the scripts of the
# newer commit). Exit 0 when every hash is equal.
#
#   scripts/compare_commits.sh OLD_COMMIT NEW_COMMIT [--full]
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: scripts/compare_commits.sh OLD_COMMIT NEW_COMMIT [--full]" >&2; exit 2; }
root="${IRL_COMPARE_ROOT:-/tmp/irl-compare}"
mkdir -p "$root"
for c in "$1" "$2"; do
  sha=$(git rev-parse --short "$c")
  wt="$root/$sha"
  [ -d "$wt" ] || git worktree add --detach "$wt" "$c" > /dev/null
  (cd "$wt" && bash scripts/build.sh > "$root/$sha.build.log" 2>&1) || { echo "build of $c failed: $root/$sha.build.log" >&2; exit 1; }
  bash scripts/hash_results.sh "$wt/build" "$root/$sha.out" ${3:-} > /dev/null
done
a="$root/$(git rev-parse --short "$1").out/hashes.tsv"
b="$root/$(git rev-parse --short "$2").out/hashes.tsv"
echo "$(wc -l < "$a") hashes of $1, $(wc -l < "$b") of $2"
if diff "$a" "$b"; then echo "identical: every result.json, recording and agent state"; else exit 1; fi
