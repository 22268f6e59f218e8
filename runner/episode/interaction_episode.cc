#include "runner/episode/interaction_episode.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agent/agent.h"
#include "agent/cognition/irl_agent.h"
#include "agent/geometry/robot_model.h"
#include "operators/operator_crew.h"
#include "reports/grasp_metrics.h"
#include "runner/episode/cell_prior.h"
#include "runner/episode/decision_log.h"
#include "runner/episode/decision_picture.h"
#include "runner/episode/episode_loop.h"
#include "runner/episode/episode_support.h"
#include "runner/episode/question_oracle.h"
#include "runner/episode/repair_grading.h"
#include "runner/input/input_error.h"
#include "sim/grasp_watch.h"
#include "sim/heap.h"
#include "sim/ground_truth.h"
#include "sim/io/check.h"
#include "sim/io/json_path.h"
#include "sim/io/seed.h"
#include "sim/sensor_noise.h"
#include "sim/world.h"

namespace irl::runner {
namespace {
using nlohmann::json;

constexpr double kHandoverToleranceM = 0.05;  // "delivered to the dominant hand (within 5 cm)"
constexpr double kQuietEndS = 1.0;            // the episode ends this long after the script is done
// A joint target within this of the observation pose is the observation pose, rad: far below
// the arm's first step away from it (2e-5 rad and more on the repository's scenarios).
constexpr double kAtPoseTolRad = 1e-9;

bool AtPose(const io::JointVector& q, const io::JointVector& pose) {
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (std::abs(q[i] - pose[i]) > kAtPoseTolRad) return false;
  }
  return true;
}

// The requests and hand-overs of the episode, graded.
struct RequestGrades {
  json requests = json::array();
  json handovers = json::array();
  bool all_ok = false;  // every request achieved (false without requests)
  std::optional<double> max_handover_error_m;
};

// Requests: achieved when the robot finished them and, for "give" or a task the person taught
// with a goal "... in hand" (the task they meant, operators::ScriptStep::task, and their
// teaching), handed the object to the requester's dominant hand within tolerance.
//
// binpick (the bin skill) is achieved when the robot finished it and, from ground truth, no part
// is left in the bin at the end of the episode (bin_parts_left).
// A give request is achieved when the person who asked got, in the intended hand, an object
// called by one of the words they meant (InteractionSpec::object_words, the scenario's ground
// truth), within kHandoverToleranceM.
RequestGrades GradeRequests(const operators::OperatorCrew& crew, const operators::InteractionSpec& spec,
                            std::optional<int> bin_parts_left) {
  RequestGrades out;
  out.all_ok = !crew.requests().empty();
  std::size_t next_handover = 0;
  for (const operators::Handover& h : crew.handovers()) {
    out.max_handover_error_m = std::max(out.max_handover_error_m.value_or(0.0), h.error_m);
    out.handovers.push_back({{"time_s", Round9(h.time_s)}, {"operator", h.operator_id}, {"object", h.object_id},
                             {"hand", h.hand}, {"intended_hand", h.intended_hand}, {"error_m", Round9(h.error_m)},
                             {"other_hand_error_m", Round9(h.other_hand_error_m)},
                             {"delivered", h.hand == h.intended_hand && h.error_m <= kHandoverToleranceM}});
  }
  for (const operators::RequestRecord& r : crew.requests()) {
    const bool give = r.task == "give" || r.hands_over;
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
      const auto word = h ? spec.object_words.find(h->object_id) : spec.object_words.end();
      const bool meant = r.objects.empty() || (word != spec.object_words.end() &&
                                               std::find(r.objects.begin(), r.objects.end(), word->second) != r.objects.end());
      ok = ok && h && h->operator_id == r.operator_id && h->hand == h->intended_hand &&
           h->error_m <= kHandoverToleranceM && meant;
      rj["handover_error_m"] = h ? json(Round9(h->error_m)) : json(nullptr);
      rj["handed_object"] = h ? json(h->object_id) : json(nullptr);
    }
    if (r.task == "binpick") {
      ok = ok && bin_parts_left && *bin_parts_left == 0;
      rj["bin_parts_left"] = bin_parts_left ? json(*bin_parts_left) : json(nullptr);
    }
    rj["achieved"] = ok;
    out.all_ok = out.all_ok && ok;
    out.requests.push_back(rj);
  }
  return out;
}

