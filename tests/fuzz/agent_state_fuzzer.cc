// libFuzzer target: IrlAgent::LoadState on arbitrary bytes parsed as JSON (the file of
// `irlbench run --agent-state`). A JSON syntax error or an io::JsonInputError (a key path and a
// printable message as fields) is the expected outcome for bad input, and a rejected state
// leaves the agent unchanged. A state that loads must be usable: its skills expand
// (SkillTrees), a person's branch can be added to pickup, and it saves and loads back
// identically. Any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "agent/cognition/irl_agent.h"
#include "agent/cognition/skill_library.h"
#include "sim/io/json_path.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/support/build_paths.h"

namespace {

irl::agent::cognition::IrlAgentConfig Config() {
  irl::agent::cognition::IrlAgentConfig c;
  c.body.urdf_path = std::string(irl::test_support::AssetsDir()) + "/robot/ur10e.urdf";
  irl::agent::knowledge::Human alice;
  alice.tag_id = 1;
  alice.name = "Alice";
  alice.dominant_hand = "right";
  c.known_humans = {alice};
  return c;
}

// One agent for the whole run (building one reads the URDF and solves the observation IK);
// LoadState replaces its memories, and a rejected state must leave them as they were.
irl::agent::cognition::IrlAgent& Agent() {
  static irl::agent::cognition::IrlAgent* agent = new irl::agent::cognition::IrlAgent(Config());
  return *agent;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const nlohmann::json state = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (state.is_discarded()) return 0;  // the runner reports JSON syntax errors itself
  irl::agent::cognition::IrlAgent& agent = Agent();
  const nlohmann::json before = agent.SaveState();
  try {
    agent.LoadState(state);
  } catch (const irl::io::JsonInputError& e) {
    irl::fuzz::CheckMessage(e.what());
    const std::string what = e.what();
    if (e.message().empty()) irl::fuzz::Bug("no message in: " + what);
    if (agent.SaveState() != before) irl::fuzz::Bug("a rejected state changed the agent: " + what);
    return 0;
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
  try {
    (void)agent.SkillTrees();
    (void)agent.KnowledgeReport();
    nlohmann::json pickup = agent.procedural().Find("pickup")->tree;
    irl::agent::cognition::AddHumanBranch(&pickup, "human_49");
    const nlohmann::json saved = agent.SaveState();
    irl::agent::cognition::IrlAgent again(Config());
    again.LoadState(saved);
    if (again.SaveState() != saved) irl::fuzz::Bug("SaveState -> LoadState -> SaveState differs");
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("an accepted state is not usable: ") + e.what());
  }
  // Back to the fresh agent, so that inputs do not depend on one another.
  try {
    agent.LoadState(before);
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("the agent's own saved state does not load: ") + e.what());
  }
  return 0;
}
