# Where the binaries find assets/ by default (runner/assets_location.h). The checkout's absolute
# path is compiled into this one file only, so every other translation unit compiles the same in
# every checkout (ccache hits across clones).
add_library(irl_assets_location STATIC assets_location.cc)
target_compile_definitions(irl_assets_location PRIVATE IRL_CHECKOUT_ASSETS_DIR="${IRL_ASSETS_DIR}")

# irl_runner: scenario reading, the episode loop, replay, outputs. irlbench: the CLI.
add_library(irl_runner STATIC
  scenario.cc
  object_library.cc
  json_reader.cc
  metrics_csv.cc
  episode.cc
  episode_support.cc
  interaction_reader.cc
  interaction_episode.cc
  decision_log.cc
  question_oracle.cc
  output_dir.cc
  replay.cc
  suite.cc
  child_pool.cc
  suite_runner.cc
  suite_result.cc
  grasp_trial.cc
  protocol_reader.cc
  protocol.cc
  protocol_cell.cc
  protocol_depth_noise.cc
  protocol_trust.cc
  compare/compare.cc
  compare/compare_html.cc
  compare/compare_output.cc
  compare/identity.cc
  compare/tolerance_reader.cc
  cli/compare_command.cc
  cli/validate_command.cc
  protocol_runner.cc
)
target_link_libraries(irl_runner PUBLIC irl_assets_location irl_sim irl_agent irl_operators irl_reports CLI11::CLI11
  nlohmann_json::nlohmann_json ${OpenCV_LIBS})

add_executable(irlbench main.cc)
target_link_libraries(irlbench PRIVATE irl_runner CLI11::CLI11)
# The binary lives at build/irlbench, as the README says.
set_target_properties(irlbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_subdirectory(tools)
