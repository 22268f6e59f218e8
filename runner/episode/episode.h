// One episode of a scenario: its options and outputs, and the entry point that runs the
// scenario's task kind in the episode loop of DESIGN.md §1 (episode_loop.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "runner/input/scenario.h"
#include "runner/input/script_knowledge.h"

namespace irl::runner {

struct RunOptions {
  std::string assets_dir;  // for the agent's URDF
  bool record = true;      // build the recording
  // Render every scheduled camera frame, whether or not the agent said it will look at it
  // (io::AgentOutput::look). Off by default; benchmarks turn it on to measure what the
  // agent's look saves. The agent behaves the same; only the frames rendered (and so the
  // recording's frame hashes and result.json's wrist_hash_chain) differ.
  bool render_unread_frames = false;
  // Optional: called at the start of every control tick with timeline "" and again, when
  // the tick's timeline entry is not empty, with that entry (JSON text). The suite's child
  // processes use it to report how far an episode got before a crash or a hang.
  std::function<void(std::int64_t tick, const std::string& timeline)> on_tick;
  // Interaction scenarios: the agent state to start from (`--agent-state`, already parsed;
  // null = the scenario's prior knowledge only), and its file name for messages.
  nlohmann::json agent_state = nullptr;
  std::string agent_state_file;
  // With agent_state: what the script of the episode that saved it taught (the testbench's
  // ground truth, its X.taught.json), for the question oracle. Required with agent_state.
  std::optional<ScriptKnowledge> taught;
};

struct EpisodeOutput {
  nlohmann::json result;   // result.json (deterministic)
  nlohmann::json timing;   // timing.json (wall clock)
  std::string recording;   // episode.rec bytes (empty if !record)
  nlohmann::json agent_state = nullptr;  // interaction scenarios: the agent's memories at the end
  // Interaction scenarios: what the robot knows at the end according to the script (the
  // oracle's initial knowledge and all the script taught), for agent_state.taught.json.
  std::optional<ScriptKnowledge> taught;
  bool thresholds_met = false;
  // Interaction scenarios: a picture of each act-or-ask decision for the replay page
  // (runner/episode/decision_picture.h), [{"tick", "index", "caption", "src"}]; never in result.json.
  nlohmann::json decision_pictures = nlohmann::json::array();
};

// Runs the scenario. Throws sim::SimError on a simulator failure it cannot report as an
// episode outcome (e.g. no GL context).
// Interaction scenarios run RunInteractionEpisode (interaction_episode.h), the others
// RunPickByPartEpisode (pick_by_part_episode.h).
// Throws InputError if options.agent_state is malformed.
EpisodeOutput RunEpisode(const Scenario& scenario, const RunOptions& options);

}  // namespace irl::runner