class InteractionKind : public EpisodeKind {
 public:
  InteractionKind(const Scenario& sc, const RunOptions& options) : sc_(sc), spec_(*sc.interaction), options_(options) {}

  void Setup(const sim::World& world, sim::SimState& state) override {
    // The agent's prior knowledge of the cell (a calibrated cell) and of people.
    agent::cognition::IrlAgentConfig config;
    config.body = CalibratedCellConfig(world, state, io::StreamSeed(sc_.seed, "agent"), options_.assets_dir);
    sim::RefreshKinematics(world, state);
    config.X_BS = sim::SceneCameraPoseInBase(world, state);
    const std::optional<agent::memory::AffordanceMethod> affordance =
        agent::memory::AffordanceMethodFromName(spec_.agent_affordance);
    IRL_CHECK(affordance.has_value(),
              "the interaction reader let the affordance method `" + spec_.agent_affordance + "` through");
    config.affordance_method = *affordance;
    config.encoder_file = options_.assets_dir + "/learning/encoder.pt";
    config.vocabulary_file = options_.assets_dir + "/agent/vocabulary.json";
    config.trust = sc_.agent_trust;
    // A robot installed at a bin knows the bin (calibrated) and has the bin-picking module: the
    // skill binpick with the shipped Q-network (docs/bin_picking.md).
    if (world.spec().cell == sim::CellKind::kBin) {
      config.bin = CalibratedBinLayout(world, state);
      config.bin_model_file = options_.assets_dir + "/agent/bin_q_small.pt";
    }
    for (const operators::KnownHuman& h : spec_.known_humans) {
      agent::knowledge::Human k;
      k.tag_id = h.tag_id;
      k.name = h.name;
      k.dominant_hand = h.dominant_hand;
      config.known_humans.push_back(k);
    }
    // The cell's observation pose (where the arm looks at the table from), for the grasp watch.
    observation_pose_ = agent::ObservationPose(agent::geometry::RobotModel(config.body.urdf_path), config.body);
    agent_ = std::make_unique<agent::cognition::IrlAgent>(config);
    if (!options_.agent_state.is_null()) {
      try {
        agent_->LoadState(options_.agent_state);
      } catch (const io::JsonInputError& e) {
        throw InputError(options_.agent_state_file, e.path(), e.message());
      }
    }
    // The oracle starts from what the testbench knows the robot was taught: the scenario's prior
    // and, with a saved state, what the script that saved it taught (never the agent's memories).
    ScriptKnowledge initial = PriorKnowledge(spec_);
    if (!options_.agent_state.is_null()) {
      if (!options_.taught) {
        throw InputError(TaughtFileFor(options_.agent_state_file), "",
                         "missing: the testbench's record of what taught the agent state " +
                             options_.agent_state_file + " (irlbench run writes it beside every agent_state.json; "
                             "the question oracle needs it)");
      }
      initial = Union(initial, *options_.taught);
    }
    oracle_ = OracleMinimumQuestions(spec_, initial);

    crew_.emplace(spec_, io::StreamSeed(sc_.seed, "operators"));
    crew_->Setup(world, state);  // stock objects to the shelf, before anything is recorded
    sim::RefreshKinematics(world, state);
    // The act-or-ask decisions and their counterfactual labels (only when the agent decides).
    if (sc_.agent_trust.Enabled()) decisions_.emplace(sc_, config.body.urdf_path, config.body.seed);
  }

  // The cameras run at 50 / every_ticks frames per second; a camera is rendered only when the
  // agent said, on the last tick, that it will look at it.
  CameraSchedule Cameras() const override { return {sc_.render_every_ticks, sc_.scene_every_ticks, true}; }

  // Scripted sensing conditions: noise on the depth the agent gets (a replay re-renders and
  // verifies the clean frame).
  void Degrade(io::Observation* obs) override {
    if (!obs->wrist.valid() || crew_->sensor().Clean()) return;
    sim::DepthNoise noise;
    noise.sigma_m = crew_->sensor().sigma_m;
    noise.edge_dropout = crew_->sensor().edge_dropout;
    noise.speckle = crew_->sensor().speckle;
    sim::ApplyDepthNoise(noise, io::StreamSeed(sc_.seed, "sensor.depth_noise." + std::to_string(obs->tick)),
                         &obs->wrist);
  }

