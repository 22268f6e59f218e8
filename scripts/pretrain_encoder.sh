#!/usr/bin/env bash
# Regenerates assets/learning/encoder.pt, the affordance network's pretrained encoder, bit for bit:
# a deterministic pretraining (one thread, fixed seed) on procedurally generated shapes (bars, L, T,
# stick-and-blob, dumbbells with synthetic part labels; agent/learning/synthetic_shapes.h), never
# the object library used for evaluation. Builds only its own target into build-learning/.
#   bash scripts/pretrain_encoder.sh          # rewrite the asset, print its sha256
#   bash scripts/pretrain_encoder.sh --check  # regenerate into a temporary file, compare with the asset
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${IRL_LEARNING_BUILD:-build-learning}"
[ -f "$BUILD/CMakeCache.txt" ] || cmake -S . -B "$BUILD" -G Ninja > /dev/null
cmake --build "$BUILD" -j"$(nproc)" --target irl_pretrain_encoder > /dev/null
OUT=assets/learning/encoder.pt
if [ "${1:-}" = "--check" ]; then
  tmp=$(mktemp -d)
  "$BUILD/irl_pretrain_encoder" --out "$tmp/encoder.pt"
  if cmp -s "$tmp/encoder.pt" "$OUT"; then
    echo "encoder.pt regenerated identically: $(sha256sum "$OUT" | cut -d' ' -f1)"
    rm -rf "$tmp"
  else
    echo "encoder.pt DIFFERS from the regenerated one ($tmp/encoder.pt)" >&2
    exit 1
  fi
else
  mkdir -p assets/learning
  "$BUILD/irl_pretrain_encoder" --out "$OUT"
  sha256sum "$OUT"
fi
