#include "runner/cli/suite_command.h"

#include <iostream>
#include <string>

#include "runner/cli/self_exe.h"
#include "runner/exit_codes.h"
#include "runner/input/suite.h"
#include "runner/suite/suite_runner.h"

namespace irl::runner {

int CmdSuite(const std::string& file, irl::runner::SuiteRunOptions opt, const std::string& shard,
             bool list) {
  // Everything is validated before anything runs or is written.
  if (!shard.empty()) opt.shard = irl::runner::ParseShard(shard);
  const irl::runner::Suite suite = irl::runner::ReadSuite(file, opt.assets_dir);
  if (list) {
    std::cout << file << ": valid suite '" << suite.name << "', " << suite.entries.size()
              << " entries (content fnv1a64 " << suite.content_fnv1a64 << ")\n";
    for (std::size_t i = 0; i < suite.entries.size(); ++i) {
      if (opt.shard && !irl::runner::InShard(i, *opt.shard)) continue;
      const auto& e = suite.entries[i];
      std::cout << "  [" << i << "] " << e.name << "  " << e.scenario
                << (e.expect ? "  (expect replaced)" : "") << "\n";
    }
    return kExitOk;
  }
  opt.self_exe = SelfExe();
  opt.suite_arg = file;
  return irl::runner::RunSuite(suite, opt);
}


}  // namespace irl::runner
