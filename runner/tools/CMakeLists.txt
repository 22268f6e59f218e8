# Benchmarks and tools (scripts/bench.sh, scripts/pretrain_encoder.sh): nothing depends on
# them. Each lands in the build folder's top level, beside irlbench.

# Episodes per second of the smoke scenario, physics and rendering apart.
add_executable(irlbench_bench bench_main.cc)
target_link_libraries(irlbench_bench PRIVATE irl_runner)

# One counterfactual grasp trial's wall time (runner/episode/grasp_trial.h).
add_executable(irlbench_trial_bench grasp_trial_bench_main.cc)
target_link_libraries(irlbench_trial_bench PRIVATE irl_runner)

# An episode's wall time over the bare physics of its ticks.
add_executable(irlbench_episode_ratio episode_ratio_main.cc)
target_link_libraries(irlbench_episode_ratio PRIVATE irl_runner)

# Encoder pretraining on procedural shapes (scripts/pretrain_encoder.sh).
add_executable(irl_pretrain_encoder pretrain_main.cc)
target_link_libraries(irl_pretrain_encoder PRIVATE irl_learning)

# The small bin-picking model shipped with the agent (scripts/train_bin_model.sh).
add_executable(irl_train_bin_model train_bin_model_main.cc)
target_link_libraries(irl_train_bin_model PRIVATE irl_runner)

# Affordance-learning timings and the pretrained-encoder ablation.
# The library's parts as footprints, shared by the two learning benches.
add_library(irl_tool_footprints STATIC library_footprints.cc)
target_link_libraries(irl_tool_footprints PUBLIC irl_learning PRIVATE nlohmann_json::nlohmann_json)

add_executable(learning_bench learning_bench_main.cc)
target_link_libraries(learning_bench PRIVATE irl_tool_footprints irl_learning irl_assets_location nlohmann_json::nlohmann_json)

# Trust methods (TrustNet, weighted ensemble, MC dropout, deep ensemble, map value) on the
# library footprints, scored like thesis table A.2.
add_executable(trust_bench trust_bench_main.cc)
target_link_libraries(trust_bench PRIVATE irl_tool_footprints irl_learning irl_reports irl_assets_location nlohmann_json::nlohmann_json)

set_target_properties(irlbench_bench irlbench_trial_bench irlbench_episode_ratio irl_pretrain_encoder irl_train_bin_model
                      learning_bench trust_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
