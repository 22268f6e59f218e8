// The building blocks of a protocol cell (runner/protocols/protocol.h), shared by the grasping tables
// (runner/protocols/protocol.cc) and the trust protocol (runner/protocols/protocol_trust.cc): the cell's world with
// the arm at the agent's observation pose, the person's demonstrations, the agent's grasp on a
// frame, one executed and judged attempt, and object footprints for layouts.
//
// Frames: K = workspace frame (sim/world_spec.h), B = robot base, W = MuJoCo world. Metres,
// radians in code.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "agent/agent.h"
#include "agent/learning/affordance_learner.h"
#include "agent/learning/grasp_pipeline.h"
#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "runner/episode/grasp_trial.h"
#include "runner/input/object_library.h"
#include "runner/protocols/protocol.h"
#include "runner/wall_clock.h"
#include "sim/ground_truth.h"
#include "sim/renderer.h"
#include "sim/state_edit.h"
#include "sim/world.h"

namespace irl::runner::protocol_detail {

using json = nlohmann::json;
namespace learning = agent::learning;

inline constexpr double kPi = 3.14159265358979323846;

std::string Join(const std::vector<std::string>& v, const char* sep);
// "81% (29/36)"; "n/a" when n = 0.
std::string Percent(int k, int n);
// k / n rounded to 1e-9, null when n = 0.
json RateJson(int k, int n);

// The stream key of a person's preference on a model: the same demonstrations (and the same
// trained model) wherever the same preference is shown, whatever the protocol file or variant.
std::string AreaKey(const ProtocolArea& a);
PartPreference Preference(const ProtocolArea& a);

// One world of a cell: its objects (ids), state and wrist renderer, the arm held at the agent's
// observation pose. Objects not in use are parked on the floor out of every camera's view.
class Cell {
 public:
  Cell(const Protocol& p, const ProtocolRunOptions& opt, const agent::geometry::RobotModel& robot,
       const std::vector<std::pair<std::string, std::string>>& objects /* id, model */, std::uint64_t agent_seed)
      : protocol_(p), robot_(robot), agent_seed_(agent_seed) {
    const ObjectLibrary lib(opt.assets_dir + "/objects");
    sim::WorldSpec spec;
    spec.robot_mjcf_path = opt.assets_dir + "/robot/ur10e_2f85.xml";
    for (std::size_t i = 0; i < objects.size(); ++i) {
      sim::ObjectInstance o;
      o.id = objects[i].first;
      o.model = lib.Load(objects[i].second);
      o.x = 0.0;
      o.y = 0.4 * static_cast<double>(i);  // compile-time only: parked before any step
      spec.objects.push_back(o);
    }
    spec.seed = p.seed;
    world_ = sim::World::Create(spec);
    state_ = std::make_unique<sim::SimState>(*world_);
    renderer_ = std::make_unique<sim::Renderer>(*world_);
    // The agent's configuration of a calibrated cell (as runner/episode/grasp_trial.cc): table height
    // and workspace centre in B.
    const Eigen::Isometry3d X_WB = sim::BaseInWorld(*world_, *state_);
    const Eigen::Vector3d centre_B =
        X_WB.inverse() * Eigen::Vector3d(sim::kWorkspaceCentreX, sim::kWorkspaceCentreY, sim::kTableTopZ);
    config_.table_z_B = centre_B.z();
    config_.workspace_centre_B = centre_B;
    config_.seed = agent_seed;
    q_observation_ = agent::ObservationPose(robot_, config_);
    for (std::size_t i = 0; i < objects.size(); ++i) Park(static_cast<int>(i));
    TeleportArm();
    sim::Forward(*world_, *state_);
  }

  const sim::World& world() const { return *world_; }
  sim::SimState& state() { return *state_; }
  const agent::AgentConfig& config() const { return config_; }
  const Protocol& protocol() const { return protocol_; }

  void Park(int object) {
    SetObject(object, Eigen::Vector3d(sim::kWorkspaceCentreX, 2.0 + 0.4 * object, 0.001), 0.0);
  }
  // Object origin at K (x, y) on the table top, rotated by yaw about z.
  void Place(int object, const ProtocolPose& pose) {
    SetObject(object,
              Eigen::Vector3d(sim::kWorkspaceCentreX + pose.x, sim::kWorkspaceCentreY + pose.y,
                              sim::kTableTopZ + 0.001),
              pose.yaw_deg * kPi / 180.0);
  }
  bool OnTable(int object) const {
    const sim::FreePose q = sim::ObjectPose(*world_, *state_, object);
    return q[2] > sim::kTableTopZ - 0.05 && std::abs(q[0] - sim::kWorkspaceCentreX) < 0.4 && std::abs(q[1]) < 0.4;
  }

