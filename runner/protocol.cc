#include "runner/protocol.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "agent/agent.h"
#include "agent/learning/affordance_learner.h"
#include "agent/motion/kinematics.h"
#include "agent/motion/robot_model.h"
#include "agent/perception/fingertip_detector.h"
#include "agent/perception/proto_object_detector.h"
#include "operators/pinch.h"
#include "runner/episode_support.h"
#include "runner/grasp_trial.h"
#include "runner/object_library.h"
#include "sim/ground_truth.h"
#include "sim/hash.h"
#include "sim/io/seed.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace irl::runner {
namespace {

using nlohmann::json;
namespace learning = agent::learning;

constexpr double kPi = 3.14159265358979323846;

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string Percent(int k, int n) {
  if (n == 0) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.0f%% (%d/%d)", 100.0 * k / n, k, n);
  return buf;
}

json RateJson(int k, int n) { return n == 0 ? json(nullptr) : json(Round9(static_cast<double>(k) / n)); }

// The stream key of a person's preference on a model: the same demonstrations (and the same
// trained model) wherever the same preference is shown, whatever the protocol file or variant.
std::string AreaKey(const ProtocolArea& a) {
  return a.model + "+" + Join(a.authorised, ",") + "-" + Join(a.prohibited, ",");
}

PartPreference Preference(const ProtocolArea& a) {
  return {std::set<std::string>(a.authorised.begin(), a.authorised.end()),
          std::set<std::string>(a.prohibited.begin(), a.prohibited.end())};
}

// One world of a cell: its objects (ids), state and wrist renderer, the arm held at the agent's
// observation pose. Objects not in use are parked on the floor out of every camera's view.
class Cell {
 public:
  Cell(const Protocol& p, const ProtocolRunOptions& opt, const agent::RobotModel& robot,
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
    // The agent's configuration of a calibrated cell (as runner/grasp_trial.cc): table height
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
    mj_forward(world_->model(), state_->data());
  }

  const sim::World& world() const { return *world_; }
  sim::SimState& state() { return *state_; }
  const agent::AgentConfig& config() const { return config_; }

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
    const double* q = state_->data()->qpos + world_->objects()[object].qpos_adr;
    return q[2] > sim::kTableTopZ - 0.05 && std::abs(q[0] - sim::kWorkspaceCentreX) < 0.4 && std::abs(q[1]) < 0.4;
  }

  // The arm at the observation pose (teleported, zero velocity, gripper open), then the
  // objects settle for settle_s with the arm holding that pose.
  void Settle() {
    TeleportArm();
    mj_forward(world_->model(), state_->data());
    const int ticks = static_cast<int>(std::lround(protocol_.settle_s / 0.02));
    for (int i = 0; i < ticks; ++i) sim::StepTick(*world_, *state_);
    sim::RefreshKinematics(*world_, *state_);
  }

