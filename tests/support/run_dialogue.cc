#include "tests/support/run_dialogue.h"

#include "runner/input/scenario.h"
#include "tests/support/build_paths.h"

namespace irl::test_support {

runner::EpisodeOutput RunDialogue(const std::string& file, const nlohmann::json& state,
                                  const std::optional<runner::ScriptKnowledge>& taught) {
  const runner::Scenario sc = runner::ReadScenario(SourceDir() + "/scenarios/dialogue/" + file, AssetsDir());
  runner::RunOptions opt;
  opt.assets_dir = AssetsDir();
  opt.record = false;
  opt.agent_state = state;
  if (!state.is_null()) opt.agent_state_file = "agent_state.json";
  opt.taught = taught;
  return runner::RunEpisode(sc, opt);
}

}  // namespace irl::test_support
