// `irlbench validate FILE...`: checks input files without running anything. The kind of each
// file is detected from it: a `.csv` is a decisions CSV of `irlbench metrics`; a JSON object
// with "kind": "protocol" is a protocol, with "format": "irlbench-agent-state" an agent state
// (`run --agent-state`), with "format": "irlbench-script-knowledge" what a script taught (its
// companion `*.taught.json`), with "entries" a suite (its scenarios are read too), anything else a
// scenario. Exit 0 when every file is valid; 2 when one is not (each bad file is named with
// its key on stderr); nothing is written.
#pragma once

#include <string>
#include <vector>

namespace irl::runner {

// Prints one line per valid file ("FILE: valid KIND ...") and "error: FILE: KEY: ..." per bad
// one. Returns the exit code.
int RunValidateCommand(const std::vector<std::string>& files, const std::string& assets_dir);

}  // namespace irl::runner
