# irl_io: the agent/simulator contract (header-only).
add_library(irl_io INTERFACE)
target_include_directories(irl_io INTERFACE ${CMAKE_SOURCE_DIR})

# irl_sim: world assembly, physics, off-screen RGB-D rendering, ground truth, state edits, the
# grasp watch, recording.
add_library(irl_sim STATIC
  object_model.cc
  world_builder.cc
  world.cc
  renderer.cc
  ground_truth.cc
  recording.cc
  physics_replay.cc
  hash.cc
  state_edit.cc
  grasp_watch.cc
  sensor_noise.cc
  heap.cc
)
target_link_libraries(irl_sim PUBLIC irl_io mujoco::mujoco Eigen3::Eigen PRIVATE PkgConfig::OSMESA)
# The per-pixel flip and depth conversion are the renderer's only work beyond MuJoCo's own.
# -fno-trapping-math lets the depth loop vectorise (IEEE division is exact either way).
set_source_files_properties(renderer.cc PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math")

# Writes assets/tags/aruco_4x4_50_<id>.png (scripts/make_tags.sh). A tool, not part of irl_sim:
# the simulator itself only loads the committed PNGs.
add_executable(irl_make_aruco_tags tools/make_aruco_tags.cc)
target_link_libraries(irl_make_aruco_tags PRIVATE ${OpenCV_LIBS})
target_include_directories(irl_make_aruco_tags PRIVATE ${OpenCV_INCLUDE_DIRS})