  // The arm at the observation pose (teleported, zero velocity, gripper open), then the
  // objects settle for settle_s with the arm holding that pose.
  void Settle() {
    TeleportArm();
    sim::Forward(*world_, *state_);
    const int ticks = static_cast<int>(std::lround(protocol_.settle_s / 0.02));
    for (int i = 0; i < ticks; ++i) sim::StepTick(*world_, *state_);
    sim::RefreshKinematics(*world_, *state_);
  }

  // The wrist frame and the camera pose the AGENT computes (its FK of its joint readings).
  io::RgbdFrame Render(Eigen::Isometry3d* X_BC) {
    sim::RefreshKinematics(*world_, *state_);
    *X_BC = agent::geometry::ForwardKinematics(robot_, sim::ReadJoints(*world_, *state_).position, agent::geometry::Frame::kWristCamera);
    return renderer_->Render(*state_, world_->wrist_camera(), "wrist");
  }

  void ShowMarkers(const Eigen::Vector3d& thumb_W, const Eigen::Vector3d& index_W) {
    sim::SetMocapPose(*world_, *state_, sim::kThumbMarkerBody, thumb_W, Eigen::Quaterniond::Identity());
    sim::SetMocapPose(*world_, *state_, sim::kIndexMarkerBody, index_W, Eigen::Quaterniond::Identity());
  }
  void ParkMarkers() {
    sim::ParkMocap(*world_, *state_, sim::kThumbMarkerBody);
    sim::ParkMocap(*world_, *state_, sim::kIndexMarkerBody);
  }

  GraspTrialOptions TrialOptions() const {
    GraspTrialOptions o;
    o.robot_model = &robot_;
    o.agent_seed = agent_seed_;
    o.observation_pose = q_observation_;
    return o;
  }

 private:
  void SetObject(int object, const Eigen::Vector3d& p_W, double yaw) {
    sim::PlaceObject(*world_, *state_, object, sim::YawPose(p_W, yaw));
  }
  // The arm at the observation pose at rest and commanded there; the gripper open.
  void TeleportArm() {
    sim::TeleportArm(*world_, *state_, q_observation_);
    sim::OpenGripper(*world_, *state_);
  }

