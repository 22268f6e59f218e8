#include "runner/protocols/protocol_cell.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/part_region.h"
#include "agent/perception/fingertip_detector.h"
#include "operators/pinch.h"
#include "runner/episode/episode_support.h"
#include "runner/wall_clock.h"
#include "sim/io/seed.h"

namespace irl::runner::protocol_detail {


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

learning::ShapeOptions ShapeOpts(const Cell& c) {
  learning::ShapeOptions so;
  so.table_z_B = c.config().table_z_B;
  return so;
}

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
        if (authorised) {
          stats->authorised_widths_m.push_back(learning::PinchWidth(
              f.thumb.p_B, f.index.p_B, agent::perception::FingertipDetectorOptions{}.marker_radius_m));
        }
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
    ex.labels = p.training.labels == TrainingLabels::kBand ? learning::MakeLabelMap(ex.shape, gestures)
                                                          : learning::MakePartLabelMap(ex.shape, gestures);
    for (const learning::FingertipGesture& g : gestures) {
      if (!g.authorised) continue;
      const std::optional<learning::PinchOnAxis> on = learning::PinchOnShapeAxis(ex.shape, g);
      if (!on) continue;
      if (on->closing_rad) stats->authorised_axis_angles_rad.push_back(*on->closing_rad);
      stats->authorised_axis_positions.push_back(on->position);
    }
    if (!prohibited_areas) {
      for (std::int8_t& l : ex.labels.labels) l = l < 0 ? 0 : l;
    }
    out.push_back(std::move(ex));
  }
  cell.Park(object);
  return out;
}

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
  a.caught = r.caught_by_authorised_area;
  a.sensed_success = r.sensed_success;
  a.warnings = r.physics_warnings;
  a.failure_kind = FailureKind(r, r.preference);
  a.j["grasp"] = GraspJson(g);
  a.j["held"] = r.held;
  a.j["held_object"] = r.held_object;
  a.j["in_authorised_area"] = r.in_authorised_area;
  a.j["caught_by_authorised_area"] = r.caught_by_authorised_area;
  a.j["final_parts_touched"] = std::vector<std::string>(r.final_parts_touched.begin(), r.final_parts_touched.end());
  a.j["prohibited_contact"] = r.prohibited_contact;
  a.j["wrong"] = r.wrong;
  a.j["parts_touched"] = std::vector<std::string>(r.parts_touched.begin(), r.parts_touched.end());
  a.j["end_reason"] = r.end_reason;
  if (!r.failure_reason.empty()) a.j["failure_reason"] = r.failure_reason;
  a.j["outcome"] = a.failure_kind.empty() ? "grasp in the authorised area" : a.failure_kind;
  return a;
}

learning::TrainOptions TrainOpts(const Protocol& p, const ProtocolRunOptions& opt, bool weighted, std::uint64_t seed) {
  learning::TrainOptions t;
  t.tuples_per_demonstration = p.training.tuples_per_demonstration;
  t.epochs = p.training.epochs;
  if (p.training.learning_rate) t.learning_rate = *p.training.learning_rate;
  t.use_pretrained = p.training.use_pretrained;
  t.weighted = weighted;
  t.encoder_file = opt.assets_dir + "/learning/encoder.pt";
  t.seed = seed;
  t.threads = 1;
  return t;
}

std::vector<std::uint64_t> TrainSeeds(const Protocol& p, const std::string& area_key, const std::string& legacy_suffix,
                                      const std::string& suffix) {
  if (!p.training.seeds) return {io::StreamSeed(p.seed, "protocol.train." + area_key + "." + legacy_suffix)};
  std::vector<std::uint64_t> seeds;
  for (int s = 0; s < *p.training.seeds; ++s) {
    seeds.push_back(io::StreamSeed(p.seed, "protocol.train." + area_key + "." + suffix + ".seed" + std::to_string(s)));
  }
  return seeds;
}

void AddSeed(const Protocol& p, int s, const CellTally& t, const learning::TrainReport& rep, CellRun* r) {
  if (!p.training.seeds) return;
  r->seeds.push_back({{"seed", s},
                      {"n", t.n},
                      {"grasps_in_authorised", t.ok},
                      {"prohibited_contacts", t.prohibited},
                      {"grasp_in_authorised_rate", RateJson(t.ok, t.n)},
                      {"caught_by_authorised_rate", RateJson(t.caught, t.n)},
                      {"training_loss_first_epoch", Round9(rep.first_epoch_loss)},
                      {"training_loss_last_epoch", Round9(rep.last_epoch_loss)}});
  if (t.n > 0) r->seed_rates.push_back(static_cast<double>(t.ok) / t.n);
}

learning::GraspPipelineOptions PipelineOpts(const Cell& cell, const DemoStats& demos) {
  learning::GraspPipelineOptions po = learning::PipelineOnTable(cell.config().table_z_B);
  po.rule = cell.protocol().grasp_rule;
  po.gripper.pinch_widths_m = demos.authorised_widths_m;
  po.gripper.pinch_axis_angles_rad = demos.authorised_axis_angles_rad;
  po.gripper.pinch_axis_positions = demos.authorised_axis_positions;
  return po;
}

learning::GraspPixel PredictGrasp(const Cell& cell, const learning::AffordanceModel& model,
                                  const DemoStats& demos,
                                  const io::RgbdFrame& frame,
                                  const Eigen::Isometry3d& X_BC, const std::optional<Eigen::Vector2d>& centre,
                                  io::Grasp* g, learning::PipelineGrasp* run) {
  learning::GraspPipelineOptions po = PipelineOpts(cell, demos);
  po.centre_px = centre;
  const learning::PipelineGrasp p = learning::RunGraspPipeline(model, frame, X_BC, po);
  if (p.grasp) *g = *p.grasp;
  if (run) *run = p;
  return p.pixel;
}

Footprint MeasureFootprint(Cell& cell, int object) {
  cell.Place(object, {0.0, 0.0, 0.0});
  sim::Forward(cell.world(), cell.state());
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

}  // namespace irl::runner::protocol_detail
