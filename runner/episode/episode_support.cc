#include "runner/episode/episode_support.h"

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "reports/expectation.h"
#include "sim/hash.h"
#include "sim/io/check.h"
#include "sim/state_edit.h"

namespace irl::runner {
using nlohmann::json;


double Round9(double v) { return std::round(v * 1e9) / 1e9; }

json OptionalJson(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json SpeechJson(const io::Speech& s) {
  json j = {{"time_s", Round9(s.time_s)}, {"speaker", s.speaker}, {"text", s.text},
            {"confidence", Round9(s.confidence)}};
  if (!s.act.empty()) j["act"] = s.act;
  if (!s.question.empty()) j["question"] = s.question;
  if (!s.about.empty()) j["about"] = s.about;
  return j;
}

json GraspJson(const io::Grasp& g) {
  return {{"x", Round9(g.x)}, {"y", Round9(g.y)}, {"z", Round9(g.z)}, {"theta", Round9(g.theta)}};
}

long PeakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

sim::TickRecord RecordTick(const sim::World& world, const sim::SimState& state, const io::Observation& obs,
                           bool record, std::uint64_t* wrist_chain) {
  sim::TickRecord r;
  if (record) r = sim::CaptureTick(world, state);
  r.wrist_hash = obs.wrist.valid() ? sim::Fnv1a64(obs.wrist.rgb.data(), obs.wrist.rgb.size()) : 0;
  r.scene_hash = obs.scene.valid() ? sim::Fnv1a64(obs.scene.rgb.data(), obs.scene.rgb.size()) : 0;
  *wrist_chain = sim::Fnv1a64(&r.wrist_hash, sizeof(r.wrist_hash), *wrist_chain);
  return r;
}

Verdict Judge(const Scenario& sc, const json& metrics, const sim::SimState& state, std::int64_t diverged_tick,
              double diverged_after_s) {
  Verdict v;
  v.met = CheckExpect(sc, metrics, &v.thresholds);
  v.failure = nullptr;
  if (state.diverged) {
    v.met = false;
    v.failure = {{"reason", "physics_diverged"}, {"tick", diverged_tick},
                 {"detail", DivergenceDetail(state, diverged_after_s)}};
  }
  return v;
}

json ResultHead(const Scenario& sc, const Verdict& verdict, const json& metrics) {
  json r = {
      {"schema_version", 1},
      {"kind", "episode"},
      {"scenario", {{"name", sc.name}, {"description", sc.description},
                    {"source_fnv1a64", sim::HashHex(sim::Fnv1a64(sc.source_text.data(), sc.source_text.size()))}}},
      {"seed", sc.seed},
      {"outcome", verdict.met ? "passed" : "failed"},
      {"metrics", metrics},
      {"thresholds", verdict.thresholds},
  };
  if (!verdict.failure.is_null()) r["failure"] = verdict.failure;
  return r;
}

bool CheckExpect(const Scenario& sc, const json& metrics, json* checks_json) {
  std::vector<reports::Threshold> thresholds;
  for (const Bound& b : sc.expect) thresholds.push_back({b.metric, b.min, b.max});
  bool met = true;
  *checks_json = json::array();
  for (const auto& c : reports::CheckThresholds(metrics, thresholds)) {
    met = met && c.passed;
    checks_json->push_back(reports::ToJson(c));
  }
  return met;
}

// --- Test-only fault injection (scenario "debug") ------------------------------------------
// Fires the scenario's DebugFault at the start of its tick. Only test scenarios use it.
void InjectFault(const DebugFault& fault, const sim::World& world, sim::SimState& state) {
  switch (fault.kind) {
    case DebugFault::Kind::kAbort:
      std::abort();
    case DebugFault::Kind::kSegfault:
      std::raise(SIGSEGV);
      std::abort();  // not reached: SIGSEGV's default action ends the process
    case DebugFault::Kind::kSpin: {
      volatile bool forever = true;  // busy, bounded only by the suite's episode timeout
      while (forever) {
      }
      break;
    }
    case DebugFault::Kind::kThrow:
      throw std::runtime_error("debug fault `throw` at tick " + std::to_string(state.tick));
    case DebugFault::Kind::kCheck:
      IRL_CHECK(fault.kind != DebugFault::Kind::kCheck, "debug fault `check` at tick " + std::to_string(state.tick));
      break;
    case DebugFault::Kind::kDiverge: {
      // A NaN velocity of the first object: MuJoCo's own check (mj_checkVel) fires at the
      // next step, warns mjWARN_BADQVEL and resets the state; SimState::diverged is set.
      sim::PoisonObjectVelocity(world, state, 0);
      break;
    }
  }
}

// What MuJoCo reported when the state diverged, for result.json "failure.detail".
std::string DivergenceDetail(const sim::SimState& state, double sim_time_s) {
  const mjData* d = state.data();
  std::string what;
  const std::pair<int, const char*> kinds[] = {{mjWARN_BADQPOS, "bad qpos (mjWARN_BADQPOS)"},
                                               {mjWARN_BADQVEL, "bad qvel (mjWARN_BADQVEL)"},
                                               {mjWARN_BADQACC, "bad qacc (mjWARN_BADQACC)"}};
  for (const auto& [w, name] : kinds) {
    if (d->warning[w].number > 0) what += (what.empty() ? "" : ", ") + std::string(name);
  }
  if (what.empty()) what = "a bad state";
  char t[32];
  std::snprintf(t, sizeof(t), "%.3f", sim_time_s);
  return "MuJoCo reported " + what + " during the physics steps after t = " + t +
         " s; MuJoCo reset the state and the episode was ended";
}

}  // namespace irl::runner
