// A scenario file, read and validated (see README "Scenario format").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agent/cognition/trust_gate.h"
#include "operators/interaction_spec.h"
#include "sim/world_spec.h"

namespace irl::runner {

inline constexpr int kScenarioSchemaVersion = 1;
inline constexpr std::size_t kMaxScenarioObjects = 20;

// The metrics "expect" may bound (DESIGN.md §6 headline keys plus run totals), in this order.
const std::vector<std::string>& ExpectMetricNames();

// One threshold of "expect": the metric (a key of result.json "metrics") must satisfy every
// bound given. Booleans count as 0 / 1.
struct Bound {
  std::string metric;
  std::optional<double> min;
  std::optional<double> max;
};

// The smoke task: pick an object by a named part. The grasp of that part is given to the
// agent by the scenario: a stand-in, named as such, for the learned affordance.
struct PickTask {
  std::string object_id;               // an id of world.objects
  std::string part;                    // the part to grasp (gives the grasp stand-in)
  std::vector<std::string> authorised; // parts where finger contact is allowed (default: {part})
  std::vector<std::string> prohibited; // parts no finger may touch (default: all other parts)
  double instruct_at_s = 1.0;          // when the instruction is given, simulated s
};

// Test-only fault injection (scenario key "debug"): makes the episode fail in a
// chosen way at a chosen control tick, to test the suite's crash, hang and divergence
// handling. Never use it in a real scenario.
struct DebugFault {
  enum class Kind { kAbort, kSegfault, kSpin, kDiverge, kThrow, kCheck };  // kCheck: a failed IRL_CHECK
  Kind kind = Kind::kAbort;
  std::int64_t at_tick = 0;  // the control tick (0-based) at whose start the fault fires
};

// The names of DebugFault::Kind in the scenario file, in enum order.
const std::vector<std::string>& DebugFaultNames();

struct Scenario {
  std::string file;         // the path it was read from
  std::string source_text;  // the file's bytes
  int schema_version = kScenarioSchemaVersion;
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  sim::WorldSpec world;     // world.seed == seed
  // A heap in the bin cell ("world": {"heap": {"parts": [...], "seed": N}}): parts dropped from
  // sim::HeapDrop's seeded poses (ids "<model>_<i>") after world.objects, and settled before
  // the episode starts (runner/episode/episode_loop.h).
  struct Heap {
    std::vector<sim::ObjectModel> models;
    std::uint64_t seed = 0;
  };
  std::optional<Heap> heap;
  std::string task_type = "pick_by_part";  // or "interaction"
  PickTask task;                           // pick_by_part
  std::optional<operators::InteractionSpec> interaction;  // interaction: people and script
  // Interaction: how the agent decides between acting and asking on grasps ("agent": {"trust":
  // ...}; default: no trust method), and how the testbench reports those decisions.
  agent::cognition::TrustConfig agent_trust;
  struct TrustReport {
    bool counterfactual = true;  // label every decision by executing its grasp on a copy of the state
    int block = 5;               // decisions per block of the active-learning table
    double beta = 0.15;          // FPR budget of TPR@beta / GS-beta
    int bins = 10;               // calibration bins
  } trust_report;
  // Interaction scenarios: the wrist camera renders every k-th control tick (50 / k frames
  // per s), the scene camera every scene_every_ticks-th (a fixed camera can run slower).
  int render_every_ticks = 1;
  int scene_every_ticks = 1;
  double max_sim_time_s = 30.0;
  std::vector<Bound> expect;
  std::optional<DebugFault> debug;  // test-only (see DebugFault)
};

class JsonReader;

// Reads an "expect" object (metric -> bound) at r; throws InputError with the key path.
// Used for a scenario's expect and for a suite entry's overriding expect.
std::vector<Bound> ReadExpect(const JsonReader& r);

// Reads and validates a scenario; object models are resolved from assets_dir/objects.
// Throws InputError naming the file, the key path and what was expected.
Scenario ReadScenario(const std::string& path, const std::string& assets_dir);

// The same from text already in memory (file is used in messages only).
Scenario ParseScenario(const std::string& text, const std::string& file,
                       const std::string& assets_dir);

}  // namespace irl::runner
