// The path of the running executable, which starts itself as child processes (suite
// episodes, protocol cells).
#pragma once

#include <string>

namespace irl::runner {

std::string SelfExe();

}  // namespace irl::runner
