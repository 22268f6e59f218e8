# Tests of irl_learning (agent/learning/). irl_agent is linked only to cross-check the pixel <->
# base conversions against agent/motion/camera_geometry.h.
add_executable(agent_learning_tests
  shape_label_test.cc
  grasp_from_map_test.cc
  model_test.cc
)
target_link_libraries(agent_learning_tests PRIVATE irl_learning irl_agent GTest::gtest_main)
target_compile_definitions(agent_learning_tests PRIVATE IRL_ASSETS_DIR="${IRL_AGENT_TEST_ASSETS}")
gtest_discover_tests(agent_learning_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
