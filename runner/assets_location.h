// Where irlbench and its tools find the shipped assets (robot, objects, tags, learning) when
// neither --assets nor IRLBENCH_ASSETS names a folder.
#pragma once

#include <string>

namespace irl::runner {

// <folder of the running executable>/../share/irlbench/assets when that exists (an installed
// irlbench), else the assets/ of the checkout this binary was built from.
std::string DefaultAssetsDir();

}  // namespace irl::runner
