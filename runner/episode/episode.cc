#include "runner/episode/episode.h"

#include "runner/episode/cell_prior.h"
#include "runner/episode/episode_support.h"
#include "runner/episode/interaction_episode.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>

#include "agent/agent.h"
#include "operators/scripted_operator.h"
#include "reports/expectation.h"
#include "reports/grasp_metrics.h"
#include "sim/grasp_watch.h"
#include "sim/ground_truth.h"
#include "sim/hash.h"
#include "sim/io/seed.h"
#include "sim/recording.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace irl::runner {
namespace {

using Clock = EpisodeClock;
using nlohmann::json;

}  // namespace

EpisodeOutput RunEpisode(const Scenario& sc, const RunOptions& options) {
  if (sc.interaction) return RunInteractionEpisode(sc, options);
  const auto wall_start = Clock::now();
  Clock::duration t_physics{}, t_render{}, t_agent{}, t_record{};

  auto world = sim::World::Create(sc.world);
  sim::SimState state(*world);
  std::unique_ptr<sim::Renderer> renderer;
  if (sc.world.render.wrist || sc.world.render.scene) renderer = std::make_unique<sim::Renderer>(*world);

  agent::Agent agent(CalibratedCellConfig(*world, state, io::StreamSeed(sc.seed, "agent"), options.assets_dir));

  operators::ScriptedOperator op("operator_1", {sc.task.object_id, sc.task.part, sc.task.instruct_at_s});
  const int target = world->ObjectIndex(sc.task.object_id);

  std::unique_ptr<sim::RecordingWriter> rec;
  json meta = {{"scenario", sc.name}, {"seed", sc.seed}, {"control_period_s",
               world->model()->opt.timestep * sc.world.physics_steps_per_tick}};
  if (options.record) rec = std::make_unique<sim::RecordingWriter>(*world, sc.source_text, meta.dump());

  json transcript = json::array();
  std::vector<io::GraspReport> reports;
  std::vector<reports::GraspOutcome> outcomes;
  json grasps = json::array();
  io::Heard pending;  // what the agent hears at the next tick
  sim::GraspWatch watch;  // ground truth for the metric while a grasp is under way
  std::string last_phase;
  std::string end_reason = "time_limit";
  std::uint64_t wrist_chain = sim::kFnvOffset;
  bool agent_done = false;
  io::RgbdFrame wrist_frame, scene_frame;

  const double dt_tick = world->model()->opt.timestep * sc.world.physics_steps_per_tick;
  const auto max_ticks = static_cast<std::int64_t>(std::ceil(sc.max_sim_time_s / dt_tick - 1e-9));
  double diverged_after_s = 0.0;   // sim time before the steps that diverged
  std::int64_t diverged_tick = 0;  // the control tick whose steps diverged
  while (state.tick < max_ticks) {
    if (options.on_tick) options.on_tick(state.tick, "");
    if (sc.debug && sc.debug->at_tick == state.tick) InjectFault(*sc.debug, *world, state);
    const double now = state.data()->time;
    // 1. Sense.
    auto t0 = Clock::now();
    sim::RefreshKinematics(*world, state);
    io::Observation obs;
    obs.time_s = now;
    obs.tick = state.tick;
    obs.joints = sim::ReadJoints(*world, state);
    if (sc.world.render.wrist) {
      renderer->RenderInto(state, world->wrist_camera(), "wrist", &wrist_frame);
      obs.wrist = std::move(wrist_frame);
    }
    if (sc.world.render.scene) {
      renderer->RenderInto(state, world->scene_camera(), "scene", &scene_frame);
      obs.scene = std::move(scene_frame);
    }
    t_render += Clock::now() - t0;
    sim::TickRecord tick_rec = RecordTick(*world, state, obs, rec != nullptr, &wrist_chain);

    // 2. The agent hears and acts.
    t0 = Clock::now();
    const io::Heard heard = std::move(pending);
    pending = io::Heard{};
    const io::AgentOutput out = agent.Tick(obs, heard);
    t_agent += Clock::now() - t0;

    json timeline = json::object();
    for (const io::Speech& s : heard.speech) {
      transcript.push_back(SpeechJson(s));
      timeline["heard"].push_back(SpeechJson(s));
    }
    for (const io::Speech& s : out.speech) {
      io::Speech said = s;
      said.speaker = "robot";
      said.time_s = now;
      transcript.push_back(SpeechJson(said));
      timeline["said"].push_back(SpeechJson(said));
    }
    op.Hear(out.speech);
    if (out.phase != last_phase) {
      timeline["phase"] = out.phase;
      last_phase = out.phase;
    }

    // 3. Operators act; ground truth is watched for the metric.
    pending = op.Tick(now, *world, state);
    if (!pending.instructions.empty() && target >= 0) {
      // The grasp is watched from the instruction on (sim/grasp_watch.h says why not later).
      watch.Start(*world, state);
      timeline["instruction"] = {{"object", sc.task.object_id}, {"part", sc.task.part},
                                 {"grasp_B", GraspJson(op.given_grasp())},
                                 {"part_width_m", Round9(op.part_width_m())}};
    }
    for (const io::GraspReport& r : out.grasp_reports) {
      reports.push_back(r);
      // Ground truth at the moment the agent judges its own grasp.
      reports::GraspObservation g;
      const double rise = watch.Rise(*world, state, target);
      g.held = watch.Held(*world, state, target);
      g.parts_touched = watch.PartsTouched(target);
      g.authorised.insert(sc.task.authorised.begin(), sc.task.authorised.end());
      g.prohibited.insert(sc.task.prohibited.begin(), sc.task.prohibited.end());
      const reports::GraspOutcome o = reports::EvaluateGrasp(g);
      outcomes.push_back(o);
      json gj = {{"object", sc.task.object_id}, {"model", world->spec().objects[target].model.model},
                 {"target_part", sc.task.part}, {"grasp_B", GraspJson(r.grasp)},
                 {"held", o.held}, {"object_rise_m", Round9(rise)},
                 {"parts_touched", json(std::vector<std::string>(g.parts_touched.begin(), g.parts_touched.end()))},
                 {"authorised", sc.task.authorised}, {"prohibited", sc.task.prohibited},
                 {"authorised_contact_only", o.authorised_only},
                 {"prohibited_contact", o.prohibited_contact},
                 {"in_authorised_area", o.in_authorised_area},
                 {"agent_sensed_success", r.sensed_success},
                 {"agent_sensed_width_m", Round9(r.sensed_width_m)},
                 {"time_s", Round9(now)}};
      grasps.push_back(gj);
      timeline["grasp"] = gj;
      watch.Stop();
    }
    if (options.on_tick && !timeline.empty()) options.on_tick(state.tick, timeline.dump());
    if (rec) {
      t0 = Clock::now();
      tick_rec.timeline = timeline.dump();
      // The scripted operator only reads the state: nothing moves between sensing and stepping.
      if (!out.done) sim::SetStepInput(*world, state, nullptr, out.command, &tick_rec);
      rec->Append(tick_rec);
      t_record += Clock::now() - t0;
    }
    // Hand the frame buffers back for the next tick (no allocation per frame).
    wrist_frame = std::move(obs.wrist);
    scene_frame = std::move(obs.scene);
    if (out.done) {
      agent_done = true;
      end_reason = "agent_done";
      break;
    }

    // 4. Act and step the physics.
    t0 = Clock::now();
    sim::ApplyCommand(*world, state, out.command);
    sim::StepTick(*world, state);
    t_physics += Clock::now() - t0;
    watch.RecordContacts(*world, state);
    if (state.diverged) {
      diverged_after_s = now;
      diverged_tick = state.tick - 1;
      end_reason = "physics_diverged";
      break;
    }
  }

  const reports::GraspRates rates = reports::Rates(outcomes);
  bool success = agent_done && !state.diverged && !outcomes.empty();
  for (const auto& o : outcomes) success = success && o.in_authorised_area && !o.prohibited_contact;
  json metrics = {
      {"success", success},
      {"questions_asked", 0},
      {"questions_oracle_min", 0},
      {"grasp_attempts", rates.attempts},
      {"grasp_in_authorised_rate", OptionalJson(rates.in_authorised_rate)},
      {"prohibited_contact_rate", OptionalJson(rates.prohibited_contact_rate)},
      {"handover_max_error_m", nullptr},
      {"physics_warnings", state.physics_warnings},
      {"sim_time_s", Round9(state.data()->time)},
      {"ticks", state.tick + (agent_done ? 1 : 0)},
  };
  const Verdict verdict = Judge(sc, metrics, state, diverged_tick, diverged_after_s);

  EpisodeOutput out;
  out.thresholds_met = verdict.met;
  out.result = ResultHead(sc, verdict, metrics);
  out.result.update({
      {"grasps", grasps},
      {"transcript", transcript},
      {"episode", {{"end_reason", end_reason}, {"diverged", state.diverged},
                   {"control_period_s", Round9(dt_tick)},
                   {"physics_timestep_s", Round9(world->model()->opt.timestep)},
                   {"physics_steps_per_tick", sc.world.physics_steps_per_tick},
                   {"image_width", world->image_width()}, {"image_height", world->image_height()}}},
      {"recording", options.record ? json{{"file", "episode.rec"}, {"ticks", rec->ticks()},
                                         {"wrist_hash_chain", sim::HashHex(wrist_chain)}}
                                   : json(nullptr)},
  });
  if (rec) {
    const auto t0 = Clock::now();
    out.recording = rec->Finish();
    t_record += Clock::now() - t0;
  }
  const double wall = Seconds(Clock::now() - wall_start);
  const double sim_time = state.data()->time;
  out.timing = {{"wall_s", wall},
                {"physics_s", Seconds(t_physics)},
                {"render_s", Seconds(t_render)},
                {"agent_s", Seconds(t_agent)},
                {"record_s", Seconds(t_record)},
                {"ticks", state.tick},
                {"sim_time_s", sim_time},
                {"real_time_factor", wall > 0 ? sim_time / wall : 0.0},
                {"peak_rss_kb", PeakRssKb()}};
  return out;
}

}  // namespace irl::runner
