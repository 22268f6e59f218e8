cmake_minimum_required(VERSION 3.25)  # gtest_discover_tests TEST_FILTER (tests/CMakeLists.txt)
project(irlbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths under the checkout hash relative to it and the build directory is not hashed, so a
  # checkout elsewhere reuses the cache whether it is built by scripts/build.sh or a bare make.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
                                  ${CCACHE_PROGRAM})
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs aruco)
find_package(urdfdom REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# lld links the test executables (each with libtorch, OpenCV, MuJoCo and full debug info) several
# times faster than the default linker.
if(EXISTS /usr/bin/ld.lld)
  add_link_options(-fuse-ld=lld)
endif()

# scripts/test.sh --sanitize (scripts/sanitize_build.sh): the tree with AddressSanitizer and
# UndefinedBehaviorSanitizer, built with clang into build-asan/. With clang every object also
# carries libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link), and the fuzz
# targets of tests/fuzz/ are built there too, so that the sanitizer tests and the fuzzers share
# one build. Off by default; the normal build is unchanged. UB checks do not recover, so the
# first report fails the test.
option(IRL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(IRL_SANITIZE)
  set(IRL_SANITIZERS address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(IRL_SANITIZERS fuzzer-no-link,address,undefined)
    # Line tables are all a sanitizer report's stack needs (file:line); full debug info would
    # only make the sanitizer build's compiles and links slower.
    add_compile_options(-gline-tables-only)
  endif()
  add_compile_options(-fsanitize=${IRL_SANITIZERS} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # For code that must behave differently under ASan, e.g. no RLIMIT_AS limit (ASan reserves
  # terabytes of address space for its shadow memory).
  add_compile_definitions(IRL_SANITIZE=1)
endif()

# Where the shipped assets live; the CLI also accepts --assets.
set(IRL_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")

include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(sim)
add_subdirectory(agent)
add_subdirectory(operators)
add_subdirectory(reports)
add_subdirectory(runner)

enable_testing()
add_subdirectory(tests)

# cmake --install: the binary, its assets and the manual under a prefix. The binary finds
# <prefix>/share/irlbench/assets relative to itself (runner/assets_location.h).
install(TARGETS irlbench RUNTIME DESTINATION bin)
install(DIRECTORY assets/ DESTINATION share/irlbench/assets)
install(DIRECTORY docs/ DESTINATION share/doc/irlbench/docs)
install(FILES README.md DESTINATION share/doc/irlbench)
