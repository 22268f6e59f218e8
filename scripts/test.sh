#!/usr/bin/env bash
# Sets up, builds and runs the tests (CTest). Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
start=$(date +%s)
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
echo "tests took $(( $(date +%s) - start )) s"
