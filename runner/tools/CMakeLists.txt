# Benchmarks and tools of runner/: nothing depends on them.

# An episode's wall time over the bare physics of its ticks (scripts/bench.sh).
add_executable(irlbench_episode_ratio episode_ratio_main.cc)
target_link_libraries(irlbench_episode_ratio PRIVATE irl_runner)
target_compile_definitions(irlbench_episode_ratio PRIVATE IRL_ASSETS_DIR="${IRL_ASSETS_DIR}")
set_target_properties(irlbench_episode_ratio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
