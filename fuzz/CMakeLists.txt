# libFuzzer targets for irlbench's input readers (issue 7). A project of its own, so that the
# normal build (../CMakeLists.txt, build/) is untouched and stays fast; scripts/fuzz.sh
# configures it with clang into build-fuzz/:
#
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#
# It compiles only the reader sources it needs (runner/json_reader, scenario, object_library,
# suite, metrics_csv; reports/trust_metrics; sim/recording and what that file references), every
# one with coverage instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer. The
# agent-state fuzzer also compiles the agent (agent/, with OpenCV, urdfdom and libtorch).
cmake_minimum_required(VERSION 3.22)
project(irlbench_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)

get_filename_component(IRL_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

# Coverage + sanitizers everywhere; UB checks do not recover, so the first report is a crash.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)

# The readers, and sim/ files sim/recording.cc references (World, RefreshKinematics); the
# fuzzers never compile a world.
add_library(irl_fuzz_readers STATIC
  ${IRL_ROOT}/runner/json_reader.cc
  ${IRL_ROOT}/runner/scenario.cc
  ${IRL_ROOT}/runner/interaction_reader.cc
  ${IRL_ROOT}/runner/object_library.cc
  ${IRL_ROOT}/runner/suite.cc
  ${IRL_ROOT}/runner/metrics_csv.cc
  ${IRL_ROOT}/reports/trust_metrics.cc
  ${IRL_ROOT}/sim/object_model.cc
  ${IRL_ROOT}/sim/recording.cc
  ${IRL_ROOT}/sim/hash.cc
  ${IRL_ROOT}/sim/world.cc
  ${IRL_ROOT}/sim/world_builder.cc
)
target_include_directories(irl_fuzz_readers PUBLIC ${IRL_ROOT})
target_link_libraries(irl_fuzz_readers PUBLIC mujoco::mujoco Eigen3::Eigen
                      nlohmann_json::nlohmann_json)

foreach(name scenario_fuzzer object_fuzzer recording_fuzzer suite_fuzzer metrics_csv_fuzzer)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE irl_fuzz_readers)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE IRL_ASSETS_DIR="${IRL_ROOT}/assets"
                             IRL_TEST_DATA_DIR="${IRL_ROOT}/tests/data")
endforeach()

# Tolerance files of `irlbench compare` (runner/compare/tolerance_reader.cc) with the metric
# table they match names against.
add_executable(tolerance_fuzzer tolerance_fuzzer.cc ${IRL_ROOT}/runner/compare/tolerance_reader.cc
               ${IRL_ROOT}/reports/metric_definitions.cc)
target_link_libraries(tolerance_fuzzer PRIVATE irl_fuzz_readers)
target_link_options(tolerance_fuzzer PRIVATE -fsanitize=fuzzer)

# Protocol files (runner/protocol_reader.cc; issue 4): the reader alone, on the readers above.
add_executable(protocol_fuzzer protocol_fuzzer.cc ${IRL_ROOT}/runner/protocol_reader.cc)
target_link_libraries(protocol_fuzzer PRIVATE irl_fuzz_readers)
target_link_options(protocol_fuzzer PRIVATE -fsanitize=fuzzer)
target_compile_definitions(protocol_fuzzer PRIVATE IRL_ASSETS_DIR="${IRL_ROOT}/assets")

# IrlAgent::LoadState on arbitrary JSON (the `--agent-state` file): the whole agent, built
# with the same instrumentation; libtorch and OpenCV are linked as they are.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs aruco)
find_package(urdfdom REQUIRED)
find_package(Torch REQUIRED)
file(GLOB IRL_FUZZ_AGENT_SOURCES CONFIGURE_DEPENDS
  ${IRL_ROOT}/agent/*.cc ${IRL_ROOT}/agent/bt/*.cc ${IRL_ROOT}/agent/irl/*.cc ${IRL_ROOT}/agent/knowledge/*.cc
  ${IRL_ROOT}/agent/language/*.cc ${IRL_ROOT}/agent/memory/*.cc ${IRL_ROOT}/agent/motion/*.cc
  ${IRL_ROOT}/agent/perception/*.cc)
# torch_unit.cc = affordance_model.cc + trust_net.cc (one parse of torch's headers).
foreach(f shape.cc synthetic_shapes.cc cpu_kernels.cc torch_unit.cc example_codec.cc trust_calibration.cc
          trust_uncertainty.cc)
  if(EXISTS ${IRL_ROOT}/agent/learning/${f})
    list(APPEND IRL_FUZZ_AGENT_SOURCES ${IRL_ROOT}/agent/learning/${f})
  endif()
endforeach()
add_library(irl_fuzz_agent STATIC ${IRL_FUZZ_AGENT_SOURCES})
target_include_directories(irl_fuzz_agent PUBLIC ${IRL_ROOT} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(irl_fuzz_agent PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json urdfdom::urdfdom_model
                      ${OpenCV_LIBS} ${TORCH_LIBRARIES})
set_source_files_properties(${IRL_ROOT}/agent/learning/torch_unit.cc PROPERTIES COMPILE_OPTIONS "${TORCH_CXX_FLAGS}")
add_executable(agent_state_fuzzer agent_state_fuzzer.cc)
target_link_libraries(agent_state_fuzzer PRIVATE irl_fuzz_agent)
target_link_options(agent_state_fuzzer PRIVATE -fsanitize=fuzzer)
target_compile_definitions(agent_state_fuzzer PRIVATE IRL_ASSETS_DIR="${IRL_ROOT}/assets")