  // The wrist frame and the camera pose the AGENT computes (its FK of its joint readings).
  io::RgbdFrame Render(Eigen::Isometry3d* X_BC) {
    sim::RefreshKinematics(*world_, *state_);
    *X_BC = agent::ForwardKinematics(robot_, sim::ReadJoints(*world_, *state_).position, agent::Frame::kWristCamera);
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
    const sim::ObjectIds& ids = world_->objects()[object];
    mjData* d = state_->data();
    double* q = d->qpos + ids.qpos_adr;
    q[0] = p_W.x();
    q[1] = p_W.y();
    q[2] = p_W.z();
    q[3] = std::cos(yaw / 2);
    q[4] = 0.0;
    q[5] = 0.0;
    q[6] = std::sin(yaw / 2);
    const int jnt = world_->model()->body_jntadr[ids.body];
    const int dof = world_->model()->jnt_dofadr[jnt];
    for (int k = 0; k < 6; ++k) d->qvel[dof + k] = 0.0;
  }
  void TeleportArm() {
    const mjModel* m = world_->model();
    mjData* d = state_->data();
    for (int j = 0; j < io::kArmDof; ++j) {
      const int a = world_->arm_actuators()[j];
      d->qpos[world_->arm_qpos_adr()[j]] = q_observation_[j];
      d->qvel[world_->arm_dof_adr()[j]] = 0.0;
      d->ctrl[a] = std::clamp(q_observation_[j], m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    }
    d->ctrl[world_->gripper_actuator()] = 0.0;
    for (int j = 0; j < m->njnt; ++j) {
      const int adr = m->jnt_qposadr[j];
      if (adr == world_->left_finger_qpos_adr() || adr == world_->right_finger_qpos_adr()) {
        d->qpos[adr] = 0.0;
        d->qvel[m->jnt_dofadr[j]] = 0.0;
      }
    }
  }

  const Protocol& protocol_;
  const agent::RobotModel& robot_;
  std::uint64_t agent_seed_;
  std::unique_ptr<const sim::World> world_;
  std::unique_ptr<sim::SimState> state_;
  std::unique_ptr<sim::Renderer> renderer_;
  agent::AgentConfig config_;
  io::JointVector q_observation_{};
};

learning::ShapeOptions ShapeOpts(const Cell& c) {
  learning::ShapeOptions so;
  so.table_z_B = c.config().table_z_B;
  return so;
}

struct DemoStats {
  int shown = 0;     // gestures the person made
  int detected = 0;  // gestures whose two markers the agent found
};

// Demonstrations of `area` on object `object` of the cell at the protocol's first `n`
// demonstration poses: the person pinches each authorised part, then each prohibited part
// (one gesture each, rendered and detected one at a time); the agent detects the markers, then
// builds the shape from a marker-free frame and the label map. With prohibited_areas false,
// -1 is replaced by 0 afterwards (the same data, thesis 4.3.3-III). Other objects are parked.
std::vector<learning::TrainingExample> Demonstrate(Cell& cell, const Protocol& p, int object,
                                                   const ProtocolArea& area, int n, bool prohibited_areas,
                                                   std::vector<std::string>* notes, DemoStats* stats) {
  std::vector<learning::TrainingExample> out;
  for (std::size_t o = 0; o < cell.world().objects().size(); ++o) cell.Park(static_cast<int>(o));
  for (int i = 0; i < n; ++i) {
    cell.Place(object, p.demonstration_poses[i]);
    cell.Settle();
    std::mt19937_64 rng(io::StreamSeed(p.seed, "protocol.demo." + AreaKey(area) + "." + std::to_string(i)));
    std::normal_distribution<double> noise(0.0, 0.0015);
    const auto jitter = [&] {
      const double x = noise(rng), y = noise(rng), z = noise(rng);
      return Eigen::Vector3d(x, y, 0.3 * z);
    };
    std::vector<learning::FingertipGesture> gestures;
    std::vector<std::pair<std::string, bool>> shown;
    for (const std::string& part : area.authorised) shown.push_back({part, true});
    for (const std::string& part : area.prohibited) shown.push_back({part, false});
    Eigen::Isometry3d X_BC;
    for (const auto& [part, authorised] : shown) {
      Eigen::Vector3d thumb_W, index_W;
      if (!operators::PinchPoints(cell.world(), cell.state(), object, part, jitter, &thumb_W, &index_W)) {
        throw std::runtime_error("no part " + part);
      }
      cell.ShowMarkers(thumb_W, index_W);
      const io::RgbdFrame frame = cell.Render(&X_BC);
      const agent::perception::Fingertips f = agent::perception::DetectFingertips(frame, X_BC);
      ++stats->shown;
      if (f.thumb.visible && f.index.visible) {
        ++stats->detected;
        gestures.push_back(learning::GestureFromBase(f.thumb.p_B, f.index.p_B, authorised, frame.intrinsics, X_BC));
      } else {
        notes->push_back("demonstration " + std::to_string(i + 1) + " on " + area.model + ": the agent did not see " +
                         (f.thumb.visible ? "the index" : f.index.visible ? "the thumb" : "either") +
                         " marker of the gesture on `" + part + "`; that gesture is not in the label map");
      }
    }
    cell.ParkMarkers();
    const io::RgbdFrame frame = cell.Render(&X_BC);
    learning::TrainingExample ex;
    ex.shape = learning::ShapeFromDepth(frame, X_BC, ShapeOpts(cell));
    ex.labels = learning::MakeLabelMap(ex.shape, gestures);
    if (!prohibited_areas) {
      for (std::int8_t& l : ex.labels.labels) l = l < 0 ? 0 : l;
    }
    out.push_back(std::move(ex));
  }
  cell.Park(object);
  return out;
}

// What one grasp attempt did, for result.json.
struct Attempt {
  json j;
  bool in_authorised = false;
  bool prohibited = false;
  int warnings = 0;
  std::string failure_kind;  // empty on success
};

std::string FailureKind(const GraspTrialResult& r, const PartPreference& pref) {
  if (r.in_authorised_area && !r.prohibited_contact) return "";
  std::vector<std::string> bad;
  for (const std::string& part : r.parts_touched) {
    if (!pref.authorised.count(part)) bad.push_back(part);
  }
  if (r.prohibited_contact) return "touched a prohibited part (" + Join(bad, ", ") + ")";
  if (!r.held) {
    if (r.end_reason == "failed") return "not held (executor: " + r.failure_reason + ")";
    if (r.parts_touched.empty()) return "not held (no pad touched the object)";
    return "not held (touched " + Join(std::vector<std::string>(r.parts_touched.begin(), r.parts_touched.end()), ", ") +
           ")";
  }
  return "held, but touched a non-authorised part (" + Join(bad, ", ") + ")";
}

Attempt Execute(Cell& cell, const learning::GraspPixel& gp, const io::Grasp& g, const std::string& target,
                const std::map<std::string, PartPreference>& prefs) {
  Attempt a;
  a.j = {{"grasp_value", Round9(gp.value)}};
  if (!gp.valid) {
    a.failure_kind = "no object in the shape (no grasp)";
    a.j["outcome"] = a.failure_kind;
    return a;
  }
  GraspTrialOptions o = cell.TrialOptions();
  o.preferences = prefs;
  o.target_object = target;
  const GraspTrialResult r = RunGraspTrial(cell.world(), cell.state(), g, o);
  a.in_authorised = r.in_authorised_area;
  a.prohibited = r.prohibited_contact;
  a.warnings = r.physics_warnings;
  a.failure_kind = FailureKind(r, r.preference);
  a.j["grasp"] = GraspJson(g);
  a.j["held"] = r.held;
  a.j["held_object"] = r.held_object;
  a.j["in_authorised_area"] = r.in_authorised_area;
  a.j["prohibited_contact"] = r.prohibited_contact;
  a.j["wrong"] = r.wrong;
  a.j["parts_touched"] = std::vector<std::string>(r.parts_touched.begin(), r.parts_touched.end());
  a.j["end_reason"] = r.end_reason;
  if (!r.failure_reason.empty()) a.j["failure_reason"] = r.failure_reason;
  a.j["outcome"] = a.failure_kind.empty() ? "grasp in the authorised area" : a.failure_kind;
  return a;
}

// A cell's summary (metrics.cells entry) from its attempts.
struct CellTally {
  int n = 0, ok = 0, prohibited = 0, warnings = 0;
  std::map<std::string, int> failures;
  void Add(const Attempt& a) {
    ++n;
    ok += a.in_authorised && !a.prohibited;
    prohibited += a.prohibited;
    warnings += a.warnings;
    if (!a.failure_kind.empty()) ++failures[a.failure_kind];
  }
  std::string FailureSummary() const {
    std::string s;
    for (const auto& [k, c] : failures) s += (s.empty() ? "" : "; ") + std::to_string(c) + " x " + k;
    return s;
  }
};

learning::TrainOptions TrainOpts(const Protocol& p, const ProtocolRunOptions& opt, bool weighted, std::uint64_t seed) {
  learning::TrainOptions t;
  t.tuples = p.training.tuples;
  t.epochs = p.training.epochs;
  t.use_pretrained = p.training.use_pretrained;
  t.weighted = weighted;
  t.encoder_file = opt.assets_dir + "/learning/encoder.pt";
  t.seed = seed;
  t.threads = 1;
  return t;
}

// The agent's grasp on a single-object frame: shape around all object pixels, predict, argmax.
learning::GraspPixel PredictGrasp(const Cell& cell, const learning::AffordanceModel& model, const io::RgbdFrame& frame,
                                  const Eigen::Isometry3d& X_BC, const std::optional<Eigen::Vector2d>& centre,
                                  io::Grasp* g) {
  const learning::ShapeImage shape = learning::ShapeFromDepth(frame, X_BC, ShapeOpts(cell), centre);
  const learning::GraspPixel gp = learning::GraspFromMap(shape, model.Predict(shape));
  learning::GraspHeightOptions ho;
  ho.table_z_B = cell.config().table_z_B;
  if (gp.valid) *g = learning::ToBaseGrasp(gp, frame, X_BC, ho);
  return gp;
}

// Horizontal footprint of a model in its own frame: the segment [x0, x1] on its x axis and a
// half-width w (a capsule containing every part's footprint), from the compiled geoms.
struct Footprint {
  double x0 = 0, x1 = 0, w = 0;
};

Footprint MeasureFootprint(Cell& cell, int object) {
  cell.Place(object, {0.0, 0.0, 0.0});
  mj_forward(cell.world().model(), cell.state().data());
  const sim::ObjectIds& ids = cell.world().objects()[object];
  const Eigen::Vector3d o = sim::BodyPose(cell.world(), cell.state(), ids.body).translation();
  Footprint f{1e9, -1e9, 0};
  for (int g : ids.part_geoms) {
    const Eigen::Vector3d c = sim::GeomPose(cell.world(), cell.state(), g).translation() - o;
    const double hx = sim::GeomHalfExtent(cell.world(), cell.state(), g, Eigen::Vector3d::UnitX());
    const double hy = sim::GeomHalfExtent(cell.world(), cell.state(), g, Eigen::Vector3d::UnitY());
    f.x0 = std::min(f.x0, c.x() - hx);
    f.x1 = std::max(f.x1, c.x() + hx);
    f.w = std::max(f.w, std::abs(c.y()) + hy);
  }
  cell.Park(object);
  return f;
}

struct Segment {
  Eigen::Vector2d a, b;
  double w;
};

Segment PlacedSegment(const Footprint& f, const ProtocolPose& pose) {
  const double yaw = pose.yaw_deg * kPi / 180.0;
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), c(pose.x, pose.y);
  // The capsule's end caps add w beyond the segment: shrink so the capsule spans [x0, x1].
  const double a = std::min(f.x0 + f.w, 0.5 * (f.x0 + f.x1)), b = std::max(f.x1 - f.w, 0.5 * (f.x0 + f.x1));
  return {c + a * u, c + b * u, f.w};
}

