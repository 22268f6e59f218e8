#include "runner/cli/validate_command.h"

#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "agent/cognition/irl_agent.h"
#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"
#include "runner/input/metrics_csv.h"
#include "runner/input/protocol_file.h"
#include "runner/input/scenario.h"
#include "runner/input/script_knowledge.h"
#include "runner/input/suite.h"
#include "sim/io/json_path.h"

namespace irl::runner {
namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// An agent with no prior beyond its body, into which the state file is loaded as
// `run --agent-state` loads it.
void ValidateAgentState(const std::string& file, const std::string& text, const std::string& assets_dir) {
  agent::cognition::IrlAgentConfig config;
  config.body.urdf_path = assets_dir + "/robot/ur10e.urdf";
  agent::cognition::IrlAgent agent(config);
  try {
    agent.LoadState(nlohmann::json::parse(text));
  } catch (const io::JsonInputError& e) {
    throw InputError(file, e.path(), e.message());
  }
}

// Validates one file and returns its one-line description.
std::string ValidateOne(const std::string& file, const std::string& assets_dir) {
  if (EndsWith(file, ".csv")) {
    const auto decisions = ReadMetricsCsv(file);
    return "valid decisions CSV (" + std::to_string(decisions.size()) + " decision(s))";
  }
  const std::string text = ReadTextFile(file);
  const Json root = ParseJsonText(text, file);
  if (root.is_object() && root.contains("kind") && root["kind"] == "protocol") {
    const Protocol p = ReadProtocol(file, assets_dir);
    return "valid protocol '" + p.name + "'";
  }
  if (root.is_object() && root.contains("format") && root["format"] == "irlbench-agent-state") {
    ValidateAgentState(file, text, assets_dir);
    return "valid agent state";
  }
  if (root.is_object() && root.contains("format") && root["format"] == "irlbench-script-knowledge") {
    const ScriptKnowledge k = ParseScriptKnowledge(text, file);
    return "valid taught knowledge (" + std::to_string(k.humans.size()) + " person(s), " +
           std::to_string(k.task_steps.size()) + " task(s), " + std::to_string(k.objects.size()) + " object(s))";
  }
  if (root.is_object() && root.contains("entries")) {
    const Suite s = ReadSuite(file, assets_dir);
    return "valid suite '" + s.name + "' (" + std::to_string(s.entries.size()) + " entries, their scenarios read)";
  }
  const Scenario sc = ReadScenario(file, assets_dir);
  return "valid scenario '" + sc.name + "' (" + std::to_string(sc.world.objects.size()) + " object(s), seed " +
         std::to_string(sc.seed) + ")";
}

}  // namespace

int RunValidateCommand(const std::vector<std::string>& files, const std::string& assets_dir) {
  bool all_valid = true;
  for (const std::string& file : files) {
    try {
      const std::string description = ValidateOne(file, assets_dir);
      std::cout << file << ": " << description << "\n";
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      all_valid = false;
    }
  }
  return all_valid ? 0 : 2;
}

}  // namespace irl::runner
