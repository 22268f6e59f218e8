# Scenario and object-file reading (runner/input/scenario.cc, runner/input/object_library.cc,
# runner/input/json_reader.cc). tests/data is a fake assets directory: tests/data/objects/ holds small
# object models and tests/data/robot/ur10e_2f85.xml a placeholder robot.

add_executable(runner_scenario_tests
  input/scenario_test.cc
  input/scenario_values_test.cc
  input/object_library_test.cc
)
target_link_libraries(runner_scenario_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_scenario_tests)

# The decisions CSV of `irlbench metrics` (runner/input/metrics_csv.cc; fixtures in tests/data/metrics/).
add_executable(runner_metrics_csv_tests input/metrics_csv_test.cc)
target_link_libraries(runner_metrics_csv_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_metrics_csv_tests)

# End-to-end tests of the binary.
add_executable(runner_cli_tests cli/cli_test.cc cli/cli_metrics_test.cc)
target_link_libraries(runner_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json irl_test_paths)
add_dependencies(runner_cli_tests irlbench)
gtest_discover_tests(runner_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 12 TIMEOUT 300)

# The episode loop with a hand-built task kind (no rendering).
add_executable(runner_episode_loop_tests episode/episode_loop_test.cc)
target_link_libraries(runner_episode_loop_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_episode_loop_tests DISCOVERY_TIMEOUT 60)

