// Where the tests find the checkout's files and the built binaries: absolute paths of this
// checkout and build directory. They are compiled into build_paths.cc alone, so that every
// other test translation unit has the same compile command in every checkout and a fresh
// clone (CI) reuses the objects an earlier build left in ccache.
#pragma once

#include <string>

namespace irl::test_support {

std::string SourceDir();        // the checkout's root
std::string AssetsDir();        // <checkout>/assets
std::string TestDataDir();      // <checkout>/tests/data
std::string IrlbenchBin();      // the built irlbench binary
std::string KernelsProbeBin();  // the built learning_kernels_probe (tests/agent/learning/)

}  // namespace irl::test_support