  io::AgentOutput TickAgent(const io::Observation& obs, const io::Heard& heard) override {
    tick_ = obs.tick;
    return agent_->Tick(obs, heard);
  }

  std::string CurrentOperator() const override { return crew_->current(); }

  KindTickResult OnTick(KindTick& t) override {
    repair_.Observe(t.now_s, sim::ReadJoints(t.world, t.state).velocity, crew_->mistakes());
    last_tick_s_ = t.now_s;
    for (const io::Speech& r : t.said) {
      if (r.act != "ask") continue;
      questions_.push_back({{"time_s", Round9(t.now_s)}, {"type", r.question}, {"about", r.about},
                            {"text", r.text}, {"asked_of", crew_->current()}});
      ++questions_by_type_[r.question];
    }
    for (const std::string& entry : t.out.trace) t.timeline["agent"].push_back(json::parse(entry));
    // The agent's account of its grasp lessons: a network trained, or a known one reused.
    for (const io::LessonReport& l : t.out.lessons) {
      trainings_ += l.trained ? 1 : 0;
      trainings_saved_ += l.reused_from.empty() ? 0 : 1;
      lessons_.push_back({{"time_s", Round9(t.now_s)}, {"operator", crew_->current()}, {"human", l.human},
                          {"object", l.object}, {"trained", l.trained},
                          {"reused_from", l.reused_from.empty() ? json(nullptr) : json(l.reused_from)}});
    }
    // A grasp is watched from the last tick the arm is commanded to hold the observation pose
    // before it (the commands the simulator applies, never the agent's account of itself):
    // every such tick starts the watch again, and a grasp leaves the pose on its first step.
    if (AtPose(t.out.command.position, observation_pose_)) {
      watch_.Start(t.world, t.state);
      watch_human_ = crew_->current();
    }
    // Every act-or-ask decision is labelled on a copy of the state as it is now.
    for (const io::GraspDecision& d : t.out.decisions) {
      if (!decisions_) continue;
      decisions_->Add(d, t.now_s, t.world, t.state, *crew_);
      t.timeline["decision"].push_back({{"index", d.index}, {"object", d.object}, {"tau", Round9(d.tau)},
                                        {"threshold", Round9(d.threshold)}, {"asked", d.ask}});
      if (options_.record) PictureDecision(d);
    }
    // The grasp outcomes, from ground truth at the moment the agent judges its grasp.
    for (const io::GraspReport& r : t.out.grasp_reports) Grade(t, r);

    // The people act (what they move is the physics input of the recording).
    KindTickResult result;
    const std::size_t handovers_before = crew_->handovers().size();
    if (t.recording) result.before_operators = sim::CaptureMovable(t.world, t.state);
    result.heard_next = crew_->Tick(t.now_s, t.world, t.state, t.said);
    for (std::size_t i = handovers_before; i < crew_->handovers().size(); ++i) {
      const operators::Handover& h = crew_->handovers()[i];
      t.timeline["handover"] = {{"operator", h.operator_id}, {"object", h.object_id}, {"hand", h.hand},
                                {"intended_hand", h.intended_hand}, {"error_m", Round9(h.error_m)}};
    }
    // The episode ends once the script is done and everyone has been quiet for a moment.
    if (crew_->script_done()) {
      if (quiet_since_ < 0) quiet_since_ = t.now_s;
      if (t.now_s - quiet_since_ >= kQuietEndS) result.end_reason = "script_done";
    } else {
      quiet_since_ = -1.0;
    }
    return result;
  }

  void AfterStep(const sim::World& world, const sim::SimState& state) override { watch_.RecordContacts(world, state); }