# Every library object picked by its default part (in-process episodes, no rendering).
add_executable(runner_episode_tests episode/episode_test.cc)
target_link_libraries(runner_episode_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_episode_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The inputs the libFuzzer targets of fuzz/ found (tests/data/fuzz_regressions/), replayed
# through their parsers.
add_executable(runner_fuzz_regression_tests input/fuzz_regression_test.cc)
target_link_libraries(runner_fuzz_regression_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_fuzz_regression_tests)

# Bad input through the binary, one test per class of bad input: exit 2, the file (and key or
# line) named, nothing written.
add_executable(runner_bad_input_tests cli/bad_input_test.cc)
target_link_libraries(runner_bad_input_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json irl_test_paths)
add_dependencies(runner_bad_input_tests irlbench)
gtest_discover_tests(runner_bad_input_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# `irlbench suite` / `merge` end to end (tests/data/suites/, fast scenarios without rendering):
# bad suite files, --jobs and shard + merge equality, crash/hang isolation, resume, SIGTERM,
# JUnit (xmllint from libxml2-utils).
add_executable(runner_suite_tests suite/suite_test.cc)
target_link_libraries(runner_suite_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json irl_test_paths)
add_dependencies(runner_suite_tests irlbench)
gtest_discover_tests(runner_suite_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The GNU parallel path (scripts/suite_parallel.sh, 2 shards) equals the unsharded run.
add_test(NAME suite_parallel_two_shards
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suite/suite_parallel_test.sh $<TARGET_FILE:irlbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(suite_parallel_two_shards PROPERTIES TIMEOUT 300)

# Grasp trials and counterfactual grasp outcomes (runner/episode/grasp_trial.h) on the library
# screwdriver: held / authorised / prohibited labels, the copy leaves the state bit-identical,
# interleaved counterfactuals do not disturb an episode (one wrist render at the end).
add_executable(runner_grasp_trial_tests episode/grasp_trial_test.cc)
target_link_libraries(runner_grasp_trial_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_grasp_trial_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The decision pictures of the reports (runner/episode/decision_picture.h): decoded back and
# checked pixel by pixel.
add_executable(runner_decision_picture_tests episode/decision_picture_test.cc)
target_link_libraries(runner_decision_picture_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_decision_picture_tests)

# The thesis scenario end to end (thesis table 6.4): two runs (determinism) and the saved-state reuse.
add_executable(runner_interaction_episode_tests episode/interaction_episode_test.cc)
target_link_libraries(runner_interaction_episode_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_interaction_episode_tests DISCOVERY_TIMEOUT 60
  PROPERTIES COST 35 TIMEOUT 900 LABELS "e2e")

# The dialogue scenarios (scenarios/dialogue/): the short ones, in the default tier (~3 s).
add_executable(runner_dialogue_scenarios_tests episode/dialogue_scenarios_test.cc)
target_link_libraries(runner_dialogue_scenarios_tests PRIVATE irl_runner GTest::gtest_main irl_test_dialogue)
gtest_discover_tests(runner_dialogue_scenarios_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 10 TIMEOUT 120)

# The bin scenario (scenarios/bin/clear_bin_request.json): a person asks the robot to clear a
# 3-part heap; its bin skill with the shipped model (~1-3 min on 2 shared cores), hence the full tier.
add_executable(runner_bin_scenarios_tests episode/bin_scenarios_test.cc)
target_link_libraries(runner_bin_scenarios_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
add_test(NAME runner_bin_scenarios_tests COMMAND runner_bin_scenarios_tests)
set_tests_properties(runner_bin_scenarios_tests PROPERTIES TIMEOUT 1200 LABELS "full")

# The word-learning dialogue scenarios (scenarios/dialogue/new_task_word.json, task_synonym.json,
# contradiction.json): full interactions with grasp training (~15-130 s each on 2 shared cores),
# hence the full tier; task_synonym and contradiction also run in the CI suite (ci/suite.json).
# The repair scenarios (scenarios/dialogue/mistakes_and_repair.json, stop_mid_motion.json,
# stop_at_full_speed.json, wrong_during_grasp.json): full interactions with grasp training, hence the
# full tier; the first two also run in the CI suite (ci/suite.json).
add_executable(runner_repair_scenarios_tests episode/repair_scenarios_test.cc)
target_link_libraries(runner_repair_scenarios_tests PRIVATE irl_runner GTest::gtest_main irl_test_dialogue)
gtest_discover_tests(runner_repair_scenarios_tests DISCOVERY_TIMEOUT 60
  PROPERTIES COST 30 TIMEOUT 900 LABELS "full")

add_executable(runner_word_learning_tests episode/word_learning_scenarios_test.cc)
target_link_libraries(runner_word_learning_tests PRIVATE irl_runner GTest::gtest_main irl_test_dialogue)
gtest_discover_tests(runner_word_learning_tests DISCOVERY_TIMEOUT 60
  PROPERTIES COST 30 TIMEOUT 900 LABELS "full")

# Preference reuse (scenarios/dialogue/four_people_two_preferences.json): four people, two grasp
# preferences, two trainings; a full interaction with grasp training, hence the full tier.
add_executable(runner_preference_reuse_tests episode/preference_reuse_scenarios_test.cc)
target_link_libraries(runner_preference_reuse_tests PRIVATE irl_runner GTest::gtest_main irl_test_dialogue)
gtest_discover_tests(runner_preference_reuse_tests DISCOVERY_TIMEOUT 60
  PROPERTIES COST 30 TIMEOUT 900 LABELS "full")

# The agent's look (io::AgentOutput::look): the first 20 s of the thesis scenario rendered
# frame by frame and as the agent asks, the same behaviour and frames.
add_executable(runner_camera_look_tests episode/camera_look_test.cc)
target_link_libraries(runner_camera_look_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_camera_look_tests DISCOVERY_TIMEOUT 60
  PROPERTIES COST 22 TIMEOUT 300 LABELS "e2e")

# The question oracle (runner/episode/question_oracle.cc) on hand-built interaction specs, the
# graders' source scan (no agent parser, no knowledge report for grading), the task lessons'
# part of wrong_knowledge_at_end (runner/episode/repair_grading.h), and the
# interaction keys of a scenario (runner/input/interaction_reader.cc): each bad fixture
# (tests/data/scenarios/bad_interaction_*.json) through the library and the binary.
add_executable(runner_interaction_tests episode/question_oracle_test.cc episode/grader_firewall_test.cc
  episode/repair_grading_test.cc input/interaction_reader_test.cc input/mistake_reader_test.cc input/script_knowledge_test.cc)
target_link_libraries(runner_interaction_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
add_dependencies(runner_interaction_tests irlbench)
gtest_discover_tests(runner_interaction_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 50 TIMEOUT 300)

# Protocol files (runner/protocols/protocol.h): bad fixtures (tests/data/protocols/bad_*.json) through the
# reader and the binary, the shipped protocols read, and the CI protocol
# (scenarios/protocols/ci_short.json) reaches >= 8/9 with no prohibited contact, in process and
# through the binary with the same result.json (~25 s).
add_executable(runner_protocol_tests protocols/protocol_test.cc)
target_link_libraries(runner_protocol_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
add_dependencies(runner_protocol_tests irlbench)
gtest_discover_tests(runner_protocol_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The CI protocols of tables 4.3-4.6 (scenarios/protocols/ci_table_4_*.json, subsets of the development
# protocols): through the binary, their expect bounds, cell labels and counts, and the recorded
# result hashes (~15 s each).
add_executable(runner_ci_tables_tests protocols/ci_tables_test.cc)
target_link_libraries(runner_ci_tables_tests PRIVATE irl_runner GTest::gtest_main nlohmann_json::nlohmann_json irl_test_paths)
add_dependencies(runner_ci_tables_tests irlbench)
gtest_discover_tests(runner_ci_tables_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "e2e" COST 40)

# The trust-methods protocol (runner/protocols/protocol_trust.h): scenarios/protocols/ci_trust.json with 2
# decisions per subset, every method's tau in [0, 1], metrics.trust = irlbench metrics of the
# per-decision list, the binary's result.json byte-identical (~1-2 min: 2 runs); the depth
# sensor model (runner/protocols/protocol_depth_noise.h) on a synthetic frame.
# The practice poses of the trust protocol's practice variant (runner/protocols/trust_practice.h) on
# the shipped trust protocols: clear of every evaluation pose, their own stream (< 1 s).
add_executable(runner_trust_practice_tests protocols/trust_practice_test.cc)
target_link_libraries(runner_trust_practice_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
gtest_discover_tests(runner_trust_practice_tests DISCOVERY_TIMEOUT 60)

add_executable(runner_protocol_trust_tests protocols/protocol_trust_test.cc)
target_link_libraries(runner_protocol_trust_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
add_dependencies(runner_protocol_trust_tests irlbench)
gtest_discover_tests(runner_protocol_trust_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900 LABELS "e2e")

# The short active-learning scenario: the act-or-ask gate, the decision table, and the
# counterfactual labels leaving the episode bit-identical: against the recorded hash of an
# unlabelled run in the default tier (one episode, ~1 min), against a second episode in the full
# tier.
add_executable(runner_active_learning_tests episode/active_learning_test.cc)
target_link_libraries(runner_active_learning_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
add_test(NAME runner_active_learning_tests COMMAND runner_active_learning_tests --gtest_filter=-ActiveLearningFull.*)
set_tests_properties(runner_active_learning_tests PROPERTIES TIMEOUT 900 LABELS "e2e" COST 60)
add_test(NAME runner_active_learning_tests_both_runs
  COMMAND runner_active_learning_tests --gtest_filter=ActiveLearningFull.*)
set_tests_properties(runner_active_learning_tests_both_runs PROPERTIES TIMEOUT 900 LABELS "full")

# `irlbench compare` (runner/compare/, runner/cli/compare_command.cc) on the hand-written result
# folders of tests/data/compare/: each verdict, added/removed entries, protocol cells by labels,
# Wilson and seed intervals, tolerance files (bad ones: exit 2, file and key named), identity mode,
# kind and suite-name mismatches, compare.json against reports/schema/compare.schema.json
# (python3-jsonschema) and byte-identical on a second run. In process and through the binary.
add_executable(runner_compare_tests compare/compare_test.cc)
target_link_libraries(runner_compare_tests PRIVATE irl_runner GTest::gtest_main nlohmann_json::nlohmann_json irl_test_paths)
add_dependencies(runner_compare_tests irlbench)
gtest_discover_tests(runner_compare_tests TEST_PREFIX "compare." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# Scale-out (docs/scale-out.md): two protocol shards merged, and `protocol --jobs 2` with a
# crashed cell completed by --resume, give the in-process result.json byte for byte
# (tests/data/protocols/scale_cells.json: 3 cells, 1 pose each); bad --shard / --cell / merge
# input; longest-first scheduling of suites. ~35 s of CPU.
add_executable(runner_scale_out_tests protocols/scale_out_test.cc)
target_link_libraries(runner_scale_out_tests PRIVATE irl_runner GTest::gtest_main nlohmann_json::nlohmann_json irl_test_paths)
add_dependencies(runner_scale_out_tests irlbench)
gtest_discover_tests(runner_scale_out_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Bin picking (runner/protocols/bin_heap_run.h, bin_picking_cell.h): the clearing loop on a 3-part
# heap and its determinism (a few moves, default tier); the short CI protocol (about 50 moves
# twice, label `full`).
add_executable(runner_bin_picking_tests protocols/bin_picking_test.cc)
target_link_libraries(runner_bin_picking_tests PRIVATE irl_runner GTest::gtest_main irl_test_paths)
add_test(NAME runner_bin_picking_tests COMMAND runner_bin_picking_tests --gtest_filter=-BinPickingFull.*)
set_tests_properties(runner_bin_picking_tests PROPERTIES TIMEOUT 300)
add_test(NAME runner_bin_picking_full_tests COMMAND runner_bin_picking_tests --gtest_filter=BinPickingFull.*)
set_tests_properties(runner_bin_picking_full_tests PROPERTIES TIMEOUT 3600 LABELS "full")
# The shipped small bin-picking model (assets/agent/bin_q_small.pt) regenerates bit for bit from
# its training tool (scripts/train_bin_model.sh --check: 100 training moves, a few minutes).
add_test(NAME bin_model_regenerates COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/train_bin_model.sh --check
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(bin_model_regenerates PROPERTIES TIMEOUT 1800 LABELS "full" ENVIRONMENT "IRL_BUILD=${CMAKE_BINARY_DIR}")
