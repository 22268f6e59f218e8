#include "runner/assets_location.h"

#include <filesystem>
#include <system_error>

// IRL_CHECKOUT_ASSETS_DIR comes from runner/CMakeLists.txt for this file alone: the one
// translation unit whose compile command names the checkout's absolute path.
namespace irl::runner {

std::string DefaultAssetsDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "irlbench" / "assets";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return IRL_CHECKOUT_ASSETS_DIR;
}

}  // namespace irl::runner
