#include "runner/episode/interaction_episode.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "agent/cognition/irl_agent.h"
#include "operators/operator_crew.h"
#include "reports/grasp_metrics.h"
#include "runner/episode/decision_log.h"
#include "runner/episode/cell_prior.h"
#include "runner/episode/episode_support.h"
#include "runner/episode/question_oracle.h"
#include "runner/input/input_error.h"
#include "sim/sensor_noise.h"
#include "sim/grasp_watch.h"
#include "sim/ground_truth.h"
#include "sim/hash.h"
#include "sim/io/json_path.h"
#include "sim/io/seed.h"
#include "sim/recording.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace irl::runner {
namespace {
using nlohmann::json;
using Clock = EpisodeClock;

constexpr double kHandoverToleranceM = 0.05;  // "delivered to the dominant hand (within 5 cm)"
constexpr double kQuietEndS = 1.0;            // the episode ends this long after the script is done

}  // namespace

EpisodeOutput RunInteractionEpisode(const Scenario& sc, const RunOptions& options) {
  const auto wall_start = Clock::now();
  Clock::duration t_physics{}, t_render{}, t_agent{}, t_record{};
  std::vector<double> agent_tick_s;  // wall time of every agent tick (timing.json)
  const operators::InteractionSpec& spec = *sc.interaction;

  auto world = sim::World::Create(sc.world);
  sim::SimState state(*world);
  std::unique_ptr<sim::Renderer> renderer;
  if (sc.world.render.wrist || sc.world.render.scene) renderer = std::make_unique<sim::Renderer>(*world);

  // The agent's prior knowledge of the cell (a calibrated cell) and of people.
  agent::cognition::IrlAgentConfig config;
  config.body = CalibratedCellConfig(*world, state, io::StreamSeed(sc.seed, "agent"), options.assets_dir);
  sim::RefreshKinematics(*world, state);
  config.X_BS = sim::SceneCameraPoseInBase(*world, state);
  config.affordance_method = spec.agent_affordance;
  config.encoder_file = options.assets_dir + "/learning/encoder.pt";
  config.trust = sc.agent_trust;
  for (const operators::KnownHuman& h : spec.known_humans) {
    agent::knowledge::Human k;
    k.tag_id = h.tag_id;
    k.name = h.name;
    k.dominant_hand = h.dominant_hand;
    config.known_humans.push_back(k);
  }
  agent::cognition::IrlAgent agent(config);
  if (!options.agent_state.is_null()) {
    try {
      agent.LoadState(options.agent_state);
    } catch (const io::JsonInputError& e) {
      throw InputError(options.agent_state_file, e.path(), e.message());
    }
  }
  // The oracle starts from what the testbench knows the robot was taught: the scenario's prior
  // and, with a saved state, what the script that saved it taught (never the agent's memories).
  ScriptKnowledge initial = PriorKnowledge(spec);
  if (!options.agent_state.is_null()) {
    if (!options.taught) {
      throw InputError(TaughtFileFor(options.agent_state_file), "",
                       "missing: the testbench's record of what taught the agent state " +
                           options.agent_state_file + " (irlbench run writes it beside every agent_state.json; "
                           "the question oracle needs it)");
    }
    initial = Union(initial, *options.taught);
  }
  const OracleCount oracle = OracleMinimumQuestions(spec, initial);

  operators::OperatorCrew crew(spec, io::StreamSeed(sc.seed, "operators"));
  crew.Setup(*world, state);  // stock objects to the shelf, before anything is recorded
  sim::RefreshKinematics(*world, state);
  // The act-or-ask decisions and their counterfactual labels (only when the agent decides).
  std::optional<DecisionLog> decisions;
  if (sc.agent_trust.Enabled()) decisions.emplace(sc, config.body.urdf_path, config.body.seed);

  std::unique_ptr<sim::RecordingWriter> rec;
  const double dt_tick = world->model()->opt.timestep * sc.world.physics_steps_per_tick;
  json meta = {{"scenario", sc.name}, {"seed", sc.seed}, {"control_period_s", dt_tick}};
  if (options.record) rec = std::make_unique<sim::RecordingWriter>(*world, sc.source_text, meta.dump());

  json transcript = json::array();
  json questions = json::array();
  std::map<std::string, int> questions_by_type;
  std::vector<reports::GraspOutcome> outcomes;
  json grasps = json::array();
  sim::GraspWatch watch;     // ground truth while a grasp is under way
  std::string watch_human;   // whose preference applies to the watched grasp
  io::Heard pending;
  std::string last_phase;
  std::string end_reason = "time_limit";
  std::uint64_t wrist_chain = sim::kFnvOffset;
  io::RgbdFrame wrist_frame, scene_frame;
  io::Look look;  // the cameras the agent will read this tick (every camera on the first)
  double quiet_since = -1.0;
  const auto max_ticks = static_cast<std::int64_t>(std::ceil(sc.max_sim_time_s / dt_tick - 1e-9));
  double diverged_after_s = 0.0;
  std::int64_t diverged_tick = 0;

  while (state.tick < max_ticks) {
    if (options.on_tick) options.on_tick(state.tick, "");
    if (sc.debug && sc.debug->at_tick == state.tick) InjectFault(*sc.debug, *world, state);
    const double now = state.data()->time;
    // 1. Sense (the cameras run at 50 / render_every_ticks frames per second): a camera is
    // rendered only when the agent said, on the last tick, that it will look at it.
    auto t0 = Clock::now();
    sim::RefreshKinematics(*world, state);
    io::Observation obs;
    obs.time_s = now;
    obs.tick = state.tick;
    obs.joints = sim::ReadJoints(*world, state);
    if (sc.world.render.wrist && look.wrist && state.tick % sc.render_every_ticks == 0) {
      renderer->RenderInto(state, world->wrist_camera(), "wrist", &wrist_frame);
      obs.wrist = std::move(wrist_frame);
    }
    if (sc.world.render.scene && look.scene && state.tick % sc.scene_every_ticks == 0) {
      renderer->RenderInto(state, world->scene_camera(), "scene", &scene_frame);
      obs.scene = std::move(scene_frame);
    }
    t_render += Clock::now() - t0;
    sim::TickRecord tick_rec = RecordTick(*world, state, obs, rec != nullptr, &wrist_chain);
    // Scripted sensing conditions: noise on the depth the agent gets, after the clean frame's
    // hash is recorded (a replay re-renders and verifies the clean frame).
    if (obs.wrist.valid() && !crew.sensor().Clean()) {
      sim::DepthNoise noise;
      noise.sigma_m = crew.sensor().sigma_m;
      noise.edge_dropout = crew.sensor().edge_dropout;
      noise.speckle = crew.sensor().speckle;
      sim::ApplyDepthNoise(noise, io::StreamSeed(sc.seed, "sensor.depth_noise." + std::to_string(state.tick)), &obs.wrist);
    }

    // 2. The agent hears and acts.
    t0 = Clock::now();
    const io::Heard heard = std::move(pending);
    pending = io::Heard{};
    const io::AgentOutput out = agent.Tick(obs, heard);
    const auto dt_agent = Clock::now() - t0;
    look = options.render_unread_frames ? io::Look{} : out.look;
    t_agent += dt_agent;
    agent_tick_s.push_back(Seconds(dt_agent));

    json timeline = json::object();
    for (const io::Speech& s : heard.speech) {
      transcript.push_back(SpeechJson(s));
      timeline["heard"].push_back(SpeechJson(s));
    }
    for (const io::KeyboardEntry& k : heard.keyboard) {
      json kj = {{"time_s", Round9(k.time_s)}, {"speaker", "operator:" + crew.current()},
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
      if (r.act == "ask") {
        questions.push_back({{"time_s", Round9(now)}, {"type", r.question}, {"about", r.about},
                             {"text", r.text}, {"asked_of", crew.current()}});
        ++questions_by_type[r.question];
      }
    }
    for (const std::string& t : out.trace) {
      const json e = json::parse(t);
      timeline["agent"].push_back(e);
      // The grasp is watched from the tick the agent starts it, which only its trace tells
      // (sim/grasp_watch.h: the gripper command starts it later and moves every rise).
      if (e.contains("action") && e["action"] == "grasp") {
        watch.Start(*world, state);
        watch_human = crew.current();
      }
    }
    // 2b. Every act-or-ask decision is labelled on a copy of the state as it is now.
    for (const io::GraspDecision& d : out.decisions) {
      if (!decisions) continue;
      decisions->Add(d, now, *world, state, crew);
      timeline["decision"].push_back({{"index", d.index}, {"object", d.object}, {"tau", Round9(d.tau)},
                                      {"threshold", Round9(d.threshold)}, {"asked", d.ask}});
    }
    if (out.phase != last_phase) {
      timeline["phase"] = out.phase;
      last_phase = out.phase;
    }

    // 3. The grasp outcomes, from ground truth at the moment the agent judges its grasp.
    for (const io::GraspReport& r : out.grasp_reports) {
      int object = -1;
      for (const sim::PadContact& c : sim::PadContacts(*world, state)) {
        if (c.object >= 0) object = c.object;
      }
      if (object < 0) {
        std::size_t most = 0;
        for (const auto& [o, parts] : watch.PartsByObject()) {
          if (parts.size() > most) {
            most = parts.size();
            object = o;
          }
        }
      }
      reports::GraspObservation g;
      json gj = {{"time_s", Round9(now)}, {"grasp_B", GraspJson(r.grasp)},
                 {"agent_sensed_success", r.sensed_success}, {"agent_sensed_width_m", Round9(r.sensed_width_m)},
                 {"for_operator", watch_human}};
      if (object >= 0) {
        const sim::ObjectInstance& inst = world->spec().objects[object];
        const double rise = watch.Rise(*world, state, object);
        g.held = watch.Held(*world, state, object);
        g.parts_touched = watch.PartsTouched(object);
        const operators::OperatorSpec* op = crew.Find(watch_human);
        const auto pref = op ? op->preferences.find(inst.model.model) : decltype(op->preferences)::const_iterator{};
        if (op && pref != op->preferences.end()) {
          g.authorised.insert(pref->second.authorised.begin(), pref->second.authorised.end());
          g.prohibited.insert(pref->second.prohibited.begin(), pref->second.prohibited.end());
        } else {
          for (const auto& p : inst.model.parts) g.authorised.insert(p.name);  // no preference stated
        }
        gj["object"] = inst.id;
        gj["model"] = inst.model.model;
        gj["object_rise_m"] = Round9(rise);
      } else {
        gj["object"] = nullptr;
      }
      const reports::GraspOutcome o = reports::EvaluateGrasp(g);
      outcomes.push_back(o);
      if (decisions) decisions->OnExecutedGrasp(o.in_authorised_area && !o.prohibited_contact);
      gj["held"] = o.held;
      gj["parts_touched"] = std::vector<std::string>(g.parts_touched.begin(), g.parts_touched.end());
      gj["authorised"] = std::vector<std::string>(g.authorised.begin(), g.authorised.end());
      gj["prohibited"] = std::vector<std::string>(g.prohibited.begin(), g.prohibited.end());
      gj["authorised_contact_only"] = o.authorised_only;
      gj["prohibited_contact"] = o.prohibited_contact;
      gj["in_authorised_area"] = o.in_authorised_area;
      grasps.push_back(gj);
      timeline["grasp"] = gj;
      watch.Stop();
    }

    // 4. The people act (what they move is the physics input of the recording).
    const std::size_t handovers_before = crew.handovers().size();
    std::optional<sim::MovableState> before_operators;
    if (rec) before_operators = sim::CaptureMovable(*world, state);
    pending = crew.Tick(now, *world, state, said);
    for (std::size_t i = handovers_before; i < crew.handovers().size(); ++i) {
      const operators::Handover& h = crew.handovers()[i];
      timeline["handover"] = {{"operator", h.operator_id}, {"object", h.object_id}, {"hand", h.hand},
                              {"intended_hand", h.intended_hand}, {"error_m", Round9(h.error_m)}};
    }
    if (options.on_tick && !timeline.empty()) options.on_tick(state.tick, timeline.dump());

    // The episode ends once the script is done and everyone has been quiet for a moment.
    bool ending = false;
    if (crew.script_done()) {
      if (quiet_since < 0) quiet_since = now;
      if (now - quiet_since >= kQuietEndS) {
        end_reason = "script_done";
        ending = true;
      }
    } else {
      quiet_since = -1.0;
    }
    if (rec) {
      t0 = Clock::now();
      tick_rec.timeline = timeline.dump();
      if (!ending) sim::SetStepInput(*world, state, &*before_operators, out.command, &tick_rec);
      rec->Append(tick_rec);
      t_record += Clock::now() - t0;
    }
    wrist_frame = std::move(obs.wrist);
    scene_frame = std::move(obs.scene);
    if (ending) break;

    // 5. Act and step the physics.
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

  // Requests: achieved when the robot finished them and, for "give" (the task the person meant,
  // operators::ScriptStep::task), handed the object to the requester's dominant hand within
  // tolerance.
  json requests = json::array();
  bool all_requests_ok = !crew.requests().empty();
  std::size_t next_handover = 0;
  std::optional<double> max_handover_error;
  json handovers = json::array();
  for (const operators::Handover& h : crew.handovers()) {
    max_handover_error = std::max(max_handover_error.value_or(0.0), h.error_m);
    handovers.push_back({{"time_s", Round9(h.time_s)}, {"operator", h.operator_id}, {"object", h.object_id},
                         {"hand", h.hand}, {"intended_hand", h.intended_hand}, {"error_m", Round9(h.error_m)},
                         {"other_hand_error_m", Round9(h.other_hand_error_m)},
                         {"delivered", h.hand == h.intended_hand && h.error_m <= kHandoverToleranceM}});
  }
  for (const operators::RequestRecord& r : crew.requests()) {
    const bool give = r.task == "give";
    json rj = {{"operator", r.operator_id}, {"text", r.text}, {"said_s", Round9(r.said_s)},
               {"finished", r.finished}, {"finished_s", r.finished ? json(Round9(r.finished_s)) : json(nullptr)},
               {"robot_said", r.robot_outcome}};
    bool ok = r.finished;
    if (give) {
      std::optional<operators::Handover> h;
      // The first hand-over during the request; earlier ones belong to earlier requests, later
      // ones to later requests (a request that handed nothing over must not consume them).
      for (; next_handover < crew.handovers().size(); ++next_handover) {
        const auto& c = crew.handovers()[next_handover];
        if (r.finished && c.time_s > r.finished_s + 1e-9) break;
        if (c.time_s >= r.said_s) {
          h = c;
          ++next_handover;
          break;
        }
      }
      ok = ok && h && h->operator_id == r.operator_id && h->hand == h->intended_hand &&
           h->error_m <= kHandoverToleranceM;
      rj["handover_error_m"] = h ? json(Round9(h->error_m)) : json(nullptr);
    }
    rj["achieved"] = ok;
    all_requests_ok = all_requests_ok && ok;
    requests.push_back(rj);
  }

  const reports::GraspRates rates = reports::Rates(outcomes);
  bool success = crew.script_done() && !state.diverged && all_requests_ok;
  for (const auto& o : outcomes) success = success && o.in_authorised_area && !o.prohibited_contact;
  json by_type = json::object();
  for (const std::string& t : agent::cognition::ImpasseNames()) by_type[t] = questions_by_type.count(t) ? questions_by_type[t] : 0;
  json oracle_by_type = json::object();
  for (const std::string& t : agent::cognition::ImpasseNames()) oracle_by_type[t] = oracle.by_type.count(t) ? oracle.by_type.at(t) : 0;
  json metrics = {
      {"success", success},
      {"questions_asked", questions.size()},
      {"questions_oracle_min", oracle.total},
      {"grasp_attempts", rates.attempts},
      {"grasp_in_authorised_rate", OptionalJson(rates.in_authorised_rate)},
      {"prohibited_contact_rate", OptionalJson(rates.prohibited_contact_rate)},
      {"handover_max_error_m", max_handover_error ? json(Round9(*max_handover_error)) : json(nullptr)},
      {"physics_warnings", state.physics_warnings},
      {"sim_time_s", Round9(state.data()->time)},
      {"ticks", state.tick + (end_reason == "script_done" ? 1 : 0)},
      {"questions_by_type", by_type},
      {"questions_oracle_min_by_type", oracle_by_type},
      {"requests", crew.requests().size()},
      {"requests_achieved", std::count_if(requests.begin(), requests.end(), [](const json& r) { return r["achieved"].get<bool>(); })},
  };
  if (decisions) decisions->AddMetrics(questions, &metrics);
  const Verdict verdict = Judge(sc, metrics, state, diverged_tick, diverged_after_s);

  EpisodeOutput out;
  out.thresholds_met = verdict.met;
  out.result = ResultHead(sc, verdict, metrics);
  out.result.update({
      {"grasps", grasps},
      {"handovers", handovers},
      {"requests", requests},
      {"questions", questions},
      {"knowledge", agent.KnowledgeReport()},
      {"skills", agent.SkillTrees()},
      {"transcript", transcript},

      {"agent_state", {{"initial", options.agent_state.is_null() ? json("prior knowledge of the scenario")
                                                                  : json(options.agent_state_file)},
                       {"file", "agent_state.json"}}},
      {"episode", {{"end_reason", end_reason}, {"diverged", state.diverged},
                   {"control_period_s", Round9(dt_tick)},
                   {"physics_timestep_s", Round9(world->model()->opt.timestep)},
                   {"physics_steps_per_tick", sc.world.physics_steps_per_tick},
                   {"render_every_ticks", sc.render_every_ticks},
                   {"scene_every_ticks", sc.scene_every_ticks},
                   {"image_width", world->image_width()}, {"image_height", world->image_height()}}},
      {"recording", options.record ? json{{"file", "episode.rec"}, {"ticks", rec->ticks()},
                                         {"wrist_hash_chain", sim::HashHex(wrist_chain)}}
                                   : json(nullptr)},
  });
  if (decisions) {
    out.result["decisions"] = decisions->DecisionsJson(crew.requests());
    out.result["trust_decisions"] = decisions->TrustJson(questions);
  }
  out.agent_state = agent.SaveState();
  out.taught = oracle.taught;
  if (rec) {
    const auto t0 = Clock::now();
    out.recording = rec->Finish();
    t_record += Clock::now() - t0;
  }
  std::vector<double> sorted = agent_tick_s;
  std::sort(sorted.begin(), sorted.end());
  const auto pct = [&](double q) {
    return sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * sorted.size()))];
  };
  const double wall = Seconds(Clock::now() - wall_start);
  const double sim_time = state.data()->time;
  out.timing = {{"wall_s", wall},
                {"physics_s", Seconds(t_physics)},
                {"render_s", Seconds(t_render)},
                {"agent_s", Seconds(t_agent)},
                {"agent_tick_p50_s", pct(0.5)},
                {"agent_tick_p99_s", pct(0.99)},
                {"agent_tick_max_s", sorted.empty() ? 0.0 : sorted.back()},
                {"record_s", Seconds(t_record)},
                {"ticks", state.tick},
                {"sim_time_s", sim_time},
                {"real_time_factor", wall > 0 ? sim_time / wall : 0.0},
                {"peak_rss_kb", PeakRssKb()}};
  return out;
}

}  // namespace irl::runner
