// `irlbench suite FILE --out DIR`: the suite's episodes in child processes (or --list them).
#pragma once

#include <string>

#include "runner/suite/suite_runner.h"

namespace irl::runner {

int CmdSuite(const std::string& file, irl::runner::SuiteRunOptions opt, const std::string& shard, bool list);

}  // namespace irl::runner