double SegmentDistance(const Segment& s, const Segment& t) {
  const auto point_seg = [](const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double l = ab.squaredNorm();
    const double k = l > 0 ? std::clamp((p - a).dot(ab) / l, 0.0, 1.0) : 0.0;
    return (p - (a + k * ab)).norm();
  };
  // Segments that cross have distance 0.
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const Eigen::Vector2d r = s.b - s.a, q = t.b - t.a;
  const double den = cross(r, q);
  if (std::abs(den) > 1e-12) {
    const double k = cross(t.a - s.a, q) / den, m = cross(t.a - s.a, r) / den;
    if (k >= 0 && k <= 1 && m >= 0 && m <= 1) return 0.0;
  }
  return std::min({point_seg(s.a, t.a, t.b), point_seg(s.b, t.a, t.b), point_seg(t.a, s.a, s.b),
                   point_seg(t.b, s.a, s.b)});
}

bool InWorkspace(const Segment& s) {
  const double lim = sim::kWorkspaceHalfSize - s.w;
  for (const Eigen::Vector2d& p : {s.a, s.b}) {
    if (std::abs(p.x()) > lim || std::abs(p.y()) > lim) return false;
  }
  return true;
}

// A layout of the group's members: spaced (every pair of capsules at least min_gap apart) or
// touching (side by side along their common y axis, 0.5 mm apart at their widest).
std::vector<ProtocolPose> Layout(const ClutterGroup& g, const std::vector<Footprint>& fp, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-0.1, 0.1), yaw(0.0, 360.0), small(-0.03, 0.03);
  for (int attempt = 0; attempt < 20000; ++attempt) {
    std::vector<ProtocolPose> poses;
    std::vector<Segment> segs;
    bool ok = true;
    if (g.touching) {
      const double y = yaw(rng);
      const double th = y * kPi / 180.0;
      const Eigen::Vector2d side(-std::sin(th), std::cos(th));
      double total = 0;
      for (const Footprint& f : fp) total += 2 * f.w + 0.0005;
      const Eigen::Vector2d c(small(rng), small(rng));
      double at = -0.5 * total;
      for (const Footprint& f : fp) {
        const double mid = 0.5 * (f.x0 + f.x1);
        const Eigen::Vector2d along(std::cos(th), std::sin(th));
        const Eigen::Vector2d p = c + (at + f.w) * side - mid * along;  // footprints centred on the row's line
        poses.push_back({p.x(), p.y(), y});
        at += 2 * f.w + 0.0005;
      }
      for (std::size_t i = 0; i < fp.size(); ++i) segs.push_back(PlacedSegment(fp[i], poses[i]));
      for (const Segment& s : segs) ok = ok && InWorkspace(s);
    } else {
      for (std::size_t i = 0; i < fp.size() && ok; ++i) {
        ProtocolPose p{pos(rng), pos(rng), yaw(rng)};
        const Segment s = PlacedSegment(fp[i], p);
        ok = InWorkspace(s);
        for (const Segment& t : segs) ok = ok && SegmentDistance(s, t) >= s.w + t.w + g.min_gap_m;
        poses.push_back(p);
        segs.push_back(s);
      }
    }
    if (ok) return poses;
  }
  throw std::runtime_error("clutter group " + g.name + ": found no layout of its " + std::to_string(fp.size()) +
                           " objects in the workspace (too large for min_gap_m?)");
}

