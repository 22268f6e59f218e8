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
