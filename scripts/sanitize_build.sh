# Sourced by scripts/test.sh --sanitize and scripts/fuzz.sh: the one sanitizer build they share,
# clang with AddressSanitizer + UndefinedBehaviorSanitizer + libFuzzer's coverage
# instrumentation, in build-asan/ (CMakeLists.txt, IRL_SANITIZE).
#
#   irl_asan_build TARGET...   configures build-asan/ if needed, then builds the targets
irl_asan_build() {
  # A build-asan/ configured with another compiler (an older gcc sanitizer build) is replaced:
  # CMake cannot change the compiler of a configured folder.
  if [ -f build-asan/CMakeCache.txt ] && ! grep -q '^CMAKE_CXX_COMPILER:.*clang++' build-asan/CMakeCache.txt; then
    rm -rf build-asan
  fi
  if [ ! -f build-asan/CMakeCache.txt ]; then
    cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DIRL_SANITIZE=ON
  fi
  cmake --build build-asan -j"$(nproc)" --target "$@"
}
