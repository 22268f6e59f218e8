#include "runner/episode/episode_loop.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "runner/episode/episode_support.h"
#include "sim/ground_truth.h"
#include "sim/hash.h"
#include "sim/heap.h"
#include "sim/renderer.h"

namespace irl::runner {
namespace {
using nlohmann::json;
using Clock = EpisodeClock;

// timing.json of an episode: wall-clock figures, never part of result.json.
struct WallTimes {
  Clock::time_point start = Clock::now();
  Clock::duration physics{}, render{}, agent{}, record{};
  std::vector<double> agent_tick_s;  // wall time of every agent tick, s
};

json TimingJson(const WallTimes& w, const sim::SimState& state, bool agent_ticks) {
  const double wall = Seconds(Clock::now() - w.start);
  const double sim_time = state.data()->time;
  json timing = {{"wall_s", wall},
                 {"physics_s", Seconds(w.physics)},
                 {"render_s", Seconds(w.render)},
                 {"agent_s", Seconds(w.agent)},
                 {"record_s", Seconds(w.record)},
                 {"ticks", state.tick},
                 {"sim_time_s", sim_time},
                 {"real_time_factor", wall > 0 ? sim_time / wall : 0.0},
                 {"peak_rss_kb", PeakRssKb()}};
  if (agent_ticks) {
    std::vector<double> sorted = w.agent_tick_s;
    std::sort(sorted.begin(), sorted.end());
    const auto pct = [&](double q) {
      return sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * sorted.size()))];
    };
    timing["agent_tick_p50_s"] = pct(0.5);
    timing["agent_tick_p99_s"] = pct(0.99);
    timing["agent_tick_max_s"] = sorted.empty() ? 0.0 : sorted.back();
  }
  return timing;
}

}  // namespace

