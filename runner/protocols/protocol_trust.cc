#include "runner/protocols/protocol_trust.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>

#include "agent/learning/gripper_frame.h"
#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/trust_net.h"
#include "agent/learning/trust_uncertainty.h"
#include "reports/trust_intervals.h"
#include "reports/trust_metrics.h"
#include "runner/episode/episode_support.h"
#include "runner/protocols/trust_layout.h"
#include "runner/protocols/trust_pictures.h"
#include "runner/protocols/trust_practice.h"
#include "sim/sensor_noise.h"
#include "sim/io/seed.h"

namespace irl::runner::protocol_detail {
namespace {

// Bootstrap replicates of every AUROC interval (reports/trust_intervals.h).
constexpr int kBootstrapResamples = 2000;
// Good decisions pictured per subset and cell in report.html (every wrong one is).
constexpr int kGoodPicturesPerSubset = 1;

json Opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

const char* KindName(TrustSubset::Kind k) {
  switch (k) {
    case TrustSubset::Kind::kPose: return "pose";
    case TrustSubset::Kind::kSimilar: return "similar";
    case TrustSubset::Kind::kOcclusion: return "occlusion";
    case TrustSubset::Kind::kDepthNoise: return "depth_noise";
  }
  return "?";
}

// What the metrics need of one decision (an entry of trust_protocol.decisions).
struct Decision {
  int cell = 0;
  std::string subset;
  bool wrong = true;
  std::vector<double> tau;    // per method, protocol order
  std::vector<double> score;  // the ranking key per method (TrustEstimate::score)
};

std::vector<Decision> Decisions(const ProtocolTrust& t, const json& list) {
  std::vector<Decision> out;
  for (const json& j : list) {
    Decision d;
    d.cell = j.at("cell").get<int>();
    d.subset = j.at("subset").get<std::string>();
    d.wrong = j.at("wrong").get<bool>();
    for (learning::TrustMethod m : t.methods) {
      d.tau.push_back(j.at("tau").at(learning::TrustMethodName(m)).get<double>());
      d.score.push_back(j.at("score").at(learning::TrustMethodName(m)).get<double>());
    }
    out.push_back(std::move(d));
  }
  return out;
}

// The estimator of one trust method from what the cell trained (nets: TrustNets gamma = 1, 100).
std::unique_ptr<learning::TrustEstimator> MakeEstimator(learning::TrustMethod m, const learning::TrustNet (&nets)[2],
                                                        const learning::AffordanceModel& model,
                                                        const std::vector<learning::AffordanceModel>& ensemble,
                                                        const learning::SpreadOptions& so,
                                                        const learning::PlattScaling& practice) {
  switch (m) {
    case learning::TrustMethod::kMapValue: return learning::MakeMapValueEstimator();
    case learning::TrustMethod::kTrustNet: return learning::MakeTrustNetEstimator(nets[0]);
    case learning::TrustMethod::kTrustNetWeightedEnsemble: return learning::MakeWeightedTrustNetEnsemble(nets[0], nets[1]);
    case learning::TrustMethod::kMcDropout: return learning::MakeMcDropoutEstimator(model, so);
    case learning::TrustMethod::kEnsemble: return learning::MakeEnsembleEstimator(ensemble, so);
    case learning::TrustMethod::kContactCheck: return learning::MakeContactCheckEstimator();
    case learning::TrustMethod::kTrustNetPractice: return learning::MakePracticeTrustNetEstimator(nets[0], practice);
  }
  throw std::logic_error("MakeEstimator: unknown trust method");
}

}  // namespace

TrustProtocolRun::TrustProtocolRun(const Protocol& protocol, const ProtocolRunOptions& options,
                                   const agent::geometry::RobotModel& robot, std::uint64_t agent_seed)
    : p_(protocol), t_(*protocol.trust), opt_(options), robot_(robot), agent_seed_(agent_seed) {}

TrustCellResult TrustProtocolRun::RunCell(const ProtocolObject& obj, const ProtocolVariant& var, int demos,
                                          int cell_index, const json& labels) const {
  TrustCellResult out;
  std::vector<double> method_s(t_.methods.size(), 0.0);  // wall s per method over the cell's decisions
  double acting_predict_s = 0.0;
  // The cell's objects: 0 = trained (referenced), 1 = evaluate (if any), then the occluders.
  std::vector<std::pair<std::string, std::string>> ids = {{"train", obj.train.model}};
  if (obj.evaluate) ids.push_back({"evaluate", obj.evaluate->model});
  std::vector<std::string> occluder_models;
  for (const TrustSubset& s : t_.subsets)
    for (const std::string& m : s.occluders)
      if (std::find(occluder_models.begin(), occluder_models.end(), m) == occluder_models.end())
        occluder_models.push_back(m);
  const int first_occluder = static_cast<int>(ids.size());
  for (std::size_t i = 0; i < occluder_models.size(); ++i) ids.push_back({"occluder" + std::to_string(i), occluder_models[i]});
  Cell cell(p_, opt_, robot_, ids, agent_seed_);

  DemoStats ds;
  const std::vector<learning::TrainingExample> examples =
      Demonstrate(cell, p_, 0, obj.train, demos, var.prohibited_areas, &out.notes, &ds);
  TrustPictures pictures(examples.empty() ? nullptr : &examples.front(), kGoodPicturesPerSubset,
                         learning::GripperFrameOptions{}.height_scale_m);
  // The agent's height profile of each demonstration: the same clean view (the object at its
  // demonstration pose, the markers away) sensed on the demonstration's crop.
  std::vector<learning::SensedHeights> demo_heights;
  for (std::size_t i = 0; i < examples.size(); ++i) {
    for (std::size_t o = 0; o < ids.size(); ++o) cell.Park(static_cast<int>(o));
    cell.Place(0, p_.demonstration_poses[i]);
    cell.Settle();
    Eigen::Isometry3d X_BC;
    const io::RgbdFrame frame = cell.Render(&X_BC);
    if (learning::ShapeFromDepth(frame, X_BC, ShapeOpts(cell)).pixels != examples[i].shape.pixels)
      out.notes.push_back("demonstration " + std::to_string(i + 1) +
                          ": the re-rendered view differs from the demonstrated shape; its heights are sensed on "
                          "the demonstration's crop anyway");
    demo_heights.push_back(learning::SenseHeights(frame, X_BC, examples[i].shape, cell.config().table_z_B));
  }
  for (std::size_t o = 0; o < ids.size(); ++o) cell.Park(static_cast<int>(o));
  const std::string key = AreaKey(obj.train) + "." + std::to_string(demos) + "." +
                          (var.prohibited_areas ? "p" : "np") + (var.weighted_loss ? "w" : "u");
  // The acting network's seed is the grasping tables' one: member 0 of the ensemble is that model.
  const std::uint64_t train_seed = io::StreamSeed(p_.seed, "protocol.train." + key);
  const auto uses = [&](learning::TrustMethod m) {
    return std::find(t_.methods.begin(), t_.methods.end(), m) != t_.methods.end();
  };
  const int members = uses(learning::TrustMethod::kEnsemble) ? t_.ensemble_members : 1;

  double t0 = NowSeconds();
  std::vector<learning::TrainReport> reports;
  const std::vector<learning::AffordanceModel> ensemble =
      learning::TrainEnsemble(examples, TrainOpts(p_, opt_, var.weighted_loss, train_seed), members, &reports);
  const double ensemble_s = NowSeconds() - t0;
  const learning::AffordanceModel& model = ensemble[0];

  json cell_timing = {{"labels", labels}, {"ensemble_members", members}, {"ensemble_training_s", ensemble_s},
                      {"acting_network_training_s", ensemble_s / members}};
  std::vector<learning::TrustSample> cal;
  int cal_failures = 0;
  learning::TrustNet nets[2];
  const bool need_g1 = uses(learning::TrustMethod::kTrustNet) || uses(learning::TrustMethod::kTrustNetWeightedEnsemble) ||
                       uses(learning::TrustMethod::kTrustNetPractice);
  const bool need_g100 = uses(learning::TrustMethod::kTrustNetWeightedEnsemble);
  if (need_g1) {
    t0 = NowSeconds();
    learning::CalibrationOptions co;
    co.grasp = PipelineOpts(cell, ds);  // the rule the agent executes
    cal = learning::CalibrationSet(model, examples, t_.calibration_views,
                                   io::StreamSeed(p_.seed, "protocol.trust.calibration." + key), co,
                                   &demo_heights);
    cell_timing["calibration_set_s"] = NowSeconds() - t0;
    for (const auto& s : cal) cal_failures += s.wrong;
    if (cal_failures == 0 || cal_failures == static_cast<int>(cal.size())) {
      out.notes.push_back("the calibration set has one class only (" + std::to_string(cal_failures) + "/" +
                          std::to_string(cal.size()) + " wrong): TrustNet learns a constant");
    }
    const double gammas[2] = {1.0, 100.0};
    for (int k = 0; k < (need_g100 ? 2 : 1); ++k) {
      learning::TrustNetOptions to;
      to.gamma = gammas[k];
      to.epochs = t_.trustnet_epochs;
      to.seed = io::StreamSeed(p_.seed, "protocol.trust.trustnet." + std::string(k ? "g100." : "g1.") + key);
      t0 = NowSeconds();
      nets[k] = learning::TrustNet::Train(cal, to);
      cell_timing[k ? "trustnet_gamma100_training_s" : "trustnet_gamma1_training_s"] = NowSeconds() - t0;
    }
  }
  learning::SpreadOptions so;
  so.passes = t_.mc_passes;
  so.seed = io::StreamSeed(p_.seed, "protocol.trust.mc_dropout." + key);
  // Practice on a clean table, at poses clear of every evaluation and demonstration pose.
  learning::PlattScaling practice;
  if (uses(learning::TrustMethod::kTrustNetPractice)) {
    const PracticeResult pr =
        RunPractice(cell, PracticePoses(PracticeSeed(p_, key), t_.practice_grasps, PracticeExcludedPoses(p_)),
                    static_cast<int>(ids.size()), model, nets[0], PipelineOpts(cell, ds),
                    {{obj.train.model, Preference(obj.train)}}, t_.practice_prior);
    practice = pr.platt;
    out.extra["practice"] = pr.j;
    cell_timing["trustnet_practice_s"] = pr.seconds;
  }
  std::vector<std::unique_ptr<learning::TrustEstimator>> methods;
  for (learning::TrustMethod m : t_.methods) methods.push_back(MakeEstimator(m, nets, model, ensemble, so, practice));
  out.train_s = 0;
  for (const char* k : {"ensemble_training_s", "calibration_set_s", "trustnet_gamma1_training_s",
                        "trustnet_gamma100_training_s", "trustnet_practice_s"})
    if (cell_timing.contains(k)) out.train_s += cell_timing[k].get<double>();

  // Footprints for the occlusion layouts (measured once per cell).
  std::vector<Footprint> fp(ids.size());
  bool have_fp = false;

  json subset_counts = json::object();
  for (const TrustSubset& sub : t_.subsets) {
    if (sub.kind == TrustSubset::Kind::kSimilar && !obj.evaluate) continue;
    const bool similar = sub.kind == TrustSubset::Kind::kSimilar;
    const int eval_index = similar ? 1 : 0;
    const ProtocolArea& area = similar ? *obj.evaluate : obj.train;
    const std::map<std::string, PartPreference> prefs = {{area.model, Preference(area)}};
    if (sub.kind == TrustSubset::Kind::kOcclusion && !have_fp) {
      for (std::size_t i = 0; i < ids.size(); ++i) fp[i] = MeasureFootprint(cell, static_cast<int>(i));
      have_fp = true;
    }
    std::size_t poses = sub.poses.size();
    if (opt_.max_evaluations > 0) poses = std::min<std::size_t>(poses, opt_.max_evaluations);
    int n_sub = 0, wrong_sub = 0;
    for (std::size_t k = 0; k < poses; ++k) {
      const ProtocolPose& pose = sub.poses[k];
      const std::string stream = "protocol.trust." + sub.name + "." + key + "." + std::to_string(k);
      for (std::size_t o = 0; o < ids.size(); ++o) cell.Park(static_cast<int>(o));
      cell.Place(eval_index, pose);
      std::string occluder;
      json occluder_j = nullptr;
      if (sub.kind == TrustSubset::Kind::kOcclusion) {
        const std::string& m = sub.occluders[k % sub.occluders.size()];
        const int index = first_occluder + static_cast<int>(
            std::find(occluder_models.begin(), occluder_models.end(), m) - occluder_models.begin());
        std::mt19937_64 rng(io::StreamSeed(p_.seed, stream + ".occluder"));
        const auto op = TouchingPose(fp[eval_index], pose, fp[index], sub.gap_m, rng);
        if (op) {
          cell.Place(index, *op);
          occluder = m;
          occluder_j = {{"model", m}, {"x", Round9(op->x)}, {"y", Round9(op->y)}, {"yaw_deg", Round9(op->yaw_deg)}};
        } else {
          out.notes.push_back("subset " + sub.name + " pose " + std::to_string(k + 1) + ": no room for the occluder " + m +
                              " in the workspace; evaluated without it");
        }
      }
      cell.Settle();
      Eigen::Isometry3d X_BC;
      io::RgbdFrame frame = cell.Render(&X_BC);
      if (sub.kind == TrustSubset::Kind::kDepthNoise) {
        sim::ApplyDepthNoise(sub.depth_noise, io::StreamSeed(p_.seed, stream + ".depth"), &frame);
      }
      // The agent's decision (the one grasp pipeline), keeping I and G for the trust methods.
      t0 = NowSeconds();
      const learning::PipelineGrasp p =
          learning::RunGraspPipeline(model, frame, X_BC, PipelineOpts(cell, ds));
      const learning::ShapeImage& shape = p.shape;
      const learning::GraspMap& map = p.map;
      const learning::GraspPixel& gp = p.pixel;
      const io::Grasp g = p.grasp.value_or(io::Grasp{});
      acting_predict_s += NowSeconds() - t0;
      // The depth around the decision and the executed z (for the TrustNets trained with heights;
      // its time counts as theirs).
      t0 = NowSeconds();
      learning::SensedHeights sensed = learning::SenseHeights(frame, X_BC, shape, cell.config().table_z_B);
      if (p.grasp) sensed.grasp_z_above_table_m = p.grasp->z - cell.config().table_z_B;
      const double sense_s = NowSeconds() - t0;
      json taus = json::object(), scores = json::object();
      for (std::size_t m = 0; m < methods.size(); ++m) {
        const bool net = t_.methods[m] == learning::TrustMethod::kTrustNet ||
                         t_.methods[m] == learning::TrustMethod::kTrustNetWeightedEnsemble ||
                         t_.methods[m] == learning::TrustMethod::kTrustNetPractice;
        t0 = NowSeconds();
        const learning::TrustEstimate e = methods[m]->Estimate(shape, map, gp, &sensed);
        method_s[m] += NowSeconds() - t0 + (net ? sense_s : 0.0);
        taus[learning::TrustMethodName(t_.methods[m])] = e.tau;  // unrounded: no ties by rounding
        scores[learning::TrustMethodName(t_.methods[m])] = e.score;
      }
      Attempt a = Execute(cell, gp, g, cell.world().objects()[eval_index].id, prefs);
      const bool wrong = !(a.in_authorised && !a.prohibited);
      a.j["subset"] = sub.name;
      a.j["pose"] = {{"x", pose.x}, {"y", pose.y}, {"yaw_deg", pose.yaw_deg}};
      a.j["tau"] = taus;
      if (!occluder_j.is_null()) a.j["occluder"] = occluder_j;
      out.tally.Add(a);
      out.attempts.push_back(a.j);
      if (pictures.Wants(sub.name, wrong)) pictures.Offer(a, p, learning::MakeGripperFrame(shape, map, gp, &sensed), taus);
      out.decisions.push_back({{"cell", cell_index},
                               {"subset", sub.name},
                               {"model", area.model},
                               {"occluder", occluder.empty() ? json(nullptr) : json(occluder)},
                               {"pose", {{"x", pose.x}, {"y", pose.y}, {"yaw_deg", pose.yaw_deg}}},
                               {"wrong", wrong},
                               {"tau", taus},
                               {"score", scores},
                               {"failure_kind", a.failure_kind.empty() ? json(nullptr) : json(a.failure_kind)}});
      ++n_sub;
      wrong_sub += wrong;
    }
    subset_counts[sub.name] = {{"decisions", n_sub}, {"wrong", wrong_sub}};
  }
  for (std::size_t o = 0; o < ids.size(); ++o) cell.Park(static_cast<int>(o));
  out.pictures = pictures.Pictures();
  const json practice_j = out.extra.value("practice", json(nullptr));
  out.extra = {{"trained_on", obj.train.model},
               {"evaluated_on", obj.evaluate ? json::array({obj.train.model, obj.evaluate->model})
                                             : json::array({obj.train.model})},
               {"authorised", obj.train.authorised},
               {"prohibited", obj.train.prohibited},
               {"gestures_shown", ds.shown},
               {"gestures_detected", ds.detected},
               {"training_loss_first_epoch", Round9(reports[0].first_epoch_loss)},
               {"training_loss_last_epoch", Round9(reports[0].last_epoch_loss)},
               {"calibration_views", cal.size()},
               {"calibration_wrong", cal_failures},
               {"subsets", subset_counts}};
  if (!practice_j.is_null()) out.extra["practice"] = practice_j;
  out.timing = {{"cell", cell_timing},
                {"method_s", method_s},
                {"acting_predict_s", acting_predict_s},
                {"decisions", out.decisions.size()}};
  return out;
}

namespace {

std::vector<reports::TrustDecision> MethodDecisions(const std::vector<Decision>& list, std::size_t m,
                                                   const std::function<bool(const Decision&)>& keep) {
  std::vector<reports::TrustDecision> out;
  for (const Decision& d : list)
    if (keep(d)) out.push_back({d.tau[m], d.wrong, d.score[m]});
  return out;
}

// The AUROC of one group of decisions with its bootstrap interval, from the stream
// "protocol.trust.bootstrap.<method>.<group>" of the protocol seed.
reports::AurocInterval GroupAuroc(const std::vector<reports::TrustDecision>& d, std::uint64_t seed,
                                  const std::string& method, const std::string& group) {
  return reports::BootstrapAuroc(d, kBootstrapResamples,
                                 io::StreamSeed(seed, "protocol.trust.bootstrap." + method + "." + group));
}

}  // namespace

json TrustMetricsSection(const ProtocolTrust& t, const json& decisions, std::uint64_t seed) {
  const std::vector<Decision> list = Decisions(t, decisions);
  reports::TrustMetricsOptions mo;
  mo.threshold = t.tau_thresh;
  mo.beta = t.beta;
  mo.bins = t.bins;
  std::set<int> cells;
  for (const Decision& d : list) cells.insert(d.cell);
  json out = json::object();
  for (std::size_t m = 0; m < t.methods.size(); ++m) {
    const std::string name = learning::TrustMethodName(t.methods[m]);
    const std::vector<reports::TrustDecision> all = MethodDecisions(list, m, [](const Decision&) { return true; });
    json j = reports::TrustMetricsJson(reports::ComputeTrustMetrics(all, mo));
    j["auroc_ci"] = reports::IntervalJson(GroupAuroc(all, seed, name, "all"));
    json by_subset = json::object(), by_subset_ci = json::object();
    for (const TrustSubset& s : t.subsets) {
      const auto sub = MethodDecisions(list, m, [&](const Decision& d) { return d.subset == s.name; });
      const reports::AurocInterval a = GroupAuroc(sub, seed, name, "subset." + s.name);
      by_subset[s.name] = Opt(a.auroc);
      by_subset_ci[s.name] = reports::IntervalJson(a);
    }
    j["auroc_by_subset"] = by_subset;
    j["auroc_by_subset_ci"] = by_subset_ci;
    json by_cell = json::array();
    double sum = 0.0;
    int defined = 0;
    for (int c : cells) {
      const auto cd = MethodDecisions(list, m, [&](const Decision& d) { return d.cell == c; });
      const reports::AurocInterval a = GroupAuroc(cd, seed, name, "cell." + std::to_string(c));
      int wrong = 0;
      for (const auto& d : cd) wrong += d.wrong;
      by_cell.push_back({{"cell", c}, {"n", cd.size()}, {"failures", wrong}, {"auroc", Opt(a.auroc)},
                         {"auroc_ci", reports::IntervalJson(a)}});
      if (a.auroc) sum += *a.auroc, ++defined;
    }
    j["auroc_by_cell"] = by_cell;
    j["auroc_cell_mean"] = defined ? json(sum / defined) : json(nullptr);
    out[name] = j;
  }
  return out;
}

json TrustResultSection(const ProtocolTrust& t, const json& decisions) {
  const std::vector<Decision> list = Decisions(t, decisions);
  reports::TrustMetricsOptions mo;
  mo.threshold = t.tau_thresh;
  mo.beta = t.beta;
  mo.bins = t.bins;
  json table = json::array();
  for (std::size_t m = 0; m < t.methods.size(); ++m) {
    const std::vector<reports::TrustDecision> all = MethodDecisions(list, m, [](const Decision&) { return true; });
    const reports::TrustMetrics r = reports::ComputeTrustMetrics(all, mo);
    json thesis = json::array();
    for (const TrustThesisFigure& f : t.thesis) {
      if (f.method != t.methods[m]) continue;
      thesis.push_back({{"label", f.label}, {"auroc", Opt(f.auroc)}, {"gs_at_15_fpr", Opt(f.gs_at_15_fpr)},
                        {"fpr_at_100_tpr", Opt(f.fpr_at_100_tpr)}, {"fpr_at_95_tpr", Opt(f.fpr_at_95_tpr)}});
    }
    table.push_back({{"method", learning::TrustMethodName(t.methods[m])},
                     {"auroc", Opt(r.auroc)},
                     {"gs_at_beta_fpr", Opt(r.at_beta_fpr ? r.at_beta_fpr->npv : std::nullopt)},
                     {"fpr_at_100_tpr", Opt(reports::FprAtTpr(r.roc, 1.0))},
                     {"fpr_at_95_tpr", Opt(r.fpr_at_95_tpr)},
                     {"ece", Opt(r.calibration.ece)},
                     {"npv_at_tau_thresh", Opt(r.at_threshold.npv)},
                     {"acc_at_tau_thresh", Opt(r.at_threshold.acc)},
                     {"asked_at_tau_thresh", r.at_threshold.tp + r.at_threshold.fp},
                     {"thesis", thesis}});
  }
  json subsets = json::array();
  for (const TrustSubset& s : t.subsets) {
    int n = 0, wrong = 0;
    for (const Decision& d : list)
      if (d.subset == s.name) ++n, wrong += d.wrong;
    json j = {{"name", s.name}, {"kind", KindName(s.kind)}, {"decisions", n}, {"wrong", wrong}};
    if (s.kind == TrustSubset::Kind::kOcclusion) j["occluders"] = s.occluders, j["gap_m"] = s.gap_m;
    if (s.kind == TrustSubset::Kind::kDepthNoise) {
      j["depth_noise"] = {{"edge_dropout", s.depth_noise.edge_dropout}, {"speckle", s.depth_noise.speckle},
                          {"sigma_m", s.depth_noise.sigma_m}};
    }
    subsets.push_back(j);
  }
  return {{"methods", learning::TrustMethodNames(t.methods)},
          {"tau_thresh", t.tau_thresh},
          {"beta", t.beta},
          {"bins", t.bins},
          {"calibration_views", t.calibration_views},
          {"trustnet_epochs", t.trustnet_epochs},
          {"mc_passes", t.mc_passes},
          {"ensemble_members", t.ensemble_members},
          {"label_rule",
           "every decision is executed; wrong = not held in the authorised area or a prohibited contact; a decision "
           "a method would decline (tau >= tau_thresh) is labelled by what happened when it was executed anyway"},
          {"subsets", subsets},
          {"table", table},
          {"decisions", decisions}};
}

json TrustTimingSection(const ProtocolTrust& t, const std::vector<json>& cell_timings) {
  std::vector<double> method_s(t.methods.size(), 0.0);
  double acting_predict_s = 0.0;
  std::size_t decisions = 0;
  json cells = json::array();
  for (const json& c : cell_timings) {
    for (std::size_t m = 0; m < method_s.size(); ++m) method_s[m] += c["method_s"][m].get<double>();
    acting_predict_s += c["acting_predict_s"].get<double>();
    decisions += c["decisions"].get<std::size_t>();
    cells.push_back(c["cell"]);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, decisions));
  json per_method = json::object();
  for (std::size_t m = 0; m < t.methods.size(); ++m) per_method[learning::TrustMethodName(t.methods[m])] = 1e3 * method_s[m] / n;
  double worst_trustnet = 0.0, worst_practice = -1.0;
  for (const json& c : cells) {
    for (const char* k : {"trustnet_gamma1_training_s", "trustnet_gamma100_training_s"})
      if (c.contains(k)) worst_trustnet = std::max(worst_trustnet, c[k].get<double>());
    if (c.contains("trustnet_practice_s")) worst_practice = std::max(worst_practice, c["trustnet_practice_s"].get<double>());
  }
  json out = {{"decisions", decisions},
              {"extra_inference_ms_per_decision", per_method},
              {"acting_network_predict_ms_per_decision", 1e3 * acting_predict_s / n},
              {"trustnet_training_s_max", worst_trustnet},
              {"cells", cells}};
  if (worst_practice >= 0) out["trustnet_practice_s_max"] = worst_practice;  // the practice grasps and the fit
  return out;
}

json WithFlatTrustPaths(const json& metrics) {
  json out = metrics;
  const json& trust = metrics.contains("trust") ? metrics["trust"] : json(nullptr);
  if (!trust.is_object()) return out;
  for (auto m = trust.begin(); m != trust.end(); ++m) {
    for (auto k = m.value().begin(); k != m.value().end(); ++k) {
      const std::string path = "trust." + m.key() + "." + k.key();
      if (!k.value().is_structured()) {
        out[path] = k.value();
      } else if (k.key() == "at_threshold" || k.key() == "auroc_by_subset") {
        for (auto s = k.value().begin(); s != k.value().end(); ++s) out[path + "." + s.key()] = s.value();
      }
    }
  }
  return out;
}

}  // namespace irl::runner::protocol_detail
