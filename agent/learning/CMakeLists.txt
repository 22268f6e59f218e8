# irl_learning: grasp-location affordance from demonstration (thesis 4.3). Torch is a PRIVATE
# dependency and only affordance_model.cc and trust_net.cc include it: the public headers are torch-free.
find_package(Torch REQUIRED)

add_library(irl_learning STATIC
  shape.cc
  example_codec.cc
  synthetic_shapes.cc
  affordance_model.cc
  trust_net.cc
  trust_calibration.cc
  trust_uncertainty.cc
)
target_link_libraries(irl_learning PUBLIC irl_io Eigen3::Eigen PRIVATE ${TORCH_LIBRARIES})
# The compile options torch asks for (the C++11 ABI flag), for the one file that includes it.
set_source_files_properties(affordance_model.cc trust_net.cc PROPERTIES COMPILE_OPTIONS "${TORCH_CXX_FLAGS}")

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
