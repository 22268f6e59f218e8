find_package(GTest REQUIRED)
include(GoogleTest)

# GoogleTest executables are asked for their tests when ctest runs, not right after each link, with
# a 60 s limit instead of 5 s: a build on a loaded 2-core machine must not fail because a test
# binary (which loads libtorch, OpenCV and MuJoCo) was slow to start.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
function(gtest_discover_tests target)
  _gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 ${ARGN})
endfunction()

add_subdirectory(agent)
add_subdirectory(runner)
add_subdirectory(sim)
add_subdirectory(reports)
