add_executable(sim_tests
  kinematics_parity_test.cc
  depth_test.cc
  recording_test.cc
  physics_replay_test.cc
  world_test.cc
  deprojection_test.cc
  props_test.cc
  state_edit_test.cc
  grasp_watch_test.cc
  io/check_test.cc
  sensor_noise_test.cc
  ground_truth_test.cc
  heap_test.cc
)
target_link_libraries(sim_tests PRIVATE irl_sim irl_agent irl_runner_input GTest::gtest_main irl_test_paths)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)

# Heaps of 6 and 10 parts over three seeds (settling and rendering them takes a few seconds):
# the full tier only; sim_tests settles one 3-part heap in the default tier.
add_executable(sim_heap_full_tests heap_full_test.cc)
target_link_libraries(sim_heap_full_tests PRIVATE irl_sim irl_agent irl_runner_input GTest::gtest_main irl_test_paths)
add_test(NAME sim_heap_full_tests COMMAND sim_heap_full_tests)
set_tests_properties(sim_heap_full_tests PROPERTIES TIMEOUT 600 LABELS "full")
