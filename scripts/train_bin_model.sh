#!/usr/bin/env bash
# Regenerates assets/agent/bin_q_small.pt, the small bin-picking model the agent's binpick skill
# and the CI protocol (scenarios/protocols/bin_picking_ci.json) use, bit for bit: 100 training
# moves of one deterministic protocol cell on 3-part heaps (runner/tools/train_bin_model_main.cc;
# docs/bin_picking.md). About 2-5 min on the 2-core machine.
#   bash scripts/train_bin_model.sh          # rewrite the asset, print its size and sha256
#   bash scripts/train_bin_model.sh --check  # regenerate into a temporary file, compare with the asset
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${IRL_BUILD:-build}"
[ -f "$BUILD/CMakeCache.txt" ] || { echo "no $BUILD/: run scripts/build.sh first" >&2; exit 2; }
cmake --build "$BUILD" --target irl_train_bin_model > /dev/null
OUT=assets/agent/bin_q_small.pt
if [ "${1:-}" = "--check" ]; then
  tmp=$(mktemp -d)
  "$BUILD/irl_train_bin_model" --quiet --assets assets --out "$tmp/bin_q_small.pt"
  if cmp -s "$tmp/bin_q_small.pt" "$OUT"; then
    echo "bin_q_small.pt regenerated identically: $(sha256sum "$OUT" | cut -d' ' -f1)"
    rm -rf "$tmp"
  else
    echo "bin_q_small.pt DIFFERS from the regenerated one ($tmp/bin_q_small.pt)" >&2
    exit 1
  fi
else
  "$BUILD/irl_train_bin_model" --assets assets --out "$OUT"
  sha256sum "$OUT"
fi
