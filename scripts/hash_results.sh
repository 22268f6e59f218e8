#!/usr/bin/env bash
# Runs every scenario, suite and protocol file of the repository (scenarios/, ci/) with one
# build of irlbench and prints the SHA-256 of what each produced: result.json, the recording
# and the agent state of scenarios; the suite's result.json and each entry's result.json and
# recording; a protocol's result.json. Two builds that print the same table behave the same on
# every input the repository ships (scripts/compare_commits.sh builds two commits and diffs).
#
#   scripts/hash_results.sh BUILD_DIR OUT_DIR [--full]
#
# IRL_HASH_ONLY=REGEX limits the run to the files whose path matches (grep -E).
# The kind of each file is read by `irlbench validate`. By default each protocol runs with
# --max-evaluations 2 (its first 2 evaluations per cell, every cell trained: a stand-in that
# covers every cell's training and grasp pipeline in minutes); --full runs the protocols whole
# (tables 4.2-4.6 and the trust methods: hours on 2 cores). Episodes and cells run two at a time.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: scripts/hash_results.sh BUILD_DIR OUT_DIR [--full]" >&2; exit 2; }
bin="$1/irlbench"
out="$2"
full="${3:-}"
[ -x "$bin" ] || { echo "hash_results: $bin is not an executable" >&2; exit 2; }
mkdir -p "$out"
table="$out/hashes.tsv"
: > "$table"

hash_file() {  # label file
  [ -f "$2" ] && printf '%s\t%s\n' "$1" "$(sha256sum "$2" | cut -d' ' -f1)" >> "$table"
  return 0
}

jobs=$(nproc)
find scenarios ci -name '*.json' | LC_ALL=C sort | grep -E "${IRL_HASH_ONLY:-.}" > "$out/files.txt"
while read -r f; do
  kind=$("$bin" validate "$f" | sed -E 's/^[^:]*: valid ([a-z]+).*/\1/')
  name=$(echo "$f" | tr '/' '_' | sed 's/\.json$//')
  d="$out/$name"
  rm -rf "$d"
  echo "hash_results: $kind $f" >&2
  case "$kind" in
    scenario)
      "$bin" run "$f" --out "$d" --render-threads 1 > "$out/$name.log" 2>&1 || true
      hash_file "$f result.json" "$d/result.json"
      hash_file "$f episode.rec" "$d/episode.rec"
      hash_file "$f agent_state.json" "$d/agent_state.json" ;;
    suite)
      "$bin" suite "$f" --out "$d" --jobs "$jobs" > "$out/$name.log" 2>&1 || true
      hash_file "$f result.json" "$d/result.json"
      for e in $(find "$d" -mindepth 2 -name result.json | LC_ALL=C sort); do
        hash_file "$f ${e#"$d"/}" "$e"
        hash_file "$f $(dirname "${e#"$d"/}")/episode.rec" "$(dirname "$e")/episode.rec"
      done ;;
    protocol)
      extra=(--max-evaluations 2)
      [ "$full" = --full ] && extra=()
      "$bin" protocol "$f" --out "$d" --jobs "$jobs" "${extra[@]}" --quiet > "$out/$name.log" 2>&1 || true
      hash_file "$f result.json" "$d/result.json" ;;
    *) echo "hash_results: $f: not an input file irlbench knows" >&2; exit 2 ;;
  esac
done < "$out/files.txt"
cat "$table"
