#!/usr/bin/env bash
# Re-records tests/data/determinism/*.json: the hashes of the thesis scenario's and the short
# protocols' results (ci_short, ci_trust, ci_table_4_*) and of the short active-learning scenario without labels with the CPU and kernels they were made with (tests/runner/recorded_hashes.h).
# Run it after a change that alters results on purpose, and commit the files with that change,
# saying so in the message. The default tier then fails when a machine drifts from them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >/dev/null
IRL_RECORD_HASHES=1 ctest --test-dir build --output-on-failure -j"$(nproc)" \
  -R '^(runner_interaction_episode_tests|runner_protocol_trust_tests|runner_active_learning_tests|ProtocolCiShort\..*|runner_ci_tables_tests)$'
git --no-pager diff --stat -- tests/data/determinism || true
