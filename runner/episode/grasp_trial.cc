#include "runner/episode/grasp_trial.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

#include "agent/agent.h"
#include "reports/grasp_metrics.h"
#include "runner/episode/cell_prior.h"
#include "sim/grasp_watch.h"
#include "sim/ground_truth.h"
#include "sim/io/seed.h"
#include "sim/state_edit.h"

namespace irl::runner {
namespace {

using nlohmann::json;

// As result.json (runner/episode/episode_support.h): values rounded to 1e-9.
double Round9(double v) { return std::round(v * 1e9) / 1e9; }

json GraspJson(const io::Grasp& g) {
  return {{"x", Round9(g.x)}, {"y", Round9(g.y)}, {"z", Round9(g.z)}, {"theta", Round9(g.theta)}};
}

// Pad-part contacts of the watch, by object id.
std::set<TrialContact> TrialContacts(const sim::World& world, const sim::GraspWatch& watch) {
  std::set<TrialContact> out;
  for (const sim::PadContact& c : watch.contacts()) out.insert({c.pad, world.objects()[c.object].id, c.part});
  return out;
}

PartPreference PreferenceFor(const sim::World& world, int object, const GraspTrialOptions& options) {
  const std::string& model = world.spec().objects[object].model.model;
  const auto it = options.preferences.find(model);
  if (it != options.preferences.end()) return it->second;
  PartPreference none;  // no preference: every part authorised
  for (const std::string& p : world.objects()[object].part_names) none.authorised.insert(p);
  return none;
}

// Ground truth at the end of the trial (after RefreshKinematics of the last observation).
void Evaluate(const sim::World& world, const sim::SimState& state, const sim::GraspWatch& watch,
              const GraspTrialOptions& options, GraspTrialResult* r) {
  const auto& objects = world.objects();
  const std::set<TrialContact> contacts = TrialContacts(world, watch);
  const std::vector<sim::PadContact> now = sim::PadContacts(world, state);
  int held = -1;
  double held_rise = 0.0;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const double rise = watch.Rise(world, state, static_cast<int>(o));
    bool touched = false;
    for (const sim::PadContact& c : now) touched = touched || c.object == static_cast<int>(o);
    if (sim::IsHeld(rise, touched) && (held < 0 || rise > held_rise)) {
      held = static_cast<int>(o);
      held_rise = rise;
    }
  }
  if (held >= 0) {
    r->held_object = objects[held].id;
    r->held_object_rise_m = held_rise;
    bool left = false, right = false;
    for (const sim::PadContact& c : now) {
      if (c.object != held) continue;
      left = left || c.pad == "left";
      right = right || c.pad == "right";
    }
    r->held_by_both_pads = left && right;
  }

  int subject = -1;
  if (!options.target_object.empty()) {
    subject = world.ObjectIndex(options.target_object);
  } else if (held >= 0) {
    subject = held;
  } else {
    // The first object (in world order) a pad touched.
    for (std::size_t o = 0; o < objects.size() && subject < 0; ++o) {
      for (const TrialContact& c : contacts) {
        if (c.object == objects[o].id) subject = static_cast<int>(o);
      }
    }
  }

  r->contacts.assign(contacts.begin(), contacts.end());
  // Prohibited contact: any pad on a prohibited part of any object.
  bool prohibited_any = false;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const PartPreference pref = PreferenceFor(world, static_cast<int>(o), options);
    for (const TrialContact& c : contacts) {
      if (c.object == objects[o].id && pref.prohibited.count(c.part)) prohibited_any = true;
    }
  }
  if (subject < 0) {
    // Nothing touched, nothing held: not in the authorised area.
    r->held = false;
    r->authorised_only = false;
    r->in_authorised_area = false;
    r->prohibited_contact = prohibited_any;
  } else {
    r->evaluated_object = objects[subject].id;
    r->evaluated_model = world.spec().objects[subject].model.model;
    reports::GraspObservation g;
    g.held = held == subject;
    for (const TrialContact& c : contacts) {
      if (c.object == r->evaluated_object) g.parts_touched.insert(c.part);
    }
    for (const sim::PadContact& c : now) {
      if (c.object == subject) g.final_parts.insert(c.part);
    }
    r->preference = PreferenceFor(world, subject, options);
    g.authorised = r->preference.authorised;
    g.prohibited = r->preference.prohibited;
    const reports::GraspOutcome outcome = reports::EvaluateGrasp(g);
    r->parts_touched = g.parts_touched;
    r->final_parts_touched = g.final_parts;
    r->caught_by_authorised_area = outcome.caught_by_authorised;
    r->held = outcome.held;
    r->authorised_only = outcome.authorised_only;
    r->in_authorised_area = outcome.in_authorised_area;
    r->prohibited_contact = outcome.prohibited_contact || prohibited_any;
  }
  r->wrong = !r->in_authorised_area || r->prohibited_contact;
}

}  // namespace

agent::GraspExecutorOptions AgentExecutorOptions(const sim::World& world, const sim::SimState& state,
                                                 std::uint64_t agent_seed) {
  // As agent::Agent's constructor.
  agent::GraspExecutorOptions options;
  options.table_z_B = CalibratedCellConfig(world, state, agent_seed).table_z_B;
  options.ik.seed = io::StreamSeed(agent_seed, "agent.ik.grasp");
  return options;
}