  json Metrics(const LoopEnd& end) override {
    // Ground truth of the bin cell: the parts whose origin still lies over the bin's inside.
    std::optional<int> bin_parts_left;
    if (end.world.spec().cell == sim::CellKind::kBin) {
      int left = 0;
      for (int i = 0; i < static_cast<int>(end.world.objects().size()); ++i) left += sim::ObjectInBin(end.world, end.state, i);
      bin_parts_left = left;
    }
    requests_ = GradeRequests(*crew_, spec_, bin_parts_left);
    const reports::GraspRates rates = reports::Rates(outcomes_);
    bool success = crew_->script_done() && !end.state.diverged && requests_.all_ok;
    for (const auto& o : outcomes_) success = success && o.in_authorised_area && !o.prohibited_contact;
    json by_type = json::object();
    for (const std::string& t : agent::cognition::ImpasseNames()) by_type[t] = questions_by_type_.count(t) ? questions_by_type_[t] : 0;
    json oracle_by_type = json::object();
    for (const std::string& t : agent::cognition::ImpasseNames()) oracle_by_type[t] = oracle_.by_type.count(t) ? oracle_.by_type.at(t) : 0;
    const json& requests = requests_.requests;
    json metrics = {
        {"success", success},
        {"questions_asked", questions_.size()},
        {"questions_oracle_min", oracle_.total},
        {"grasp_attempts", rates.attempts},
        {"grasp_in_authorised_rate", OptionalJson(rates.in_authorised_rate)},
        {"prohibited_contact_rate", OptionalJson(rates.prohibited_contact_rate)},
        {"handover_max_error_m", requests_.max_handover_error_m ? json(Round9(*requests_.max_handover_error_m)) : json(nullptr)},
        {"questions_by_type", by_type},
        {"questions_oracle_min_by_type", oracle_by_type},
        {"requests", crew_->requests().size()},
        {"requests_achieved", std::count_if(requests.begin(), requests.end(), [](const json& r) { return r["achieved"].get<bool>(); })},
        {"trainings", trainings_},
        {"trainings_saved", trainings_saved_},
    };
    if (bin_parts_left) metrics["bin_parts_left"] = *bin_parts_left;  // the bin cell only
    repairs_ = repair_.Grade(spec_, *crew_, grasps_, requests, last_tick_s_);
    metrics["mistakes_injected"] = repairs_.injected;
    metrics["mistakes_repaired"] = repairs_.repaired;
    metrics["wrong_knowledge_at_end"] = repairs_.wrong_knowledge;
    metrics["stop_halt_max_s"] = repairs_.stop_halt_max_s ? json(Round9(*repairs_.stop_halt_max_s)) : json(nullptr);
    if (decisions_) decisions_->AddMetrics(questions_, &metrics);
    return metrics;
  }

  json EpisodeFields() const override {
    return {{"render_every_ticks", sc_.render_every_ticks}, {"scene_every_ticks", sc_.scene_every_ticks}};
  }

  void Finish(const LoopEnd& /*end*/, EpisodeOutput* out) override {
    const agent::cognition::IrlAgent& agent = *agent_;
    out->result.update({
        {"grasps", grasps_},
        {"handovers", requests_.handovers},
        {"requests", requests_.requests},
        {"questions", questions_},
        {"lessons", lessons_},
        {"mistakes", repairs_.mistakes},
        {"task_lessons", repairs_.task_lessons},
        {"knowledge", agent.KnowledgeReport()},
        {"skills", agent.SkillTrees()},
        {"agent_state", {{"initial", options_.agent_state.is_null() ? json("prior knowledge of the scenario")
                                                                     : json(options_.agent_state_file)},
                         {"file", "agent_state.json"}}},
    });
    if (decisions_) {
      out->result["decisions"] = decisions_->DecisionsJson(crew_->requests());
      out->result["trust_decisions"] = decisions_->TrustJson(questions_);
    }
    out->agent_state = agent.SaveState();
    out->taught = oracle_.taught;
    out->decision_pictures = decision_pictures_;
  }

  bool TimesAgentTicks() const override { return true; }

