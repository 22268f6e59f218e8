# Agent tests (GoogleTest). The URDF comes from the repository's assets/ (tests/support/build_paths.h).

# Robot model, kinematics and camera geometry (agent/geometry): irl_geometry alone.
add_executable(agent_geometry_tests
  geometry/kinematics_test.cc
  geometry/camera_geometry_test.cc
)
target_link_libraries(agent_geometry_tests PRIVATE irl_geometry GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_geometry_tests DISCOVERY_TIMEOUT 60)

add_executable(agent_motion_tests
  motion/trajectory_test.cc
  motion/grasp_executor_test.cc
  motion/put_back_executor_test.cc
  agent_test.cc
)
target_link_libraries(agent_motion_tests PRIVATE irl_agent GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_motion_tests DISCOVERY_TIMEOUT 60)

# Motion on the simulated arm (the push primitive in the bin cell, stopping a move): links the
# simulator to make the plant.
add_executable(agent_motion_bin_tests motion/push_executor_test.cc motion/motor_stop_test.cc)
target_link_libraries(agent_motion_bin_tests PRIVATE irl_agent irl_sim irl_runner_input GTest::gtest_main irl_test_paths)
add_test(NAME agent_motion_bin_tests COMMAND agent_motion_bin_tests --gtest_filter=-PushFull.*)
# Every push direction (8 pushes, a few seconds): the full tier.
add_test(NAME agent_motion_bin_tests_every_direction COMMAND agent_motion_bin_tests --gtest_filter=PushFull.*)
set_tests_properties(agent_motion_bin_tests_every_direction PROPERTIES TIMEOUT 600 LABELS "full")

add_executable(agent_firewall_tests firewall_test.cc)
target_link_libraries(agent_firewall_tests PRIVATE GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_firewall_tests)

add_executable(agent_bt_tests
  bt/sequence_test.cc
  bt/fallback_test.cc
  bt/parallel_test.cc
  bt/decorators_test.cc
  bt/leaves_test.cc
  bt/tree_test.cc
  bt/serialization_test.cc
)
target_link_libraries(agent_bt_tests PRIVATE irl_agent GTest::gtest_main)
gtest_discover_tests(agent_bt_tests)

add_executable(agent_language_memory_tests
  language/utterance_parser_test.cc
  language/hearing_merge_test.cc
  memory/memory_test.cc
)
target_link_libraries(agent_language_memory_tests PRIVATE irl_agent GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_language_memory_tests)

# Perception on rendered frames: the test links the simulator to make its input.
add_executable(agent_perception_tests
  perception/proto_object_test.cc
  perception/tag_detector_test.cc
  perception/fingertip_detector_test.cc
  perception/hand_detector_test.cc
  perception/heightmap_test.cc
  perception/heap_measures_test.cc
)
target_link_libraries(agent_perception_tests PRIVATE irl_agent irl_sim irl_runner_input GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_perception_tests DISCOVERY_TIMEOUT 60)
# Ontology and memories (agent/knowledge, agent/memory): ids, grounding, goals, people, and the
# strict JSON reading of the agent state (each error with its JSON pointer).
add_executable(agent_knowledge_memory_tests
  knowledge/goal_test.cc
  knowledge/object_appearance_test.cc
  memory/semantic_memory_test.cc
  memory/procedural_memory_test.cc
  memory/perceptual_memory_test.cc
)
target_link_libraries(agent_knowledge_memory_tests PRIVATE irl_agent GTest::gtest_main)
gtest_discover_tests(agent_knowledge_memory_tests)

# The IRL process (agent/cognition): skill templates and request trees against a fake SkillContext,
# explanations, IrlAgent::SaveState / LoadState (with the fuzzer's regression inputs).
add_executable(agent_cognition_tests
  cognition/skill_leaves_test.cc
  cognition/skill_library_test.cc
  cognition/trust_gate_test.cc
  cognition/explainer_test.cc
  cognition/agent_state_test.cc
  cognition/bin_state_test.cc
  cognition/speech_repair_test.cc
)
target_link_libraries(agent_cognition_tests PRIVATE irl_agent GTest::gtest_main irl_test_paths)
gtest_discover_tests(agent_cognition_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(learning)
