#include "runner/episode/pick_by_part_episode.h"

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "agent/agent.h"
#include "operators/scripted_operator.h"
#include "reports/grasp_metrics.h"
#include "runner/episode/cell_prior.h"
#include "runner/episode/episode_loop.h"
#include "runner/episode/episode_support.h"
#include "sim/grasp_watch.h"
#include "sim/io/seed.h"
#include "sim/world.h"

namespace irl::runner {
namespace {
using nlohmann::json;

class PickByPartKind : public EpisodeKind {
 public:
  explicit PickByPartKind(const Scenario& sc, const RunOptions& options)
      : sc_(sc), options_(options), op_("operator_1", {sc.task.object_id, sc.task.part, sc.task.instruct_at_s}) {}

  void Setup(const sim::World& world, sim::SimState& state) override {
    agent_ = std::make_unique<agent::Agent>(
        CalibratedCellConfig(world, state, io::StreamSeed(sc_.seed, "agent"), options_.assets_dir));
    target_ = world.ObjectIndex(sc_.task.object_id);
  }

  // Every camera the scenario's render key names, every tick.
  CameraSchedule Cameras() const override { return {}; }

  io::AgentOutput TickAgent(const io::Observation& obs, const io::Heard& heard) override {
    return agent_->Tick(obs, heard);
  }

  std::string CurrentOperator() const override { return "operator_1"; }

  KindTickResult OnTick(KindTick& t) override {
    KindTickResult r;
    op_.Hear(t.out.speech);
    // The operator acts (it only reads the state); ground truth is watched for the metric.
    r.heard_next = op_.Tick(t.now_s, t.world, t.state);
    if (!r.heard_next.instructions.empty() && target_ >= 0) {
      // The grasp is watched from the instruction on (sim/grasp_watch.h says why not later).
      watch_.Start(t.world, t.state);
      t.timeline["instruction"] = {{"object", sc_.task.object_id}, {"part", sc_.task.part},
                                   {"grasp_B", GraspJson(op_.given_grasp())},
                                   {"part_width_m", Round9(op_.part_width_m())}};
    }
    for (const io::GraspReport& report : t.out.grasp_reports) Grade(t, report);
    if (t.out.done) {
      agent_done_ = true;
      r.end_reason = "agent_done";
    }
    return r;
  }

  void AfterStep(const sim::World& world, const sim::SimState& state) override { watch_.RecordContacts(world, state); }

  json Metrics(const LoopEnd& end) override {
    const reports::GraspRates rates = reports::Rates(outcomes_);
    bool success = agent_done_ && !end.state.diverged && !outcomes_.empty();
    for (const auto& o : outcomes_) success = success && o.in_authorised_area && !o.prohibited_contact;
    return {
        {"success", success},
        {"questions_asked", 0},
        {"questions_oracle_min", 0},
        {"grasp_attempts", rates.attempts},
        {"grasp_in_authorised_rate", OptionalJson(rates.in_authorised_rate)},
        {"prohibited_contact_rate", OptionalJson(rates.prohibited_contact_rate)},
        {"handover_max_error_m", nullptr},
    };
  }

  void Finish(const LoopEnd& /*end*/, EpisodeOutput* out) override { out->result["grasps"] = grasps_; }

 private:
  // Ground truth at the moment the agent judges its own grasp.
  void Grade(KindTick& t, const io::GraspReport& r) {
    reports::GraspObservation g;
    const double rise = watch_.Rise(t.world, t.state, target_);
    g.held = watch_.Held(t.world, t.state, target_);
    g.parts_touched = watch_.PartsTouched(target_);
    g.authorised.insert(sc_.task.authorised.begin(), sc_.task.authorised.end());
    g.prohibited.insert(sc_.task.prohibited.begin(), sc_.task.prohibited.end());
    const reports::GraspOutcome o = reports::EvaluateGrasp(g);
    outcomes_.push_back(o);
    json gj = {{"object", sc_.task.object_id}, {"model", t.world.spec().objects[target_].model.model},
               {"target_part", sc_.task.part}, {"grasp_B", GraspJson(r.grasp)},
               {"held", o.held}, {"object_rise_m", Round9(rise)},
               {"parts_touched", json(std::vector<std::string>(g.parts_touched.begin(), g.parts_touched.end()))},
               {"authorised", sc_.task.authorised}, {"prohibited", sc_.task.prohibited},
               {"authorised_contact_only", o.authorised_only},
               {"prohibited_contact", o.prohibited_contact},
               {"in_authorised_area", o.in_authorised_area},
               {"agent_sensed_success", r.sensed_success},
               {"agent_sensed_width_m", Round9(r.sensed_width_m)},
               {"time_s", Round9(t.now_s)}};
    grasps_.push_back(gj);
    t.timeline["grasp"] = gj;
    watch_.Stop();
  }

  const Scenario& sc_;
  const RunOptions& options_;
  operators::ScriptedOperator op_;
  std::unique_ptr<agent::Agent> agent_;
  int target_ = -1;
  sim::GraspWatch watch_;  // ground truth for the metric while a grasp is under way
  std::vector<reports::GraspOutcome> outcomes_;
  json grasps_ = json::array();
  bool agent_done_ = false;
};

}  // namespace

EpisodeOutput RunPickByPartEpisode(const Scenario& sc, const RunOptions& options) {
  PickByPartKind kind(sc, options);
  return RunEpisodeLoop(sc, options, kind);
}

}  // namespace irl::runner
