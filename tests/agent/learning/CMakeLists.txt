# Tests of irl_learning (agent/learning/). The pixel <-> base conversions are cross-checked against
# agent/geometry/camera_geometry.h (irl_geometry, linked through irl_learning).
add_executable(agent_learning_tests
  shape_label_test.cc
  preference_agreement_test.cc
  grasp_from_map_test.cc
  gripper_grasp_test.cc
  shape_axis_test.cc
  minibatch_loop_test.cc
  model_test.cc
  torch_boundary_test.cc
)
target_link_libraries(agent_learning_tests PRIVATE irl_learning GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_learning_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 22 TIMEOUT 120)

# The grown part region (agent/learning/part_region.h) and the major axis's end cue
# (shape_axis.h) on rendered frames of every library object, against the simulator's true part
# masks: the tests link the simulator and the operators.
add_executable(agent_learning_rendered_tests part_region_test.cc shape_axis_on_library_test.cc)
target_link_libraries(agent_learning_rendered_tests PRIVATE irl_learning irl_agent irl_sim irl_operators
                      irl_runner_input GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_learning_rendered_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# Trust methods of irl_learning (trust_net.h, trust_uncertainty.h), scored with reports/trust_metrics.
add_executable(agent_learning_trust_tests
  trust_net_test.cc
  trust_calibration_test.cc
  trust_uncertainty_test.cc
  trust_method_test.cc
  contact_check_test.cc
  gripper_frame_test.cc
  platt_scaling_test.cc
)
target_link_libraries(agent_learning_trust_tests PRIVATE irl_learning irl_reports GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_learning_trust_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 18 TIMEOUT 300)

# The kernel pinning (agent/learning/cpu_kernels.h): a probe that trains a small network and
# prints its weights' hash, run by the test with different environments.
add_executable(learning_kernels_probe kernels_probe.cc)
target_link_libraries(learning_kernels_probe PRIVATE irl_learning irl_test_paths)
add_executable(agent_learning_kernels_tests cpu_kernels_test.cc)
target_link_libraries(agent_learning_kernels_tests PRIVATE irl_learning GTest::gtest_main irl_test_paths)
add_dependencies(agent_learning_kernels_tests learning_kernels_probe)
gtest_discover_tests(agent_learning_kernels_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The bin-picking Q-learner (agent/learning/bin_q_learner.h) on synthetic heightmaps.
add_executable(agent_learning_bin_tests bin_q_learner_test.cc)
target_link_libraries(agent_learning_bin_tests PRIVATE irl_learning GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_learning_bin_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
