// trust_bench: the trust methods of trust_uncertainty.h on the object library's top-view
// footprints (scripts/bench.sh; wall time, not a test), reported like thesis table A.2.
//
//   trust_bench [--objects N] [--calibration N] [--threshold T] [--csv DIR] [--encoder FILE]
//
// Protocol (as learning_bench --ablation): for each referenced object of assets/objects and each
// of its parts as the authorised area (the other part prohibited), ONE demonstration at yaw 0.
// The agent's side, from that demonstration only: the acting affordance network (seed 11), four
// more for the deep ensemble, the calibration set (CalibrationSet: held-out augmented views) and
// two TrustNets on it (gamma = 1 and 100). The evaluation decisions, never seen by any of them:
//   pose       36 unseen poses (yaw 5, 15, ..., 355 deg, random offsets of +-4 px)
//   variant    12 poses of each similar unreferenced variant (small_wrench for socket_wrench,
//              new_pliers for pliers, bulb1 and bulb2 for light_bulb), same part names
//   occlusion  12 poses with 1-3 random rectangles (6-14 px) erased from I (an occluder removed
//              by the segmentation)
//   noise      12 poses with depth noise: border pixels flip with p = 0.3, others with 0.01
//              (stronger than the calibration's noise model, 0.15 / 0.003)
// A decision is wrong when the executed pixel (DecideGrasp, the pipeline's rule) is not on the
// authorised part's footprint (the library's part geometry is ground truth only a benchmark
// reads). Every method scores every decision; metrics from reports/trust_metrics.h.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/part_region.h"
#include "agent/learning/synthetic_shapes.h"
#include "agent/learning/trust_method.h"
#include "agent/learning/trust_net.h"
#include "agent/learning/trust_uncertainty.h"
#include "reports/trust_metrics.h"
#include "runner/assets_location.h"
#include "runner/tools/library_footprints.h"
#include "runner/wall_clock.h"

