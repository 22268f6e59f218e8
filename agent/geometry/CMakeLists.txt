# irl_geometry: what the robot knows of its own body and camera: the URDF model, forward and
# inverse kinematics, pinhole camera geometry. Linked by the motion rooms and by irl_learning.
add_library(irl_geometry STATIC
  robot_model.cc
  kinematics.cc
  camera_geometry.cc
)
target_link_libraries(irl_geometry PUBLIC irl_io Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
