add_executable(sim_tests
  kinematics_parity_test.cc
  depth_test.cc
  recording_test.cc
  physics_replay_test.cc
  world_test.cc
  deprojection_test.cc
  props_test.cc
)
target_link_libraries(sim_tests PRIVATE irl_sim irl_agent GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE IRL_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