  const Protocol& protocol_;
  const agent::geometry::RobotModel& robot_;
  std::uint64_t agent_seed_;
  std::unique_ptr<const sim::World> world_;
  std::unique_ptr<sim::SimState> state_;
  std::unique_ptr<sim::Renderer> renderer_;
  agent::AgentConfig config_;
  io::JointVector q_observation_{};
};

learning::ShapeOptions ShapeOpts(const Cell& c);

struct DemoStats {
  int shown = 0;     // gestures the person made
  int detected = 0;  // gestures whose two markers the agent found
  // The agent's width of each detected authorised pinch (learning::PinchWidth, m), for the chord
  // rules of its gripper-aware grasps (GripperGraspOptions::pinch_widths_m).
  std::vector<double> authorised_widths_m;
  // The closing line of each detected authorised pinch relative to the object's major axis
  // (learning::PinchOnShapeAxis, rad), for the axis term (GripperGraspOptions::pinch_axis_angles_rad).
  std::vector<double> authorised_axis_angles_rad;
  // Where along the object's major axis each was (learning::PinchOnShapeAxis), for the position
  // term (GripperGraspOptions::pinch_axis_positions).
  std::vector<double> authorised_axis_positions;
};

// Demonstrations of `area` on object `object` of the cell at the protocol's first `n`
// demonstration poses: the person pinches each authorised part, then each prohibited part
// (one gesture each, rendered and detected one at a time); the agent detects the markers, then
// builds the shape from a marker-free frame and the label map. With prohibited_areas false,
// -1 is replaced by 0 afterwards (the same data, thesis 4.3.3-III). Other objects are parked.
std::vector<learning::TrainingExample> Demonstrate(Cell& cell, const Protocol& p, int object,
                                                   const ProtocolArea& area, int n, bool prohibited_areas,
                                                   std::vector<std::string>* notes, DemoStats* stats);

// What one grasp attempt did, for result.json.
struct Attempt {
  json j;
  bool in_authorised = false;
  bool prohibited = false;
  bool caught = false;  // the thesis's rule (GraspTrialResult::caught_by_authorised_area)
  bool sensed_success = false;  // the agent's own check (GraspTrialResult::sensed_success); not in j
  int warnings = 0;
  std::string failure_kind;  // empty on success (the strict rule)
};

// The failure kind of a judged trial ("" on success), e.g. "not held (no pad touched the object)".
std::string FailureKind(const GraspTrialResult& r, const PartPreference& pref);

// Executes grasp g (pixel gp) with RunGraspTrial on the cell's state, judged against `prefs`
// for object id `target`; an invalid gp (no object pixel) is a failure without a trial.
Attempt Execute(Cell& cell, const learning::GraspPixel& gp, const io::Grasp& g, const std::string& target,
                const std::map<std::string, PartPreference>& prefs);

// A cell's summary (metrics.cells entry) from its attempts.
struct CellTally {
  int n = 0, ok = 0, prohibited = 0, warnings = 0;
  int caught = 0;  // the thesis's rule
  std::map<std::string, int> failures;
  void Add(const Attempt& a) {
    ++n;
    ok += a.in_authorised && !a.prohibited;
    prohibited += a.prohibited;
    caught += a.caught;
    warnings += a.warnings;
    if (!a.failure_kind.empty()) ++failures[a.failure_kind];
  }
  std::string FailureSummary() const {
    std::string s;
    for (const auto& [k, c] : failures) s += (s.empty() ? "" : "; ") + std::to_string(c) + " x " + k;
    return s;
  }
};

learning::TrainOptions TrainOpts(const Protocol& p, const ProtocolRunOptions& opt, bool weighted, std::uint64_t seed);

// What running a cell gives, before it becomes a part.
struct CellRun {
  CellTally tally;
  json attempts = json::array();
  std::vector<std::string> notes;
  json extra = json::object();
  double train_s = 0.0;  // wall
  // With training.seeds: one record per training seed, and its success rate.
  json seeds = json::array();
  std::vector<double> seed_rates;
  json pictures = json::array();  // for report.html only (cell_pictures.h)
};

// The training seeds of a cell (ProtocolTraining::seeds), from the stream
// "protocol.train.<area_key>.<suffix>.seed<s>", which does not depend on the number of
// demonstrations; without seeds in the file, the one seed "protocol.train.<area_key>.<legacy_suffix>".
std::vector<std::uint64_t> TrainSeeds(const Protocol& p, const std::string& area_key, const std::string& legacy_suffix,
                                      const std::string& suffix);

// Records training seed s of a cell (its tally over every evaluation) when the file gives seeds.
void AddSeed(const Protocol& p, int s, const CellTally& t, const learning::TrainReport& rep, CellRun* r);

// A clutter group (table 4.6): several objects on the table, cleared one by one, per training seed.
CellRun RunClutterCell(const Protocol& p, const ProtocolRunOptions& opt, const agent::geometry::RobotModel& robot,
                       std::uint64_t agent_seed, const ClutterGroup& g);

// The agent's grasp pipeline of a cell: the table height, the protocol's grasp rule and the
// widths and axis angles of the demonstrated authorised pinches (DemoStats; none: no chord or
// axis rules).
learning::GraspPipelineOptions PipelineOpts(const Cell& cell, const DemoStats& demos = {});

// The agent's grasp on a frame (the one grasp pipeline with PipelineOpts): the shape around
// `centre` (none: all object pixels), the map, the protocol's rule; g is set when the pixel is valid.
// run (may be null): the pipeline's intermediates, for the report's pictures.
learning::GraspPixel PredictGrasp(const Cell& cell, const learning::AffordanceModel& model,
                                  const DemoStats& demos,
                                  const io::RgbdFrame& frame,
                                  const Eigen::Isometry3d& X_BC, const std::optional<Eigen::Vector2d>& centre,
                                  io::Grasp* g, learning::PipelineGrasp* run = nullptr);

// Horizontal footprint of a model in its own frame: the segment [x0, x1] on its x axis and a
// half-width w (a capsule containing every part's footprint), from the compiled geoms.
struct Footprint {
  double x0 = 0, x1 = 0, w = 0;
};

Footprint MeasureFootprint(Cell& cell, int object);

struct Segment {
  Eigen::Vector2d a, b;
  double w;
};

// The capsule of footprint f placed at pose (K, m).
Segment PlacedSegment(const Footprint& f, const ProtocolPose& pose);
// Distance between two segments (0 when they cross), m.
double SegmentDistance(const Segment& s, const Segment& t);
// Whether the capsule lies inside the workspace square.
bool InWorkspace(const Segment& s);

// A layout of the group's members: spaced (every pair of capsules at least min_gap apart) or
// touching (side by side along their common y axis, 0.5 mm apart at their widest).
std::vector<ProtocolPose> Layout(const ClutterGroup& g, const std::vector<Footprint>& fp, std::mt19937_64& rng);

}  // namespace irl::runner::protocol_detail