json CellLabels(const std::string& object, const std::string& area, int demos, const std::string& variant) {
  return {{"object", object}, {"area", area}, {"demos", demos}, {"variant", variant}};
}

}  // namespace

ProtocolOutput RunProtocol(const Protocol& p, const ProtocolRunOptions& opt) {
  const double t_start = Now();
  const agent::RobotModel robot(opt.assets_dir + "/robot/ur10e.urdf");
  const std::uint64_t agent_seed = io::StreamSeed(p.seed, "agent");
  json cells = json::array(), timing_cells = json::array(), notes = json::array(), rows = json::array();
  int total_n = 0, total_ok = 0, total_prohibited = 0, total_warnings = 0;
  const auto say = [&](const std::string& s) {
    if (opt.progress) opt.progress(s);
  };
  const auto finish_cell = [&](json labels, const CellTally& t, const std::vector<std::string>& cell_notes,
                               json attempts, const std::optional<ThesisFigure>& thesis, double train_s,
                               double wall_s, json extra) {
    json c = {{"labels", labels}, {"n", t.n}, {"grasp_in_authorised_rate", RateJson(t.ok, t.n)},
              {"prohibited_contact_rate", RateJson(t.prohibited, t.n)}, {"grasps_in_authorised", t.ok},
              {"prohibited_contacts", t.prohibited}, {"physics_warnings", t.warnings}};
    for (auto it = extra.begin(); it != extra.end(); ++it) c[it.key()] = it.value();
    std::vector<std::string> n = cell_notes;
    if (!t.failures.empty()) n.push_back("failures: " + t.FailureSummary());
    json row = {{"cell", cells.size()}, {"labels", labels}, {"ours", Percent(t.ok, t.n)},
                {"ours_rate", RateJson(t.ok, t.n)}, {"prohibited_contact_rate", RateJson(t.prohibited, t.n)}};
    if (thesis) {
      row["thesis"] = thesis->text.empty() ? Percent(static_cast<int>(std::lround(thesis->rate * t.n)), t.n)
                                           : thesis->text;
      row["thesis_rate"] = Round9(thesis->rate);
      const bool meets = t.n > 0 && static_cast<double>(t.ok) / t.n + 1e-9 >= thesis->rate;
      row["meets_thesis"] = meets;
      if (!meets) {
        n.push_back("below the thesis's figure (" + row["thesis"].get<std::string>() + ")");
      }
    } else {
      row["thesis"] = nullptr;
      row["thesis_rate"] = nullptr;
      row["meets_thesis"] = nullptr;
    }
    if (!n.empty()) {
      c["notes"] = n;
      std::string label;
      for (auto it = labels.begin(); it != labels.end(); ++it) {
        label += (label.empty() ? "" : " ") + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
      }
      for (const std::string& s : n) notes.push_back(label + ": " + s);
    }
    c["attempts"] = std::move(attempts);
    cells.push_back(c);
    rows.push_back(row);
    timing_cells.push_back({{"labels", labels}, {"training_s", train_s}, {"wall_s", wall_s}});
    total_n += t.n;
    total_ok += t.ok;
    total_prohibited += t.prohibited;
    total_warnings += t.warnings;
    say("cell " + std::to_string(cells.size()) + ": " + labels.dump() + " " + Percent(t.ok, t.n) + ", prohibited " +
        Percent(t.prohibited, t.n) + (thesis ? " (thesis " + row["thesis"].get<std::string>() + ")" : "") +
        ", training " + std::to_string(train_s) + " s, wall " + std::to_string(wall_s) + " s");
  };

  // --- single-object cells (tables 4.2-4.5) --------------------------------------------------
  for (const ProtocolObject& obj : p.objects) {
    const ProtocolArea& eval = obj.evaluate ? *obj.evaluate : obj.train;
    std::vector<std::pair<std::string, std::string>> ids = {{"train", obj.train.model}};
    if (obj.evaluate) ids.push_back({"evaluate", eval.model});
    const int eval_index = obj.evaluate ? 1 : 0;
    for (const ProtocolVariant& var : p.variants) {
      for (int demos : p.demos) {
        const double t_cell = Now();
        Cell cell(p, opt, robot, ids, agent_seed);
        std::vector<std::string> cell_notes;
        DemoStats ds;
        const std::vector<learning::TrainingExample> examples =
            Demonstrate(cell, p, 0, obj.train, demos, var.prohibited_areas, &cell_notes, &ds);
        const std::uint64_t train_seed =
            io::StreamSeed(p.seed, "protocol.train." + AreaKey(obj.train) + "." + std::to_string(demos) + "." +
                                       (var.prohibited_areas ? "p" : "np") + (var.weighted_loss ? "w" : "u"));
        learning::TrainReport rep;
        const double t_train = Now();
        const learning::AffordanceModel model =
            learning::AffordanceModel::Train(examples, TrainOpts(p, opt, var.weighted_loss, train_seed), &rep);
        const double train_s = Now() - t_train;
        const std::map<std::string, PartPreference> prefs = {{eval.model, Preference(eval)}};
        CellTally tally;
        json attempts = json::array();
        std::size_t poses = p.evaluation_poses.size();
        if (opt.max_evaluations > 0) poses = std::min<std::size_t>(poses, opt.max_evaluations);
        for (std::size_t k = 0; k < poses; ++k) {
          const ProtocolPose& pose = p.evaluation_poses[k];
          cell.Place(eval_index, pose);
          cell.Settle();
          Eigen::Isometry3d X_BC;
          const io::RgbdFrame frame = cell.Render(&X_BC);
          io::Grasp g;
          const learning::GraspPixel gp = PredictGrasp(cell, model, frame, X_BC, std::nullopt, &g);
          Attempt a = Execute(cell, gp, g, cell.world().objects()[eval_index].id, prefs);
          a.j["pose"] = {{"x", pose.x}, {"y", pose.y}, {"yaw_deg", pose.yaw_deg}};
          tally.Add(a);
          attempts.push_back(a.j);
        }
        std::optional<ThesisFigure> thesis;
        for (const ThesisFigure& f : obj.thesis) {
          if (f.demos == demos && f.variant == var.name) thesis = f;
        }
        json extra = {{"trained_on", obj.train.model},
                      {"evaluated_on", eval.model},
                      {"authorised", eval.authorised},
                      {"prohibited", eval.prohibited},
                      {"gestures_shown", ds.shown},
                      {"gestures_detected", ds.detected},
                      {"training_loss_first_epoch", Round9(rep.first_epoch_loss)},
                      {"training_loss_last_epoch", Round9(rep.last_epoch_loss)}};
        finish_cell(CellLabels(eval.model, obj.area, demos, var.name), tally, cell_notes, attempts, thesis, train_s,
                    Now() - t_cell, extra);
      }
    }
  }

  // --- clutter groups (table 4.6) ------------------------------------------------------------
  for (const ClutterGroup& g : p.clutter) {
    const double t_cell = Now();
    std::vector<std::pair<std::string, std::string>> ids = {{"reference", g.train.model}};
    for (std::size_t i = 0; i < g.members.size(); ++i) ids.push_back({"m" + std::to_string(i), g.members[i].model});
    Cell cell(p, opt, robot, ids, agent_seed);
    std::vector<std::string> cell_notes;
    DemoStats ds;
    const std::vector<learning::TrainingExample> examples = Demonstrate(cell, p, 0, g.train, 3, true, &cell_notes, &ds);
    const std::uint64_t train_seed = io::StreamSeed(p.seed, "protocol.train." + AreaKey(g.train) + ".3.pw");
    learning::TrainReport rep;
    const double t_train = Now();
    const learning::AffordanceModel model =
        learning::AffordanceModel::Train(examples, TrainOpts(p, opt, true, train_seed), &rep);
    const double train_s = Now() - t_train;
    std::map<std::string, PartPreference> prefs;
    for (const ProtocolArea& m : g.members) prefs[m.model] = Preference(m);
    std::vector<Footprint> fp;
    for (std::size_t i = 0; i < g.members.size(); ++i) fp.push_back(MeasureFootprint(cell, static_cast<int>(i + 1)));
    CellTally tally;
    json attempts = json::array(), layouts = json::array();
    int max_attempts = g.attempts;
    if (opt.max_evaluations > 0) max_attempts = std::min(max_attempts, opt.max_evaluations);
    for (int layout = 0; tally.n < max_attempts; ++layout) {
      std::mt19937_64 rng(io::StreamSeed(p.seed, "protocol.clutter." + g.name + "." + std::to_string(layout)));
      const std::vector<ProtocolPose> poses = Layout(g, fp, rng);
      json lj = json::array();
      for (std::size_t i = 0; i < poses.size(); ++i) {
        cell.Place(static_cast<int>(i + 1), poses[i]);
        lj.push_back({{"object", g.members[i].model}, {"x", Round9(poses[i].x)}, {"y", Round9(poses[i].y)},
                      {"yaw_deg", Round9(poses[i].yaw_deg)}});
      }
      layouts.push_back(lj);
      std::vector<bool> present(poses.size(), true);
      for (int round = 0; tally.n < max_attempts && round < static_cast<int>(poses.size()) + 2; ++round) {
        cell.Settle();
        for (std::size_t i = 0; i < poses.size(); ++i) {
          if (present[i] && !cell.OnTable(static_cast<int>(i + 1))) {
            present[i] = false;  // knocked off the table: cleared
            cell.Park(static_cast<int>(i + 1));
          }
        }
        if (std::none_of(present.begin(), present.end(), [](bool b) { return b; })) break;
        Eigen::Isometry3d X_BC;
        const io::RgbdFrame frame = cell.Render(&X_BC);
        // Agent side: proto-objects, one shape per proto-object, the most confident grasp.
        agent::perception::ProtoObjectOptions po;
        po.table_z_B = cell.config().table_z_B;
        po.workspace_centre_B = cell.config().workspace_centre_B.head<2>();
        const std::vector<agent::perception::ProtoObject> protos =
            agent::perception::DetectProtoObjects(frame, X_BC, po);
        learning::GraspPixel best;
        io::Grasp best_g;
        for (const agent::perception::ProtoObject& proto : protos) {
          io::Grasp gg;
          const learning::GraspPixel gp = PredictGrasp(cell, model, frame, X_BC, proto.centroid_px, &gg);
          if (gp.valid && (!best.valid || gp.value > best.value)) {
            best = gp;
            best_g = gg;
          }
        }
        // Ground truth: the object the grasp is about is the one with a part nearest the grasp.
        const Eigen::Isometry3d X_WB = sim::BaseInWorld(cell.world(), cell.state());
        const Eigen::Vector3d g_W = X_WB * Eigen::Vector3d(best_g.x, best_g.y, best_g.z);
        int target = -1;
        double nearest = 1e9;
        for (std::size_t i = 0; i < poses.size(); ++i) {
          if (!present[i]) continue;
          for (int geom : cell.world().objects()[i + 1].part_geoms) {
            const Eigen::Vector3d c = sim::GeomPose(cell.world(), cell.state(), geom).translation();
            const double d = std::hypot(c.x() - g_W.x(), c.y() - g_W.y());
            if (d < nearest) {
              nearest = d;
              target = static_cast<int>(i);
            }
          }
        }
        if (!best.valid || target < 0) {
          if (!best.valid) cell_notes.push_back("layout " + std::to_string(layout + 1) +
                                                ": the agent saw no object while some remained");
          break;
        }
        Attempt a = Execute(cell, best, best_g, cell.world().objects()[target + 1].id, prefs);
        a.j["layout"] = layout;
        a.j["target"] = g.members[target].model;
        a.j["objects_on_table"] = std::count(present.begin(), present.end(), true);
        tally.Add(a);
        attempts.push_back(a.j);
        // Cleared: the held object, or (a failure: "we remove the object manually") the target.
        int removed = target;
        const std::string held = a.j.value("held_object", std::string());
        for (std::size_t i = 0; i < poses.size(); ++i) {
          if (!held.empty() && cell.world().objects()[i + 1].id == held) removed = static_cast<int>(i);
        }
        present[removed] = false;
        cell.Park(removed + 1);
      }
      for (std::size_t i = 0; i < poses.size(); ++i) cell.Park(static_cast<int>(i + 1));
    }
    std::vector<std::string> member_models;
    for (const ProtocolArea& m : g.members) member_models.push_back(m.model);
    json extra = {{"trained_on", g.train.model},
                  {"members", member_models},
                  {"touching", g.touching},
                  {"layouts", layouts},
                  {"gestures_shown", ds.shown},
                  {"gestures_detected", ds.detected},
                  {"training_loss_first_epoch", Round9(rep.first_epoch_loss)},
                  {"training_loss_last_epoch", Round9(rep.last_epoch_loss)}};
    finish_cell(CellLabels(g.name, Join(g.train.authorised, "+"), 3, g.touching ? "touching" : "spaced"), tally,
                cell_notes, attempts, g.thesis, train_s, Now() - t_cell, extra);
  }

  ProtocolOutput out;
  json metrics = {{"success", true},
                  {"questions_asked", 0},
                  {"questions_oracle_min", 0},
                  {"grasp_attempts", total_n},
                  {"grasp_in_authorised_rate", RateJson(total_ok, total_n)},
                  {"prohibited_contact_rate", RateJson(total_prohibited, total_n)},
                  {"handover_max_error_m", nullptr},
                  {"physics_warnings", total_warnings},
                  {"cells", cells}};
  Scenario expect_holder;
  expect_holder.expect = p.expect;
  json checks;
  out.thresholds_met = CheckExpect(expect_holder, metrics, &checks);
  metrics["success"] = out.thresholds_met;
  // A `success` bound (if any) was checked before success was known: recheck with it.
  out.thresholds_met = CheckExpect(expect_holder, metrics, &checks);
  json table = {{"table", p.table}, {"citation", p.citation}, {"rows", rows}};
  out.result = {{"schema_version", 1},
                {"kind", "protocol"},
                {"protocol",
                 {{"name", p.name},
                  {"description", p.description},
                  {"source_fnv1a64", sim::HashHex(sim::Fnv1a64(p.source_text.data(), p.source_text.size()))}}},
                {"seed", p.seed},
                {"outcome", out.thresholds_met ? "passed" : "failed"},
                {"metrics", metrics},
                {"thresholds", checks},
                {"tables", json::array({table})},
                {"training",
                 {{"tuples", p.training.tuples},
                  {"epochs", p.training.epochs},
                  {"use_pretrained", p.training.use_pretrained}}},
                {"evaluation_poses", opt.max_evaluations > 0
                                         ? std::min<int>(opt.max_evaluations, static_cast<int>(p.evaluation_poses.size()))
                                         : static_cast<int>(p.evaluation_poses.size())},
                {"notes", notes}};
  double training_total = 0;
  for (const json& c : timing_cells) training_total += c["training_s"].get<double>();
  out.timing = {{"wall_s", Now() - t_start}, {"training_s_total", training_total}, {"cells", timing_cells}};
  return out;
}

}  // namespace irl::runner
