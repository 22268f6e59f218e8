#include "tests/support/build_paths.h"

// The definitions come from tests/CMakeLists.txt (target irl_test_paths).
namespace irl::test_support {

std::string SourceDir() { return IRL_SOURCE_DIR; }
std::string AssetsDir() { return IRL_SOURCE_DIR "/assets"; }
std::string TestDataDir() { return IRL_SOURCE_DIR "/tests/data"; }
std::string IrlbenchBin() { return IRLBENCH_BIN; }
std::string KernelsProbeBin() { return KERNELS_PROBE_BIN; }

}  // namespace irl::test_support
