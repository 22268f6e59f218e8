// Grasp trials: the testbench's measuring instrument for the grasping tables and the trust
// protocol.
//
// The outcome of a grasp g = (x, y, z, theta) in the robot base frame B on the world as it is
// now: the agent's own GraspExecutor (approach, descend, close, lift 5 cm, hold) runs in closed
// loop on joint observations only (observation -> executor.Tick -> ApplyCommand -> StepTick,
// simulated time from the state; no rendering), and ground truth judges the result with the
// metric of DESIGN.md §6 (reports::EvaluateGrasp):
//   held               sim::IsHeld: the evaluated object rose >= sim::kHeldMinRiseM since the
//                      trial started and a finger pad touches it when the executor reports
//                      (the grasp watch of sim/grasp_watch.h, as in the episode loop)
//   authorised_only    every pad contact with it during the trial lay on an authorised part
//   prohibited_contact any pad contact, with any object, on a part its preference prohibits
//   in_authorised_area held && authorised_only
//   wrong              !in_authorised_area || prohibited_contact (the trust decisions' label)
//   caught_by_authorised_area  the thesis's rule: held, and the pads touch it at the end on
//                      authorised parts only (transient contacts on the way do not count)
//
// CounterfactualGrasp runs the same on a copy of the state (SimState::Clone): it labels a
// decision the agent declined (DESIGN.md §6, trust decisions) and leaves the real episode
// bit-identical. The outcome depends only on the state, the grasp and the options: the
// executor's IK streams are seeded from options.agent_seed, nothing else is random.
// Frames: B = robot base, W = MuJoCo world; metres, radians, simulated seconds.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/motion/grasp_executor.h"
#include "agent/geometry/robot_model.h"
#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::runner {

// A person's grasp preference for one object model (part names of that model).
struct PartPreference {
  std::set<std::string> authorised;  // pad contact allowed
  std::set<std::string> prohibited;  // no pad may touch
};

struct GraspTrialOptions {
  // The agent's kinematic model (non-owning; must outlive the call). If null, it is read from
  // urdf_path on every call (assets/robot/ur10e.urdf; ~ms, see scripts/bench.sh).
  const agent::geometry::RobotModel* robot_model = nullptr;
  std::string urdf_path;
  // The agent's AgentConfig::seed: seeds the IK streams "agent.ik.grasp" and
  // "agent.ik.observation_pose" exactly as agent::Agent does (episode: StreamSeed(seed, "agent")).
  std::uint64_t agent_seed = 0;
  // The executor's options; nullopt = the agent's own (AgentExecutorOptions below).
  std::optional<agent::GraspExecutorOptions> executor;

  // Start from the agent's observation pose: the arm joints of the trial state are set to it
  // with zero velocity and the gripper open (command and fingers), then mj_forward. Objects
  // are left where they are. Applies to RunGraspTrial too (it then changes the given state).
  bool start_at_observation_pose = true;
  // The observation pose; nullopt = agent::ObservationPose for this cell, configured as
  // runner/episode/pick_by_part_episode.cc configures the agent (table height and workspace
  // centre in B).
  std::optional<io::JointVector> observation_pose;

  // Simulated time the trial may take from its start; then it ends with "time_limit".
  double max_sim_time_s = 30.0;
  // Record pad contacts after every physics step (true) or after every control tick only, as
  // the episode loop does (false; runner/episode/episode_loop.cc). The physics is the same
  // either way.
  bool contacts_every_physics_step = true;

  // The person's preference per object model name (ObjectModel::model). A model without an
  // entry has no preference: every part authorised, none prohibited.
  std::map<std::string, PartPreference> preferences;
  // The object the decision is about (an ObjectIds::id); empty = whichever object is held
  // (else the first object a pad touched). If set, holding another object is not "held".
  std::string target_object;
};

// One pad-part contact seen during the trial.
struct TrialContact {
  std::string pad;     // "left" or "right"
  std::string object;  // ObjectIds::id
  std::string part;
  bool operator<(const TrialContact& o) const {
    return std::tie(pad, object, part) < std::tie(o.pad, o.object, o.part);
  }
  bool operator==(const TrialContact& o) const {
    return pad == o.pad && object == o.object && part == o.part;
  }
};

struct GraspTrialResult {
  // How the trial ended: "done" (executor finished its hold), "failed" (executor failure, see
  // failure_reason), "time_limit", "physics_diverged".
  std::string end_reason;
  std::string failure_reason;    // the executor's failure reason; empty unless "failed"
  io::Grasp requested_grasp;     // g_B as given
  io::Grasp executed_grasp;      // z clamped above the table, theta of the jaw direction used
  bool sensed_success = false;   // the agent's own judgement (gripper width after the lift)
  double sensed_width_m = 0.0;   // gripper width when the trial ended, m

  // Ground truth.
  std::string held_object;       // id of the object lifted and touched by a pad; empty if none
  double held_object_rise_m = 0.0;
  bool held_by_both_pads = false;  // both pads touched the held object at the end
  std::string evaluated_object;  // the object the outcome is about (see target_object)
  std::string evaluated_model;
  std::set<std::string> parts_touched;  // parts of evaluated_object any pad touched
  std::set<std::string> final_parts_touched;  // parts of evaluated_object a pad touches at the end
  std::vector<TrialContact> contacts;   // every pad-part contact of the trial, sorted, unique
  PartPreference preference;            // applied to evaluated_object
  bool held = false;
  bool authorised_only = false;
  bool prohibited_contact = false;
  bool in_authorised_area = false;
  bool caught_by_authorised_area = false;
  bool wrong = true;

  double start_time_s = 0.0;     // state time when the trial started
  double sim_time_s = 0.0;       // simulated time the trial took
  std::int64_t ticks = 0;        // control ticks stepped
  int physics_warnings = 0;      // MuJoCo warnings raised during the trial
};

// The executor options agent::Agent uses in this cell: table height in B from the world (a
// calibrated cell) and the IK stream StreamSeed(agent_seed, "agent.ik.grasp").
agent::GraspExecutorOptions AgentExecutorOptions(const sim::World& world, const sim::SimState& state,
                                                 std::uint64_t agent_seed);

// Runs the trial on `state` (it advances: time, tick, counters). Throws std::runtime_error if
// the robot model cannot be read or the observation pose is unreachable, std::invalid_argument
// if target_object names no object.
GraspTrialResult RunGraspTrial(const sim::World& world, sim::SimState& state, const io::Grasp& g_B,
                               const GraspTrialOptions& options);

// The same on a copy of `state`; `state` is not touched.
GraspTrialResult CounterfactualGrasp(const sim::World& world, const sim::SimState& state,
                                     const io::Grasp& g_B, const GraspTrialOptions& options);

// The result as JSON (values rounded to 1e-9 like result.json).
nlohmann::json GraspTrialJson(const GraspTrialResult& r);

}  // namespace irl::runner
