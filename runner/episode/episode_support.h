// What the episode loop (episode_loop.cc), its task kinds and the protocols share: JSON of
// speech and grasps, rounding, test-only fault injection, divergence messages, threshold
// checks and timing.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/input/scenario.h"
#include "runner/wall_clock.h"
#include "sim/io/types.h"
#include "sim/recording.h"
#include "sim/world.h"

namespace irl::runner {

using EpisodeClock = WallClock;

// Values in result.json are rounded to 1e-9 (nanometres, nanoradians): far below anything
// measured, and the text stays short. Rounding is deterministic.
double Round9(double v);
nlohmann::json OptionalJson(const std::optional<double>& v);
nlohmann::json SpeechJson(const io::Speech& s);
nlohmann::json GraspJson(const io::Grasp& g);
long PeakRssKb();

// The tick's record (the state, when recording) with the hashes of the frames rendered this
// tick (0 for none); advances the chain of wrist-frame hashes.
sim::TickRecord RecordTick(const sim::World& world, const sim::SimState& state, const io::Observation& obs,
                           bool record, std::uint64_t* wrist_chain);

// Test-only fault injection (scenario "debug"): fires at the start of its tick.
void InjectFault(const DebugFault& fault, const sim::World& world, sim::SimState& state);
// What MuJoCo reported when the state diverged, for result.json "failure.detail".
std::string DivergenceDetail(const sim::SimState& state, double sim_time_s);

// The scenario's thresholds on `metrics`: the checks as JSON and whether all passed.
bool CheckExpect(const Scenario& sc, const nlohmann::json& metrics, nlohmann::json* checks_json);

// The verdict of an episode: its thresholds, and a diverged state fails whatever they say
// (failure = {reason, tick, detail}, else null).
struct Verdict {
  bool met = false;
  nlohmann::json thresholds;
  nlohmann::json failure;
};
Verdict Judge(const Scenario& sc, const nlohmann::json& metrics, const sim::SimState& state,
              std::int64_t diverged_tick, double diverged_after_s);

// The keys every episode result starts with: schema_version, kind, scenario, seed, outcome,
// metrics, thresholds (and failure when there is one).
nlohmann::json ResultHead(const Scenario& sc, const Verdict& verdict, const nlohmann::json& metrics);

}  // namespace irl::runner
