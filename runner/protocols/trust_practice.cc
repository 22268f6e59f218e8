#include "runner/protocols/trust_practice.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "agent/learning/gripper_frame.h"
#include "runner/episode/episode_support.h"
#include "runner/wall_clock.h"
#include "sim/io/seed.h"
#include "sim/world_spec.h"

namespace irl::runner::protocol_detail {

std::vector<ProtocolPose> PracticePoses(std::uint64_t seed, int count, const std::vector<ProtocolPose>& excluded,
                                        double clearance_m) {
  double x0 = -sim::kWorkspaceHalfSize, x1 = sim::kWorkspaceHalfSize, y0 = x0, y1 = x1;
  if (!excluded.empty()) {
    x0 = y0 = 1e9, x1 = y1 = -1e9;
    for (const ProtocolPose& e : excluded) {
      x0 = std::min(x0, e.x), x1 = std::max(x1, e.x), y0 = std::min(y0, e.y), y1 = std::max(y1, e.y);
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(x0, std::max(x1, x0 + 1e-9)), uy(y0, std::max(y1, y0 + 1e-9)),
      yaw(0.0, 360.0);
  std::vector<ProtocolPose> out;
  while (static_cast<int>(out.size()) < count) {
    bool found = false;
    for (int attempt = 0; attempt < 1000 && !found; ++attempt) {
      const ProtocolPose p{ux(rng), uy(rng), yaw(rng)};
      found = std::none_of(excluded.begin(), excluded.end(), [&](const ProtocolPose& e) {
        return std::hypot(p.x - e.x, p.y - e.y) < clearance_m;
      });
      if (found) out.push_back({Round9(p.x), Round9(p.y), Round9(p.yaw_deg)});
    }
    if (!found) throw std::runtime_error("PracticePoses: no practice pose clear of the evaluation poses");
  }
  return out;
}

std::vector<ProtocolPose> PracticeExcludedPoses(const Protocol& p) {
  std::vector<ProtocolPose> taken = p.demonstration_poses;
  if (p.trust)
    for (const TrustSubset& s : p.trust->subsets) taken.insert(taken.end(), s.poses.begin(), s.poses.end());
  return taken;
}

std::uint64_t PracticeSeed(const Protocol& p, const std::string& key) {
  return io::StreamSeed(p.seed, "protocol.trust.practice." + key);
}

PracticeResult RunPractice(Cell& cell, const std::vector<ProtocolPose>& poses, int objects,
                           const learning::AffordanceModel& model, const learning::TrustNet& net,
                           const learning::GraspPipelineOptions& grasp, const std::map<std::string, PartPreference>& prefs,
                           double prior) {
  const double t0 = NowSeconds();
  PracticeResult r;
  int agree = 0;
  json list = json::array();
  for (const ProtocolPose& pose : poses) {
    for (int o = 0; o < objects; ++o) cell.Park(o);
    cell.Place(0, pose);
    cell.Settle();
    Eigen::Isometry3d X_BC;
    const io::RgbdFrame frame = cell.Render(&X_BC);
    const learning::PipelineGrasp p = learning::RunGraspPipeline(model, frame, X_BC, grasp);
    learning::SensedHeights sensed = learning::SenseHeights(frame, X_BC, p.shape, cell.config().table_z_B);
    if (p.grasp) sensed.grasp_z_above_table_m = p.grasp->z - cell.config().table_z_B;
    r.logits.push_back(net.PredictLogit(p.shape, p.map, &p.pixel, &sensed));
    const Attempt a = Execute(cell, p.pixel, p.grasp.value_or(io::Grasp{}), cell.world().objects()[0].id, prefs);
    const bool truly_wrong = !(a.in_authorised && !a.prohibited);
    r.sensed_wrong.push_back(!a.sensed_success);
    r.truly_wrong += truly_wrong;
    agree += r.sensed_wrong.back() == truly_wrong;
    list.push_back({{"pose", {{"x", pose.x}, {"y", pose.y}, {"yaw_deg", pose.yaw_deg}}},
                    {"logit", r.logits.back()},
                    {"sensed_wrong", r.sensed_wrong.back()},
                    {"wrong", truly_wrong}});
  }
  for (int o = 0; o < objects; ++o) cell.Park(o);
  learning::PlattOptions po;
  po.prior = prior;
  r.platt = learning::FitPlatt(r.logits, r.sensed_wrong, po);
  r.seconds = NowSeconds() - t0;
  const int sensed = r.platt.wrong;
  r.j = {{"grasps", poses.size()},
         {"sensed_wrong", sensed},
         {"truly_wrong", r.truly_wrong},
         {"labels_agree", agree},
         {"platt", {{"a", Round9(r.platt.a)}, {"b", Round9(r.platt.b)}}},
         {"decisions", list}};
  return r;
}

}  // namespace irl::runner::protocol_detail
