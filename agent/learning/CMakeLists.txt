# irl_learning: grasp-location affordance from demonstration (thesis 4.3). Torch is a PRIVATE
# dependency and only affordance_model.cc and trust_net.cc include it: the public headers are torch-free.
find_package(Torch REQUIRED)

add_library(irl_learning STATIC
  shape.cc
  cpu_kernels.cc
  example_codec.cc
  synthetic_shapes.cc
  torch_unit.cc  # = affordance_model.cc + trust_net.cc, the files that include torch
  trust_calibration.cc
  trust_method.cc
  trust_uncertainty.cc
)
target_link_libraries(irl_learning PUBLIC irl_io irl_geometry Eigen3::Eigen PRIVATE ${TORCH_LIBRARIES})
# The compile options torch asks for (the C++11 ABI flag), for the one translation unit that
# includes it. Its two files are listed for IDEs only (compiled through torch_unit.cc).
# -Wno-subobject-linkage: GCC takes the included .cc files for headers and warns that their
# classes use file-local types, which is what they are.
set(IRL_TORCH_UNIT_OPTIONS ${TORCH_CXX_FLAGS})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND IRL_TORCH_UNIT_OPTIONS -Wno-subobject-linkage)
endif()
set_source_files_properties(torch_unit.cc PROPERTIES COMPILE_OPTIONS "${IRL_TORCH_UNIT_OPTIONS}")
target_sources(irl_learning PRIVATE affordance_model.cc trust_net.cc)
set_source_files_properties(affordance_model.cc trust_net.cc PROPERTIES HEADER_FILE_ONLY ON)