EpisodeOutput RunEpisodeLoop(const Scenario& sc, const RunOptions& options, EpisodeKind& kind) {
  WallTimes wall;

  // A heap (bin cell): its parts dropped after the scenario's objects, settled, and the clock
  // restarted, so that the episode starts on the settled heap.
  sim::WorldSpec spec = sc.world;
  if (sc.heap) {
    const std::vector<sim::ObjectInstance> heap = sim::HeapDrop(sc.heap->models, sc.heap->seed);
    spec.objects.insert(spec.objects.end(), heap.begin(), heap.end());
  }
  auto world = sim::World::Create(spec);
  sim::SimState state(*world);
  if (sc.heap) {
    sim::SettleObjects(*world, state);
    sim::RestartClock(state);
  }
  std::unique_ptr<sim::Renderer> renderer;
  if (sc.world.render.wrist || sc.world.render.scene) renderer = std::make_unique<sim::Renderer>(*world);
  kind.Setup(*world, state);
  const CameraSchedule cameras = kind.Cameras();
  const bool agent_ticks = kind.TimesAgentTicks();

  std::unique_ptr<sim::RecordingWriter> rec;
  const double dt_tick = world->model()->opt.timestep * sc.world.physics_steps_per_tick;
  json meta = {{"scenario", sc.name}, {"seed", sc.seed}, {"control_period_s", dt_tick}};
  if (options.record) rec = std::make_unique<sim::RecordingWriter>(*world, sc.source_text, meta.dump());

  json transcript = json::array();
  io::Heard pending;  // what the agent hears at the next tick
  std::string last_phase;
  std::string end_reason = "time_limit";
  bool ended_by_kind = false;
  std::uint64_t wrist_chain = sim::kFnvOffset;
  io::RgbdFrame wrist_frame, scene_frame;
  io::Look look;  // the cameras the agent will read this tick (every camera on the first)
  const auto max_ticks = static_cast<std::int64_t>(std::ceil(sc.max_sim_time_s / dt_tick - 1e-9));
  double diverged_after_s = 0.0;   // sim time before the steps that diverged
  std::int64_t diverged_tick = 0;  // the control tick whose steps diverged

  while (state.tick < max_ticks) {
    if (options.on_tick) options.on_tick(state.tick, "");
    if (sc.debug && sc.debug->at_tick == state.tick) InjectFault(*sc.debug, *world, state);
    const double now = state.data()->time;
    // 1. Sense: the cameras due this tick (CameraSchedule).
    auto t0 = Clock::now();
    sim::RefreshKinematics(*world, state);
    io::Observation obs;
    obs.time_s = now;
    obs.tick = state.tick;
    obs.joints = sim::ReadJoints(*world, state);
    if (sc.world.render.wrist && (!cameras.follow_look || look.wrist) && state.tick % cameras.wrist_every_ticks == 0) {
      renderer->RenderInto(state, world->wrist_camera(), "wrist", &wrist_frame);
      obs.wrist = std::move(wrist_frame);
    }
    if (sc.world.render.scene && (!cameras.follow_look || look.scene) && state.tick % cameras.scene_every_ticks == 0) {
      renderer->RenderInto(state, world->scene_camera(), "scene", &scene_frame);
      obs.scene = std::move(scene_frame);
    }
    wall.render += Clock::now() - t0;
    sim::TickRecord tick_rec = RecordTick(*world, state, obs, rec != nullptr, &wrist_chain);
    kind.Degrade(&obs);

    // 2. The agent hears and acts.
    t0 = Clock::now();
    const io::Heard heard = std::move(pending);
    pending = io::Heard{};
    const io::AgentOutput out = kind.TickAgent(obs, heard);
    const auto dt_agent = Clock::now() - t0;
    look = options.render_unread_frames ? io::Look{} : out.look;
    wall.agent += dt_agent;
    if (agent_ticks) wall.agent_tick_s.push_back(Seconds(dt_agent));

    json timeline = json::object();
    for (const io::Speech& s : heard.speech) {
      transcript.push_back(SpeechJson(s));
      timeline["heard"].push_back(SpeechJson(s));
    }
    for (const io::KeyboardEntry& k : heard.keyboard) {
      json kj = {{"time_s", Round9(k.time_s)}, {"speaker", "operator:" + kind.CurrentOperator()},
                 {"keyboard", k.field}, {"text", k.value}};
      transcript.push_back(kj);
      timeline["keyboard"].push_back(kj);
    }
    std::vector<io::Speech> said;
    for (const io::Speech& s : out.speech) {
      io::Speech r = s;
      r.speaker = "robot";
      r.time_s = now;
      said.push_back(r);
      transcript.push_back(SpeechJson(r));
      timeline["said"].push_back(SpeechJson(r));
    }
    if (out.phase != last_phase) {
      timeline["phase"] = out.phase;
      last_phase = out.phase;
    }

    // 3. The kind's people act and its graders judge.
    KindTick tick{*world, state, now, heard, out, said, rec != nullptr, timeline};
    KindTickResult kt = kind.OnTick(tick);
    pending = std::move(kt.heard_next);
    if (options.on_tick && !timeline.empty()) options.on_tick(state.tick, timeline.dump());

    const bool ending = !kt.end_reason.empty();
    if (ending) {
      end_reason = kt.end_reason;
      ended_by_kind = true;
    }
    if (rec) {
      t0 = Clock::now();
      tick_rec.timeline = timeline.dump();
      if (!ending) {
        const sim::MovableState* before = kt.before_operators ? &*kt.before_operators : nullptr;
        sim::SetStepInput(*world, state, before, out.command, &tick_rec);
      }
      rec->Append(tick_rec);
      wall.record += Clock::now() - t0;
    }
    // Hand the frame buffers back for the next tick (no allocation per frame).
    wrist_frame = std::move(obs.wrist);
    scene_frame = std::move(obs.scene);
    if (ending) break;

    // 4. Act and step the physics.
    t0 = Clock::now();
    sim::ApplyCommand(*world, state, out.command);
    sim::StepTick(*world, state);
    wall.physics += Clock::now() - t0;
    kind.AfterStep(*world, state);
    if (state.diverged) {
      diverged_after_s = now;
      diverged_tick = state.tick - 1;
      end_reason = "physics_diverged";
      break;
    }
  }

  const LoopEnd end{*world, state, end_reason, ended_by_kind};
  json metrics = kind.Metrics(end);
  metrics["physics_warnings"] = state.physics_warnings;
  metrics["sim_time_s"] = Round9(state.data()->time);
  metrics["ticks"] = state.tick + (ended_by_kind ? 1 : 0);
  const Verdict verdict = Judge(sc, metrics, state, diverged_tick, diverged_after_s);

  EpisodeOutput result;
  result.thresholds_met = verdict.met;
  result.result = ResultHead(sc, verdict, metrics);
  json episode = {{"end_reason", end_reason}, {"diverged", state.diverged},
                  {"control_period_s", Round9(dt_tick)},
                  {"physics_timestep_s", Round9(world->model()->opt.timestep)},
                  {"physics_steps_per_tick", sc.world.physics_steps_per_tick},
                  {"image_width", world->image_width()}, {"image_height", world->image_height()}};
  episode.update(kind.EpisodeFields());
  result.result.update({
      {"transcript", transcript},
      {"episode", episode},
      {"recording", options.record ? json{{"file", "episode.rec"}, {"ticks", rec->ticks()},
                                         {"wrist_hash_chain", sim::HashHex(wrist_chain)}}
                                   : json(nullptr)},
  });
  kind.Finish(end, &result);
  if (rec) {
    const auto t0 = Clock::now();
    result.recording = rec->Finish();
    wall.record += Clock::now() - t0;
  }
  result.timing = TimingJson(wall, state, agent_ticks);
  return result;
}

}  // namespace irl::runner
