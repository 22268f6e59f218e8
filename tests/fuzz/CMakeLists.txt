# libFuzzer targets for irlbench's input readers (scripts/fuzz.sh runs them). They exist in the
# sanitizer build only (clang, -DIRL_SANITIZE=ON: scripts/sanitize_build.sh), where every
# library already carries AddressSanitizer, UndefinedBehaviorSanitizer and the coverage
# instrumentation libFuzzer needs, so the fuzzers reuse the objects the sanitizer tests built.
#
#   scenario, object, recording, suite, metrics CSV (with the trust metrics of what it
#   accepts), protocol, tolerance files of `irlbench compare`, and IrlAgent::LoadState on
#   agent-state files.
foreach(name scenario_fuzzer object_fuzzer recording_fuzzer suite_fuzzer metrics_csv_fuzzer
             protocol_fuzzer tolerance_fuzzer agent_state_fuzzer)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE irl_runner_input irl_test_paths)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The tolerance files are read by `irlbench compare` (runner/compare/), outside runner/input/.
target_link_libraries(tolerance_fuzzer PRIVATE irl_runner)