GraspTrialResult RunGraspTrial(const sim::World& world, sim::SimState& state, const io::Grasp& g_B,
                               const GraspTrialOptions& options) {
  if (!options.target_object.empty() && world.ObjectIndex(options.target_object) < 0) {
    throw std::invalid_argument("grasp trial: no object with id '" + options.target_object + "'");
  }
  std::unique_ptr<agent::geometry::RobotModel> owned;
  const agent::geometry::RobotModel* model = options.robot_model;
  if (!model) {
    owned = std::make_unique<agent::geometry::RobotModel>(options.urdf_path);
    model = owned.get();
  }
  if (options.start_at_observation_pose) {
    const io::JointVector q =
        options.observation_pose
            ? *options.observation_pose
            : agent::ObservationPose(*model, CalibratedCellConfig(world, state, options.agent_seed));
    // Arm at q with zero velocity and q commanded; gripper open and commanded open.
    sim::TeleportArm(world, state, q);
    sim::OpenGripper(world, state);
    sim::Forward(world, state);  // consistent derived quantities; qfrc_bias for the gravity feed-forward
  }
  agent::GraspExecutor executor(*model, options.executor ? *options.executor
                                                         : AgentExecutorOptions(world, state, options.agent_seed));

  GraspTrialResult r;
  r.requested_grasp = g_B;
  mjData* d = state.data();
  r.start_time_s = d->time;
  const std::int64_t start_tick = state.tick;
  const int start_warnings = state.physics_warnings;
  sim::RefreshKinematics(world, state);
  sim::GraspWatch watch;  // the trial is the grasp: watched from its start
  watch.Start(world, state);
  // The joint target being commanded now (the agent passes its last command).
  const io::JointVector current_target = sim::CommandedArm(world, state);

  const int steps_per_tick = world.spec().physics_steps_per_tick;
  bool started = false;
  double width_now = 0.0;
  for (;;) {
    sim::RefreshKinematics(world, state);
    io::Observation obs;
    obs.time_s = d->time;
    obs.tick = state.tick;
    obs.joints = sim::ReadJoints(world, state);
    width_now = obs.joints.gripper_width_m;
    if (!started) {
      executor.Start(g_B, obs, current_target);
      started = true;
    }
    const io::ArmCommand command = executor.Tick(obs);
    if (executor.Done()) {
      r.end_reason = executor.failure_reason().empty() ? "done" : "failed";
      break;
    }
    if (d->time - r.start_time_s >= options.max_sim_time_s - 1e-9) {
      r.end_reason = "time_limit";
      break;
    }
    sim::ApplyCommand(world, state, command);
    if (options.contacts_every_physics_step) {
      // The same physics as sim::StepTick, one step at a time.
      for (int i = 0; i < steps_per_tick && !state.diverged; ++i) {
        sim::Step(world, state, 1);
        watch.RecordContacts(world, state);
      }
      state.tick += 1;
    } else {
      sim::StepTick(world, state);
      watch.RecordContacts(world, state);
    }
    if (state.diverged) {
      r.end_reason = "physics_diverged";
      sim::RefreshKinematics(world, state);
      break;
    }
  }

  r.failure_reason = executor.failure_reason();
  r.executed_grasp = executor.executed_grasp();
  const std::optional<io::GraspReport> report = executor.Report();
  r.sensed_success = report && report->sensed_success;
  r.sensed_width_m = report ? report->sensed_width_m : width_now;
  Evaluate(world, state, watch, options, &r);
  r.sim_time_s = d->time - r.start_time_s;
  r.ticks = state.tick - start_tick;
  r.physics_warnings = state.physics_warnings - start_warnings;
  return r;
}

GraspTrialResult CounterfactualGrasp(const sim::World& world, const sim::SimState& state,
                                     const io::Grasp& g_B, const GraspTrialOptions& options) {
  const std::unique_ptr<sim::SimState> copy = state.Clone(world);
  return RunGraspTrial(world, *copy, g_B, options);
}

json GraspTrialJson(const GraspTrialResult& r) {
  json contacts = json::array();
  for (const TrialContact& c : r.contacts) {
    contacts.push_back({{"pad", c.pad}, {"object", c.object}, {"part", c.part}});
  }
  const auto strings = [](const std::set<std::string>& s) {
    return json(std::vector<std::string>(s.begin(), s.end()));
  };
  return {{"end_reason", r.end_reason},
          {"failure_reason", r.failure_reason},
          {"requested_grasp_B", GraspJson(r.requested_grasp)},
          {"executed_grasp_B", GraspJson(r.executed_grasp)},
          {"agent_sensed_success", r.sensed_success},
          {"agent_sensed_width_m", Round9(r.sensed_width_m)},
          {"held_object", r.held_object.empty() ? json(nullptr) : json(r.held_object)},
          {"held_object_rise_m", Round9(r.held_object_rise_m)},
          {"held_by_both_pads", r.held_by_both_pads},
          {"object", r.evaluated_object.empty() ? json(nullptr) : json(r.evaluated_object)},
          {"model", r.evaluated_model.empty() ? json(nullptr) : json(r.evaluated_model)},
          {"parts_touched", strings(r.parts_touched)},
          {"final_parts_touched", strings(r.final_parts_touched)},
          {"contacts", contacts},
          {"authorised", strings(r.preference.authorised)},
          {"prohibited", strings(r.preference.prohibited)},
          {"held", r.held},
          {"authorised_contact_only", r.authorised_only},
          {"prohibited_contact", r.prohibited_contact},
          {"in_authorised_area", r.in_authorised_area},
          {"caught_by_authorised_area", r.caught_by_authorised_area},
          {"wrong", r.wrong},
          {"start_time_s", Round9(r.start_time_s)},
          {"sim_time_s", Round9(r.sim_time_s)},
          {"ticks", r.ticks},
          {"physics_warnings", r.physics_warnings}};
}

}  // namespace irl::runner
