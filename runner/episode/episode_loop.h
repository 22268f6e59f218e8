// The one episode loop of DESIGN.md §1, lock-step and single-threaded, that every task kind
// runs. Per control tick: sense (render the cameras due), the agent hears and acts, the kind's
// people and graders act on the tick, record, apply the command and step the physics. What
// differs between task kinds (the agent, the operators and their script, the grading and
// result.json's own fields) is supplied by an EpisodeKind; the loop owns the world, the
// transcript, the recording, the clock of the episode and the keys every result shares.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/episode/episode.h"
#include "runner/input/scenario.h"
#include "sim/io/types.h"
#include "sim/recording.h"
#include "sim/world.h"

namespace irl::runner {

// When the cameras are rendered: on ticks that are multiples of *_every_ticks and, with
// follow_look, only the cameras the agent said on the last tick it will look at
// (io::AgentOutput::look; every camera on the first tick and with
// RunOptions::render_unread_frames). A camera the scenario's render key leaves off never is.
struct CameraSchedule {
  int wrist_every_ticks = 1;
  int scene_every_ticks = 1;
  bool follow_look = false;
};

// One control tick as the kind sees it once the agent has acted.
struct KindTick {
  const sim::World& world;
  sim::SimState& state;
  double now_s;                          // simulated time of the tick, s
  const io::Heard& heard;                // what the agent heard this tick
  const io::AgentOutput& out;            // what the agent did
  const std::vector<io::Speech>& said;   // the agent's speech, speaker "robot", time now_s
  bool recording;                        // the episode is being recorded
  nlohmann::json& timeline;              // the tick's timeline entry (recording, on_tick)
};

// What the kind decided on the tick.
struct KindTickResult {
  io::Heard heard_next;  // what the agent hears at the next tick
  // Not empty: the episode ends on this tick, before the command is applied (the reason
  // goes to result.json "episode.end_reason").
  std::string end_reason;
  // When recording and the kind's people moved objects on the tick: the movable state before
  // they did (the recording's physics input). Empty: they only read the state.
  std::optional<sim::MovableState> before_operators;
};

// The episode as it ended.
struct LoopEnd {
  const sim::World& world;
  const sim::SimState& state;
  std::string end_reason;  // "time_limit", "physics_diverged" or the kind's
  bool ended_by_kind;      // the kind ended it (KindTickResult::end_reason)
};

class EpisodeKind {
 public:
  virtual ~EpisodeKind() = default;

  // Before anything is recorded: builds the agent and the people (they may move objects).
  virtual void Setup(const sim::World& world, sim::SimState& state) = 0;
  virtual CameraSchedule Cameras() const = 0;
  // The agent's copy of the observation, after the clean frames' hashes are recorded (e.g. a
  // sensor-noise model). Default: left as rendered.
  virtual void Degrade(io::Observation* /*obs*/) {}
  virtual io::AgentOutput TickAgent(const io::Observation& obs, const io::Heard& heard) = 0;
  // The operator the agent is talking to (the speaker of keyboard entries).
  virtual std::string CurrentOperator() const = 0;
  // After the agent acted and the transcript has the tick's speech: the kind's people act and
  // its graders judge.
  virtual KindTickResult OnTick(KindTick& tick) = 0;
  // After every control tick's physics steps (e.g. the grasp watch's contacts).
  virtual void AfterStep(const sim::World& world, const sim::SimState& state) = 0;

  // The kind's metrics; the loop adds physics_warnings, sim_time_s and ticks, and judges them.
  virtual nlohmann::json Metrics(const LoopEnd& end) = 0;
  // The kind's keys of result.json "episode".
  virtual nlohmann::json EpisodeFields() const { return nlohmann::json::object(); }
  // The kind's own result.json keys and outputs, once the loop has the shared ones.
  virtual void Finish(const LoopEnd& end, EpisodeOutput* out) = 0;
  // timing.json reports the percentiles of the agent's tick wall time.
  virtual bool TimesAgentTicks() const { return false; }
};

// Runs the scenario with the kind. Throws sim::SimError on a simulator failure it cannot
// report as an episode outcome (e.g. no GL context); what the kind's Setup throws passes through.
EpisodeOutput RunEpisodeLoop(const Scenario& sc, const RunOptions& options, EpisodeKind& kind);

}  // namespace irl::runner
