# irl_agent: the cognitive architecture. Never MuJoCo, never sim/ beyond sim/io/.
add_library(irl_agent STATIC
  agent.cc
  motion/robot_model.cc
  motion/kinematics.cc
  motion/trajectory.cc
  motion/camera_geometry.cc
  motion/grasp_executor.cc
  motion/motor_controller.cc
  bt/node.cc
  bt/control_node.cc
  bt/sequence.cc
  bt/fallback.cc
  bt/parallel.cc
  bt/decorators.cc
  bt/leaves.cc
  bt/tree.cc
  bt/node_registry.cc
  bt/serialization.cc
  language/lexicon.cc
  language/utterance_parser.cc
  memory/working_memory.cc
  memory/episodic_memory.cc
  memory/json_check.cc
  memory/semantic_memory.cc
  memory/procedural_memory.cc
  memory/perceptual_memory.cc
  knowledge/goal.cc
  knowledge/object_appearance.cc
  irl/impasse.cc
  irl/skill_library.cc
  irl/trust_gate.cc
  irl/explainer.cc
  irl/perception_io.cc
  irl/irl_agent.cc
  perception/proto_object_detector.cc
  perception/proto_object_tracker.cc
  perception/tag_detector.cc
  perception/fingertip_detector.cc
  perception/hand_detector.cc
)
target_link_libraries(irl_agent PUBLIC irl_io irl_learning Eigen3::Eigen urdfdom::urdfdom_model ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json)
target_include_directories(irl_agent PUBLIC ${OpenCV_INCLUDE_DIRS})
add_subdirectory(learning)
