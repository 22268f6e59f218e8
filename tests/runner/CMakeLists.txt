# Scenario and object-file reading (runner/scenario.cc, runner/object_library.cc,
# runner/json_reader.cc). tests/data is a fake assets directory: tests/data/objects/ holds small
# object models and tests/data/robot/ur10e_2f85.xml a placeholder robot.
include(GoogleTest)

add_executable(runner_scenario_tests
  scenario_test.cc
  object_library_test.cc
)
target_link_libraries(runner_scenario_tests PRIVATE irl_runner GTest::gtest_main)
target_compile_definitions(runner_scenario_tests PRIVATE
  IRL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  IRL_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets"
)
gtest_discover_tests(runner_scenario_tests)

# End-to-end tests of the binary.
add_executable(runner_cli_tests cli_test.cc)
target_link_libraries(runner_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
add_dependencies(runner_cli_tests irlbench)
target_compile_definitions(runner_cli_tests PRIVATE
  IRLBENCH_BIN="$<TARGET_FILE:irlbench>"
  IRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  IRL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
gtest_discover_tests(runner_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Every library object picked by its default part (in-process episodes, no rendering).
add_executable(runner_episode_tests episode_test.cc)
target_link_libraries(runner_episode_tests PRIVATE irl_runner GTest::gtest_main)
target_compile_definitions(runner_episode_tests PRIVATE
  IRL_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(runner_episode_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
