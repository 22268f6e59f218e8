# irl_learning: grasp-location affordance from demonstration (thesis 4.3) and the bin-picking
# Q-learner (thesis 4.2, bin_q_learner.h). Torch is a PRIVATE
# dependency and only the files of torch_unit.cc and bin_q_learner.cc include it (with the internal headers
# affordance_network.h and minibatch_training.h): the public headers are torch-free.
find_package(Torch REQUIRED)

add_library(irl_learning STATIC
  shape.cc
  grasp_pipeline.cc
  grasp_rule.cc
  contact_check.cc
  gripper_frame.cc
  gripper_grasp.cc
  shape_axis.cc
  cpu_kernels.cc
  example_codec.cc
  minibatch_loop.cc
  synthetic_shapes.cc
  torch_unit.cc  # = the files that include torch, listed below
  trust_calibration.cc
  trust_method.cc
  trust_uncertainty.cc
  part_region.cc
  preference_agreement.cc
  platt_scaling.cc
  bin_rotation.cc
  bin_q_learner.cc  # the bin-picking Q-learner: its own torch translation unit
)
target_link_libraries(irl_learning PUBLIC irl_io irl_geometry Eigen3::Eigen PRIVATE ${TORCH_LIBRARIES})
# The compile options torch asks for (the C++11 ABI flag), for the one translation unit that
# includes it. Its files are listed for IDEs only (compiled through torch_unit.cc).
# -Wno-subobject-linkage: GCC takes the included .cc files for headers and warns that their
# classes use file-local types, which is what they are.
set(IRL_TORCH_UNIT_OPTIONS ${TORCH_CXX_FLAGS})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND IRL_TORCH_UNIT_OPTIONS -Wno-subobject-linkage)
endif()
set_source_files_properties(torch_unit.cc bin_q_learner.cc PROPERTIES COMPILE_OPTIONS "${IRL_TORCH_UNIT_OPTIONS}")
set(IRL_TORCH_UNIT_FILES affordance_network.cc affordance_model.cc encoder_pretraining.cc trust_net.cc)
target_sources(irl_learning PRIVATE ${IRL_TORCH_UNIT_FILES})
set_source_files_properties(${IRL_TORCH_UNIT_FILES} PROPERTIES HEADER_FILE_ONLY ON)
