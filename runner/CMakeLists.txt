# Where the binaries find assets/ by default (runner/assets_location.h). The checkout's absolute
# path is compiled into this one file only, so every other translation unit compiles the same in
# every checkout (ccache hits across clones).
add_library(irl_assets_location STATIC assets_location.cc)
target_compile_definitions(irl_assets_location PRIVATE IRL_CHECKOUT_ASSETS_DIR="${IRL_ASSETS_DIR}")

# irl_runner_input: every reader of user input (scenario, object library, interaction, protocol,
# suite, decisions CSV). The fuzzers link it alone.
add_library(irl_runner_input STATIC
  input/scenario.cc
  input/object_library.cc
  input/json_reader.cc
  input/message_text.cc
  input/metrics_csv.cc
  input/interaction_reader.cc
  input/mistake_reader.cc
  input/suite.cc
  input/protocol_reader.cc
  input/script_knowledge.cc
)
target_link_libraries(irl_runner_input PUBLIC irl_sim irl_agent irl_operators irl_reports nlohmann_json::nlohmann_json)

# irl_runner: the episode loop, its task kinds and their grading (episode/), protocols (protocols/), suites
# (suite/), compare (compare/) and the subcommands (cli/). irlbench: the CLI (cli/main.cc).
add_library(irl_runner STATIC
  episode/episode.cc
  episode/episode_loop.cc
  episode/pick_by_part_episode.cc
  episode/episode_support.cc
  episode/cell_prior.cc
  episode/interaction_episode.cc
  episode/decision_log.cc
  episode/question_oracle.cc
  episode/repair_grading.cc
  output_dir.cc
  episode/replay.cc
  episode/decision_picture.cc
  suite/child_pool.cc
  suite/suite_runner.cc
  suite/suite_result.cc
  suite/suite_output.cc
  suite/suite_merge.cc
  episode/grasp_trial.cc
  protocols/protocol.cc
  protocols/protocol_cell.cc
  protocols/cell_pictures.cc
  protocols/protocol_trust.cc
  protocols/trust_layout.cc
  protocols/trust_pictures.cc
  protocols/trust_practice.cc
  compare/compare.cc
  compare/compare_html.cc
  compare/compare_output.cc
  compare/identity.cc
  compare/tolerance_reader.cc
  cli/compare_command.cc
  cli/validate_command.cc
  cli/metrics_command.cc
  cli/protocol_command.cc
  cli/replay_command.cc
  cli/run_command.cc
  cli/self_exe.cc
  cli/suite_command.cc
  protocols/protocol_runner.cc
  protocols/protocol_files.cc
  protocols/protocol_clutter.cc
  protocols/bin_heap_run.cc
  protocols/bin_picking_cell.cc
  protocols/protocol_bin.cc
)
target_link_libraries(irl_runner PUBLIC irl_runner_input irl_assets_location irl_sim irl_agent irl_operators irl_reports CLI11::CLI11
  nlohmann_json::nlohmann_json ${OpenCV_LIBS})

add_executable(irlbench cli/main.cc)
target_link_libraries(irlbench PRIVATE irl_runner CLI11::CLI11)
# The binary lives at build/irlbench, as the README says.
set_target_properties(irlbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_subdirectory(tools)