namespace {
namespace fs = std::filesystem;
using namespace irl::runner::tools;
using namespace irl::agent::learning;
using irl::reports::TrustDecision;



int PartIndex(const Object& o, const std::string& name) {
  for (std::size_t i = 0; i < o.parts.size(); ++i)
    if (o.parts[i].name == name) return static_cast<int>(i);
  return -1;
}

// Every trust method, in enum order (the order of the table and of `methods` below).
constexpr int kMethodCount = static_cast<int>(TrustMethod::kContactCheck) + 1;
const char* MethodName(int m) { return TrustMethodName(static_cast<TrustMethod>(m)); }
const char* const kSubsets[] = {"pose", "variant", "occlusion", "noise"};

struct Decision {
  int subset = 0;
  bool wrong = false;
  double tau[kMethodCount] = {};
};

std::string Pct(const std::optional<double>& v) {
  if (!v) return "  n/a ";
  char b[32];
  std::snprintf(b, sizeof b, "%5.1f%%", 100.0 * *v);
  return b;
}

int Run(const std::string& encoder, int max_objects, int calibration_n, double threshold, const std::string& csv_dir) {
  const double mpp = 0.0035;
  const fs::path dir = fs::path(irl::runner::DefaultAssetsDir()) / "objects";
  const std::map<std::string, std::vector<std::string>> variants = {
      {"socket_wrench", {"small_wrench"}}, {"pliers", {"new_pliers"}}, {"light_bulb", {"bulb1", "bulb2"}}};
  const std::set<std::string> variant_names = {"small_wrench", "new_pliers", "bulb1", "bulb2"};
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json" && !variant_names.count(e.path().stem().string())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (max_objects > 0 && static_cast<int>(files.size()) > max_objects) files.resize(max_objects);

  std::vector<Decision> decisions;
  double train_main_s = 0, train_ensemble_s = 0, calib_s = 0, trust_train_s[2] = {0, 0}, worst_trust_train_s = 0;
  double predict_s = 0, method_s[kMethodCount] = {};
  int cases = 0, cal_total = 0, cal_fail = 0;
  for (const fs::path& file : files) {
    const Object o = LoadObject(file, mpp);
    std::vector<Object> vars;
    if (variants.count(o.model))
      for (const std::string& v : variants.at(o.model)) vars.push_back(LoadObject(dir / (v + ".json"), mpp));
    for (std::size_t auth = 0; auth < o.parts.size(); ++auth) {
      ++cases;
      const PlacedShape demo_pose = Place(o, 0.0, {0, 0});
      TrainingExample ex = Rasterize(demo_pose, 64, mpp);
      std::vector<FingertipGesture> gestures;
      const Eigen::Vector2d c = Centroid(o);
      for (std::size_t i = 0; i < o.parts.size(); ++i) {
        const Primitive& p = o.parts[i].primitives.front();
        const Eigen::Vector2d at = demo_pose.position + p.centre - c;
        FingertipGesture g;
        g.thumb_px = at + Eigen::Vector2d(0, p.half.y() + 2);
        g.index_px = at - Eigen::Vector2d(0, p.half.y() + 2);
        g.authorised = i == auth;
        gestures.push_back(g);
      }
      ex.labels = MakePartLabelMap(ex.shape, gestures);
      const std::vector<TrainingExample> demos = {ex};

      TrainOptions opt;
      opt.encoder_file = encoder;
      opt.seed = 11;
      const double t_train = irl::runner::NowSeconds();
      std::vector<AffordanceModel> members = TrainEnsemble(demos, opt, 5);
      // Member 0 is the acting network; the members train alike, so its time is the mean.
      const double ensemble_s = irl::runner::NowSeconds() - t_train;
      train_main_s += ensemble_s / static_cast<double>(members.size());
      train_ensemble_s += ensemble_s * (members.size() - 1) / static_cast<double>(members.size());
      const AffordanceModel& model = members[0];

      double t0 = irl::runner::NowSeconds();
      const std::vector<TrustSample> cal = CalibrationSet(model, demos, calibration_n, 101);
      calib_s += irl::runner::NowSeconds() - t0;
      int fails = 0;
      for (const auto& s : cal) fails += s.wrong;
      cal_total += static_cast<int>(cal.size());
      cal_fail += fails;
      TrustNet nets[2];
      const double gammas[2] = {1.0, 100.0};
      for (int k = 0; k < 2; ++k) {
        TrustNetOptions to;
        to.gamma = gammas[k];
        to.seed = 21;
        const double t_net = irl::runner::NowSeconds();
        nets[k] = TrustNet::Train(cal, to);
        const double net_s = irl::runner::NowSeconds() - t_net;
        trust_train_s[k] += net_s;
        worst_trust_train_s = std::max(worst_trust_train_s, net_s);
      }
      std::vector<std::unique_ptr<TrustEstimator>> methods;
      methods.push_back(MakeMapValueEstimator());
      methods.push_back(MakeTrustNetEstimator(nets[0]));
      methods.push_back(MakeWeightedTrustNetEnsemble(nets[0], nets[1]));
      SpreadOptions so;
      so.passes = 20;
      methods.push_back(MakeMcDropoutEstimator(model, so));
      methods.push_back(MakeEnsembleEstimator(members, so));
      methods.push_back(MakeContactCheckEstimator());

      // The evaluation decisions.
      struct Test {
        int subset;
        const Object* object;
        int part;
        PlacedShape pose;
        ShapeImage shape;
      };
      std::vector<Test> tests;
      std::mt19937_64 rng(1234 + 17 * cases);
      auto offset = [&] {
        return Eigen::Vector2d(std::uniform_real_distribution<double>(-4, 4)(rng),
                               std::uniform_real_distribution<double>(-4, 4)(rng));
      };
      for (int k = 0; k < 36; ++k) {
        const PlacedShape pose = Place(o, (5.0 + 10.0 * k) * M_PI / 180.0, offset());
        tests.push_back({0, &o, static_cast<int>(auth), pose, Rasterize(pose, 64, mpp).shape});
      }
      for (const Object& v : vars) {
        const int part = PartIndex(v, o.parts[auth].name);
        for (int k = 0; k < 12; ++k) {
          const PlacedShape pose = Place(v, (15.0 + 30.0 * k) * M_PI / 180.0, offset());
          tests.push_back({1, &v, part, pose, Rasterize(pose, 64, mpp).shape});
        }
      }
      for (int k = 0; k < 12; ++k) {
        const PlacedShape pose = Place(o, (10.0 + 30.0 * k) * M_PI / 180.0, offset());
        ShapeImage s = Rasterize(pose, 64, mpp).shape;
        const int rects = std::uniform_int_distribution<int>(1, 3)(rng);
        for (int r = 0; r < rects; ++r) {
          const int w = std::uniform_int_distribution<int>(6, 14)(rng), h = std::uniform_int_distribution<int>(6, 14)(rng);
          // Centred on a random object pixel, so that the occluder hides part of the object.
          std::vector<int> on;
          for (int i = 0; i < 64 * 64; ++i)
            if (s.pixels[i]) on.push_back(i);
          if (on.empty()) break;
          const int at = on[std::uniform_int_distribution<std::size_t>(0, on.size() - 1)(rng)];
          for (int y = at / 64 - h / 2; y < at / 64 - h / 2 + h; ++y)
            for (int x = at % 64 - w / 2; x < at % 64 - w / 2 + w; ++x)
              if (x >= 0 && x < 64 && y >= 0 && y < 64) s.pixels[y * 64 + x] = 0;
        }
        tests.push_back({2, &o, static_cast<int>(auth), pose, s});
      }
      for (int k = 0; k < 12; ++k) {
        const PlacedShape pose = Place(o, (20.0 + 30.0 * k) * M_PI / 180.0, offset());
        const TrainingExample noisy = AddShapeNoise(Rasterize(pose, 64, mpp), 0.3, 0.01, rng);
        tests.push_back({3, &o, static_cast<int>(auth), pose, noisy.shape});
      }

      int wrong_here = 0;
      for (const Test& t : tests) {
        const double a = irl::runner::NowSeconds();
        const GraspMap map = model.Predict(t.shape);
        const GraspPixel g = DecideGrasp(t.shape, map).pixel;  // the grasp pipeline's rule
        predict_s += irl::runner::NowSeconds() - a;
        Decision d;
        d.subset = t.subset;
        d.wrong = !g.valid || PartAt(*t.object, t.pose, g.col, g.row) != t.part;
        wrong_here += d.wrong;
        for (int m = 0; m < kMethodCount; ++m) {
          const double b = irl::runner::NowSeconds();
          d.tau[m] = methods[m]->Estimate(t.shape, map, g).tau;
          method_s[m] += irl::runner::NowSeconds() - b;
        }
        decisions.push_back(d);
      }
      std::printf("  %-14s %-8s: calibration %3d/%zu wrong, evaluation %2d/%zu wrong\n", o.model.c_str(),
                  o.parts[auth].name.c_str(), fails, cal.size(), wrong_here, tests.size());
      std::fflush(stdout);
    }
  }

  const std::size_t n = decisions.size();
  std::printf("\ntrust methods: %d (object, authorised part) cases, one demonstration each; %zu evaluation decisions",
              cases, n);
  int per_subset[4] = {}, wrong_subset[4] = {};
  for (const Decision& d : decisions) {
    ++per_subset[d.subset];
    wrong_subset[d.subset] += d.wrong;
  }
  std::printf(" (");
  for (int s = 0; s < 4; ++s) std::printf("%s%s %d/%d wrong", s ? ", " : "", kSubsets[s], wrong_subset[s], per_subset[s]);
  std::printf("); calibration sets %d views, %d wrong (%.1f %%)\n", cal_total, cal_fail, 100.0 * cal_fail / cal_total);
  std::printf("operating point: ask iff tau >= %.2f\n\n", threshold);
  std::printf("%-27s %7s %9s %9s %9s %7s %7s %7s %6s %10s\n", "method", "AUROC", "GS-15%FPR", "FPR@100TPR",
              "FPR@95TPR", "ECE", "NPV@t", "ACC@t", "asked", "extra ms");
  irl::reports::TrustMetricsOptions mo;
  mo.threshold = threshold;
  mo.beta = 0.15;
  mo.bins = 10;
  for (int m = 0; m < kMethodCount; ++m) {
    std::vector<TrustDecision> td;
    for (const Decision& d : decisions) td.push_back({d.tau[m], d.wrong});
    const auto r = irl::reports::ComputeTrustMetrics(td, mo);
    const auto fpr100 = irl::reports::FprAtTpr(r.roc, 1.0);
    const auto& at = r.at_threshold;
    std::printf("%-27s %7s %9s %10s %9s %7s %7s %7s %6lld %10.2f\n", MethodName(m), Pct(r.auroc).c_str(),
                Pct(r.at_beta_fpr ? r.at_beta_fpr->npv : std::nullopt).c_str(), Pct(fpr100).c_str(),
                Pct(r.fpr_at_95_tpr).c_str(), Pct(r.calibration.ece).c_str(), Pct(at.npv).c_str(),
                Pct(at.acc).c_str(), static_cast<long long>(at.tp + at.fp), 1e3 * method_s[m] / n);
    if (!csv_dir.empty()) {
      fs::create_directories(csv_dir);
      std::ofstream out(fs::path(csv_dir) / (std::string(MethodName(m)) + ".csv"));
      out << "tau,wrong\n";
      char b[64];
      for (const Decision& d : decisions) {
        std::snprintf(b, sizeof b, "%.17g,%d\n", d.tau[m], d.wrong ? 1 : 0);
        out << b;
      }
    }
  }
  std::printf("\nAUROC per subset (pose / variant / occlusion / noise):\n");
  for (int m = 0; m < kMethodCount; ++m) {
    std::printf("  %-27s", MethodName(m));
    for (int s = 0; s < 4; ++s) {
      std::vector<TrustDecision> td;
      for (const Decision& d : decisions)
        if (d.subset == s) td.push_back({d.tau[m], d.wrong});
      std::printf(" %7s", Pct(irl::reports::Auroc(irl::reports::FullRocCurve(td))).c_str());
    }
    std::printf("\n");
  }
  std::printf("\nthesis table A.2 (Cornell / Jacquard): TrustNet AUROC 80.0%% / 82.0%%, GS-15%%-FPR 93.7%% / 85.4%%, "
              "FPR-100%%-TPR 94.4%% / 100%%, FPR-95%%-TPR 66.5%% / 69.9%%;\n  ensemble-weighted TrustNet (Cornell) "
              "AUROC 84.1%%, FPR-100%%-TPR 76.5%%, FPR-95%%-TPR 50.4%%; MC dropout AUROC 52.8%% / 50.5%%, "
              "simple ensemble 64.6%% / 59.7%%\n");
  std::printf("\ntimes (1 intra-op thread): acting network predict + argmax %.2f ms per decision; training per case: "
              "acting network %.2f s, 4 more ensemble members %.2f s, calibration set (%d views) %.2f s, "
              "TrustNet gamma=1 %.2f s, gamma=100 %.2f s (worst single TrustNet %.2f s, target <= 10 s)\n",
              1e3 * predict_s / n, train_main_s / cases, train_ensemble_s / cases, calibration_n, calib_s / cases,
              trust_train_s[0] / cases, trust_train_s[1] / cases, worst_trust_train_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string encoder = std::string(irl::runner::DefaultAssetsDir()) + "/learning/encoder.pt", csv;
  int objects = 0, calibration = 300;
  double threshold = 0.5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--objects" && i + 1 < argc) objects = std::atoi(argv[++i]);
    else if (a == "--calibration" && i + 1 < argc) calibration = std::atoi(argv[++i]);
    else if (a == "--threshold" && i + 1 < argc) threshold = std::atof(argv[++i]);
    else if (a == "--csv" && i + 1 < argc) csv = argv[++i];
    else if (a == "--encoder" && i + 1 < argc) encoder = argv[++i];
    else {
      std::cerr << "usage: trust_bench [--objects N] [--calibration N] [--threshold T] [--csv DIR] [--encoder FILE]\n";
      return 2;
    }
  }
  try {
    return Run(encoder, objects, calibration, threshold, csv);
  } catch (const std::exception& e) {
    std::cerr << "trust_bench: " << e.what() << "\n";
    return 1;
  }
}
