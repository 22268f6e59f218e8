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
  trust_uncertainty.cc
)
target_link_libraries(irl_learning PUBLIC irl_io Eigen3::Eigen PRIVATE ${TORCH_LIBRARIES})
# The compile options torch asks for (the C++11 ABI flag), for the one translation unit that
# includes it. Its two files are listed for IDEs only (compiled through torch_unit.cc).
# -Wno-subobject-linkage: GCC takes the included .cc files for headers and warns that their
# classes use file-local types, which is what they are.
set_source_files_properties(torch_unit.cc PROPERTIES COMPILE_OPTIONS "${TORCH_CXX_FLAGS};-Wno-subobject-linkage")
target_sources(irl_learning PRIVATE affordance_model.cc trust_net.cc)
set_source_files_properties(affordance_model.cc trust_net.cc PROPERTIES HEADER_FILE_ONLY ON)

# Encoder pretraining on procedural shapes (scripts/pretrain_encoder.sh).
add_executable(irl_pretrain_encoder pretrain_main.cc)
target_link_libraries(irl_pretrain_encoder PRIVATE irl_learning)

# Timings and the pretrained-encoder ablation (scripts/bench.sh).
add_executable(learning_bench learning_bench_main.cc)
target_link_libraries(learning_bench PRIVATE irl_learning nlohmann_json::nlohmann_json)
target_compile_definitions(learning_bench PRIVATE IRL_ASSETS_DIR="${IRL_ASSETS_DIR}")

# Trust methods (issue 5): TrustNet, weighted ensemble, MC dropout, deep ensemble, map value on
# the library footprints, table-A.2 style (scripts/bench.sh).
add_executable(trust_bench trust_bench_main.cc)
target_link_libraries(trust_bench PRIVATE irl_learning irl_reports nlohmann_json::nlohmann_json)
target_compile_definitions(trust_bench PRIVATE IRL_ASSETS_DIR="${IRL_ASSETS_DIR}")