 private:
  // The outcome of a grasp the agent reports: which object it held (a pad touches it now, else
  // the one whose parts the pads touched most during the grasp), judged against the
  // preference of the operator it was for.
  void Grade(KindTick& t, const io::GraspReport& r) {
    int object = -1;
    for (const sim::PadContact& c : sim::PadContacts(t.world, t.state)) {
      if (c.object >= 0) object = c.object;
    }
    if (object < 0) {
      std::size_t most = 0;
      for (const auto& [o, parts] : watch_.PartsByObject()) {
        if (parts.size() > most) {
          most = parts.size();
          object = o;
        }
      }
    }
    reports::GraspObservation g;
    json gj = {{"time_s", Round9(t.now_s)}, {"grasp_B", GraspJson(r.grasp)},
               {"agent_sensed_success", r.sensed_success}, {"agent_sensed_width_m", Round9(r.sensed_width_m)},
               {"for_operator", watch_human_}};
    if (object >= 0) {
      const sim::ObjectInstance& inst = t.world.spec().objects[object];
      const double rise = watch_.Rise(t.world, t.state, object);
      g.held = watch_.Held(t.world, t.state, object);
      g.parts_touched = watch_.PartsTouched(object);
      const operators::OperatorSpec* op = crew_->Find(watch_human_);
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
    outcomes_.push_back(o);
    if (decisions_) {
      const std::string held_id = object >= 0 ? t.world.objects()[object].id : std::string();
      decisions_->OnExecutedGrasp(held_id, o.in_authorised_area && !o.prohibited_contact);
    }
    gj["held"] = o.held;
    gj["parts_touched"] = std::vector<std::string>(g.parts_touched.begin(), g.parts_touched.end());
    gj["authorised"] = std::vector<std::string>(g.authorised.begin(), g.authorised.end());
    gj["prohibited"] = std::vector<std::string>(g.prohibited.begin(), g.prohibited.end());
    gj["authorised_contact_only"] = o.authorised_only;
    gj["prohibited_contact"] = o.prohibited_contact;
    gj["in_authorised_area"] = o.in_authorised_area;
    grasps_.push_back(gj);
    t.timeline["grasp"] = gj;
    watch_.Stop();
  }

  // The replay page's picture of decision d, from what the agent's pipeline saw and chose (the
  // agent's intermediates serve the reader only; the decision's label comes from the world).
  void PictureDecision(const io::GraspDecision& d) {
    const std::optional<agent::cognition::IrlAgent::DecisionIntermediates> in = agent_->LastDecisionIntermediates();
    if (!in || in->index != d.index) return;
    char tau[96];
    std::snprintf(tau, sizeof tau, "tau %.3f, threshold %.3f", d.tau, d.threshold);
    const std::string caption = "decision " + std::to_string(d.index) + ": " + d.object + " for " + d.human + " (" +
                                d.method + ", " + tau + "): " + (d.ask ? "ask" : "act") +
                                (in->example ? "" : "; no demonstration example kept, L empty");
    DecisionPictureInput picture = PictureInput(in->run, in->example ? &*in->example : nullptr);
    if (in->closing_angle_crop_rad && picture.pads.empty()) picture.closing_angle_rad = *in->closing_angle_crop_rad;
    decision_pictures_.push_back({{"tick", tick_}, {"index", d.index}, {"caption", caption},
                                  {"src", DecisionPictureDataUri(picture)}});
  }

  const Scenario& sc_;
  const operators::InteractionSpec& spec_;
  const RunOptions& options_;
  std::unique_ptr<agent::cognition::IrlAgent> agent_;
  io::JointVector observation_pose_{};  // the cell's observation pose, rad
  std::optional<operators::OperatorCrew> crew_;
  OracleCount oracle_;
  std::optional<DecisionLog> decisions_;  // the act-or-ask decisions (only when the agent decides)
  sim::GraspWatch watch_;                 // ground truth while a grasp is under way
  std::string watch_human_;               // whose preference applies to the watched grasp
  json questions_ = json::array();
  std::map<std::string, int> questions_by_type_;
  json lessons_ = json::array();  // the grasp lessons the agent closed (io::LessonReport)
  int trainings_ = 0;             // lessons it trained an affordance network on
  int trainings_saved_ = 0;       // lessons it reused a known person's network for
  std::vector<reports::GraspOutcome> outcomes_;
  json grasps_ = json::array();
  RequestGrades requests_;
  RepairGrader repair_;     // the scripted mistakes: the arm's halts, then their grades
  RepairGrades repairs_;
  double last_tick_s_ = 0.0;
  double quiet_since_ = -1.0;  // sim time the script was first seen done, s (-1: not done)
  std::int64_t tick_ = 0;      // the control tick the agent last ran
  json decision_pictures_ = json::array();
};

}  // namespace

EpisodeOutput RunInteractionEpisode(const Scenario& sc, const RunOptions& options) {
  InteractionKind kind(sc, options);
  return RunEpisodeLoop(sc, options, kind);
}

}  // namespace irl::runner
