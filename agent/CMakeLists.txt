# irl_agent: the cognitive architecture. Never MuJoCo, never sim/ beyond sim/io/.
add_library(irl_agent STATIC
  agent.cc
  motion/robot_model.cc
  motion/kinematics.cc
  motion/trajectory.cc
  motion/camera_geometry.cc
  motion/grasp_executor.cc
)
target_link_libraries(irl_agent PUBLIC irl_io Eigen3::Eigen urdfdom::urdfdom_model ${OpenCV_LIBS})
target_include_directories(irl_agent PUBLIC ${OpenCV_INCLUDE_DIRS})
