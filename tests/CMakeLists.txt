# GoogleTest is included here only: the subfolders use the gtest_discover_tests defined below
# (an include(GoogleTest) in a subfolder would bring back the module's own).
find_package(GTest REQUIRED)
include(GoogleTest)

# The longest tests carry a COST (their wall time in s on this project's 2-core machine) where
# they are defined: a fresh clone has no CTest cost data from an earlier run, and ctest -j would
# otherwise start them in definition order (the browser test last) and end with one core idle.
#
# How GoogleTest executables become CTest tests. Every process start loads libtorch, OpenCV and
# MuJoCo (about 0.8 s of CPU on this project's machine, libtorch's operator registration
# mostly), so one CTest test per GoogleTest case cost more in start-ups than most cases take.
# - Executables of many small in-process cases run as ONE CTest test named after the
#   executable (its output names the failing case; gtest's skip messages are reported by
#   scripts/ctest_report.py).
# - Executables whose cases are long or start processes of their own (listed here) keep one
#   CTest test per case, so that ctest -j spreads them over the cores. They are asked for their
#   cases when ctest runs (PRE_TEST), with a 60 s listing limit: a loaded machine must not fail
#   the build because a binary was slow to start.
set(IRL_GTEST_PER_CASE runner_cli_tests runner_suite_tests runner_bad_input_tests runner_compare_tests
    runner_scale_out_tests runner_protocol_tests agent_learning_trust_tests)
# Suites of those executables whose cases share one expensive set-up (SetUpTestSuite: a smoke
# episode, trained networks) run as one CTest test each, "<executable>.<Suite>", so that the
# set-up runs once and not once per case. Entries are executable:Suite:COST.
set(IRL_GTEST_SHARED_SUITES runner_cli_tests:SmokeRun:50 runner_bad_input_tests:BadRecording:15
    agent_learning_trust_tests:TrainedMethods:45 agent_learning_trust_tests:CalibrationSetTest:10)
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
function(gtest_discover_tests target)
  cmake_parse_arguments(arg "" "TEST_PREFIX;DISCOVERY_TIMEOUT" "PROPERTIES" ${ARGN})
  if(target IN_LIST IRL_GTEST_PER_CASE)
    set(shared "")
    foreach(entry ${IRL_GTEST_SHARED_SUITES})
      string(REPLACE ":" ";" pair "${entry}")
      list(GET pair 0 exe)
      list(GET pair 1 suite)
      list(GET pair 2 cost)
      if(exe STREQUAL target)
        list(APPEND shared ${suite})
        add_test(NAME ${target}.${suite} COMMAND ${target} --gtest_filter=${suite}.*)
        if(arg_PROPERTIES)
          set_tests_properties(${target}.${suite} PROPERTIES ${arg_PROPERTIES})
        endif()
        set_tests_properties(${target}.${suite} PROPERTIES COST ${cost})
      endif()
    endforeach()
    if(shared)
      list(TRANSFORM shared APPEND ".*")
      list(JOIN shared ":" excluded)
      _gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${excluded}" ${ARGN})
    else()
      _gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 ${ARGN})
    endif()
    return()
  endif()
  add_test(NAME ${target} COMMAND ${target})
  if(arg_PROPERTIES)
    set_tests_properties(${target} PROPERTIES ${arg_PROPERTIES})
  endif()
  # The TIMEOUT given is per case; the whole executable gets at least 10 min.
  get_test_property(${target} TIMEOUT timeout)
  if(NOT timeout OR timeout LESS 600)
    set_tests_properties(${target} PROPERTIES TIMEOUT 600)
  endif()
endfunction()

# The checkout's and the build's absolute paths, in one small translation unit
# (tests/support/build_paths.h): the other test sources then compile the same in every
# checkout, and a fresh clone hits the ccache an earlier build filled.
add_library(irl_test_paths STATIC support/build_paths.cc)
target_compile_definitions(irl_test_paths PRIVATE
  IRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  IRLBENCH_BIN="$<TARGET_FILE:irlbench>"
  KERNELS_PROBE_BIN="$<TARGET_FILE:learning_kernels_probe>")
# One dialogue scenario run end to end (tests/support/run_dialogue.h), for the scenario tests.
add_library(irl_test_dialogue STATIC support/run_dialogue.cc)
target_link_libraries(irl_test_dialogue PUBLIC irl_runner irl_test_paths)

add_subdirectory(agent)
add_subdirectory(runner)
add_subdirectory(sim)
add_subdirectory(operators)
add_subdirectory(reports)

# cmake --install into a temporary prefix, and the installed binary runs the smoke scenario.
add_test(NAME install_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(install_smoke PROPERTIES TIMEOUT 300)

# The libFuzzer targets: in the clang sanitizer build only (see ../CMakeLists.txt).
if(IRL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_subdirectory(fuzz)
endif()
