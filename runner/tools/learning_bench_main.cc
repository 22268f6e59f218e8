// learning_bench: figures for scripts/bench.sh (wall time, not a test).
//
//   learning_bench [--encoder FILE]             training time per model from 1, 2 and 3 demonstrations
//                                               (the default TrainOptions: online augmentation, the
//                                               budget per demonstration) and per-image inference
//                                               + grasp time on a synthetic wrist depth frame
//   learning_bench --ablation [--encoder FILE] [--objects N] [--threads T] [--band-labels]
//       the thesis 4.3.3-II protocol on the top-view footprints of the object library
//       (assets/objects/*.json: boxes, cylinders, spheres, capsules seen from above): for each object
//       and each part as the authorised area (the other part prohibited), one demonstration at yaw 0,
//       then the argmax on 36 unseen poses (yaw 5, 15, ..., 355 deg, random offsets); a pose counts
//       when the argmax lies on the authorised part. Modes: pretrained frozen encoder (default),
//       pretrained + fine-tuned, no pretraining (random init, trained end to end), and the
//       unweighted loss (table 4.4). Labels: each gesture grown to its part (MakePartLabelMap), or
//       with --band-labels the 12 mm band around the thumb-index segment (MakeLabelMap). The
//       footprints use the library's part geometry as ground truth, which only a benchmark may read.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/part_region.h"
#include "agent/learning/synthetic_shapes.h"
#include "runner/assets_location.h"
#include "runner/tools/library_footprints.h"
#include "runner/wall_clock.h"

namespace {
namespace fs = std::filesystem;
using namespace irl::runner::tools;
using namespace irl::agent::learning;


// A synthetic wrist frame: camera 0.55 m above the table looking straight down (z_C = -z_B,
// x_C = -y_B), a hammer-like object of two boxes (15 mm and 20 mm tall) at the image centre.
struct Scene {
  irl::io::RgbdFrame frame;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
};

Scene MakeScene(double yaw) {
  Scene s;
  auto& k = s.frame.intrinsics;
  k.width = 640;
  k.height = 360;
  k.fy = 180.0 / std::tan(21.0 * M_PI / 180.0);
  k.fx = k.fy;
  k.cx = 319.5;
  k.cy = 179.5;
  Eigen::Matrix3d R;
  R << 0, -1, 0, -1, 0, 0, 0, 0, -1;  // columns: x_C, y_C, z_C in B
  s.X_BC.linear() = R;
  s.X_BC.translation() = Eigen::Vector3d(0.75, 0.0, 0.55);
  s.frame.rgb.assign(3 * k.width * k.height, 128);
  s.frame.depth.assign(k.width * k.height, 0.0f);
  const double c = std::cos(yaw), sn = std::sin(yaw);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray = s.X_BC.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double depth = 0.55;  // table plane z = 0
      for (double h : {0.02, 0.015}) {
        const double t = (h - 0.55) / ray.z();
        const Eigen::Vector3d p = s.X_BC.translation() + t * ray;
        const double dx = p.x() - 0.75, dy = p.y();
        const double ox = c * dx + sn * dy, oy = -sn * dx + c * dy;
        const bool in = h == 0.02 ? (std::abs(ox - 0.05) < 0.01 && std::abs(oy) < 0.03)
                                  : (std::abs(ox + 0.01) < 0.06 && std::abs(oy) < 0.008);
        if (in) {
          depth = 0.55 - h;
          break;
        }
      }
      s.frame.depth[v * k.width + u] = static_cast<float>(depth);
    }
  return s;
}

TrainingExample HammerExample(double yaw) {
  PlacedShape h = HammerShape(36, 6, 20, 7, 1, true);
  h.position = {31.5, 31.5};
  h.yaw_rad = yaw;
  return Rasterize(h, 64, 0.0035);
}

int Timing(const std::string& encoder, int threads) {
  TrainOptions o;
  o.encoder_file = encoder;
  o.threads = threads;
  o.seed = 7;
  // 1, 2 and 3 demonstrations: the hammer at three yaws (the budget grows with them).
  const std::vector<TrainingExample> all_demos = {HammerExample(0.3), HammerExample(2.4), HammerExample(4.4)};
  AffordanceModel model;
  TrainReport rep;
  for (std::size_t n = 1; n <= all_demos.size(); ++n) {
    const std::vector<TrainingExample> demos(all_demos.begin(), all_demos.begin() + n);
    const double t0 = irl::runner::NowSeconds();
    AffordanceModel trained = AffordanceModel::Train(demos, o, &rep);
    const double train_s = irl::runner::NowSeconds() - t0;
    if (n == 1) model = trained;
    std::printf("learning: train one model from %zu demonstration(s), %d tuples per demonstration x %d epochs "
                "(%d tuples, %d steps, %d/%d trainable params, %d thread): %.2f s%s; loss %.4f -> %.4f\n",
                n, o.tuples_per_demonstration, o.epochs, rep.tuples, rep.steps, rep.trainable_parameters,
                rep.total_parameters, threads, train_s, n == all_demos.size() ? " (target <= 10 s)" : "",
                rep.first_epoch_loss, rep.last_epoch_loss);
  }
  const std::vector<TrainingExample> demos = {all_demos.front()};
  TrainOptions scratch = o;
  scratch.use_pretrained = false;
  const double t1 = irl::runner::NowSeconds();
  AffordanceModel::Train(demos, scratch, &rep);
  std::printf("learning: train without pretrained encoder (end to end, %d params): %.2f s\n",
              rep.trainable_parameters, irl::runner::NowSeconds() - t1);
  const std::string bytes = model.Save();
  std::printf("learning: saved model %zu bytes\n", bytes.size());

  // Per image: shape from depth + predict + argmax/PCA + conversion to B.
  const int images = 40;
  std::vector<Scene> scenes;
  for (int i = 0; i < images; ++i) scenes.push_back(MakeScene(0.15 * i));
  ShapeOptions so;
  GraspHeightOptions ho;
  double sum_shape = 0, sum_predict = 0, sum_grasp = 0, worst = 0;
  for (const Scene& s : scenes) {
    const double a = irl::runner::NowSeconds();
    const ShapeImage shape = ShapeFromDepth(s.frame, s.X_BC, so);
    const double b = irl::runner::NowSeconds();
    const GraspMap map = model.Predict(shape);
    const double c = irl::runner::NowSeconds();
    const GraspPixel gp = GraspFromMap(shape, map);
    const irl::io::Grasp g = ToBaseGrasp(gp, s.frame, s.X_BC, ho);
    const double d = irl::runner::NowSeconds();
    (void)g;
    sum_shape += b - a;
    sum_predict += c - b;
    sum_grasp += d - c;
    worst = std::max(worst, d - a);
  }
  std::printf("learning: per image (640x360 depth, %d images): shape %.2f ms + predict %.2f ms + grasp %.2f ms "
              "= %.2f ms mean, %.2f ms worst (target <= 50 ms)\n",
              images, 1e3 * sum_shape / images, 1e3 * sum_predict / images, 1e3 * sum_grasp / images,
              1e3 * (sum_shape + sum_predict + sum_grasp) / images, 1e3 * worst);
  const ShapeImage shape = ShapeFromDepth(scenes[0].frame, scenes[0].X_BC, so);
  const double e = irl::runner::NowSeconds();
  model.PredictMcDropout(shape, 20, 1);
  std::printf("learning: MC dropout predict, T = 20 passes: %.2f ms\n", 1e3 * (irl::runner::NowSeconds() - e));
  return 0;
}

// --- ablation on library footprints -------------------------------------------------------------


int Ablation(const std::string& encoder, int max_objects, int threads, bool band_labels) {
  const double mpp = 0.0035;  // ShapeOptions' default crop pitch at 0.55 m (stride 3, fx 469)
  std::vector<Object> lib = LoadLibrary(fs::path(irl::runner::DefaultAssetsDir()) / "objects", mpp);
  if (max_objects > 0 && static_cast<int>(lib.size()) > max_objects) lib.resize(max_objects);
  struct Mode {
    const char* name;
    bool pretrained, finetune, weighted;
  };
  const Mode modes[] = {{"pretrained, frozen encoder", true, false, true},
                        {"pretrained, fine-tuned encoder", true, true, true},
                        {"no pretraining (random init, end to end)", false, true, true},
                        {"pretrained frozen, unweighted L2", true, false, false}};
  std::map<std::string, std::pair<int, int>> totals;
  std::map<std::string, double> times;
  for (const Object& o : lib) {
    for (std::size_t auth = 0; auth < o.parts.size(); ++auth) {
      // One demonstration at yaw 0: a gesture across the authorised part (thumb and index on
      // either side of it), a prohibited one across each other part.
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
      ex.labels = band_labels ? MakeLabelMap(ex.shape, gestures) : MakePartLabelMap(ex.shape, gestures);
      std::printf("  %-14s %-8s:", o.model.c_str(), o.parts[auth].name.c_str());
      for (const Mode& m : modes) {
        TrainOptions opt;
        opt.encoder_file = encoder;
        opt.use_pretrained = m.pretrained;
        opt.finetune_encoder = m.finetune;
        opt.weighted = m.weighted;
        opt.threads = threads;
        opt.seed = 11;
        const double t0 = irl::runner::NowSeconds();
        AffordanceModel model = AffordanceModel::Train({ex}, opt);
        times[m.name] += irl::runner::NowSeconds() - t0;
        std::mt19937_64 rng(1234);
        int ok = 0;
        const int poses = 36;
        for (int k = 0; k < poses; ++k) {
          const double yaw = (5.0 + 10.0 * k) * M_PI / 180.0;
          const Eigen::Vector2d off(std::uniform_real_distribution<double>(-4, 4)(rng),
                                    std::uniform_real_distribution<double>(-4, 4)(rng));
          const PlacedShape pose = Place(o, yaw, off);
          const TrainingExample test = Rasterize(pose, 64, mpp);
          const GraspPixel g = GraspFromMap(test.shape, model.Predict(test.shape));
          ok += g.valid && PartAt(o, pose, g.col, g.row) == static_cast<int>(auth);
        }
        totals[m.name].first += ok;
        totals[m.name].second += poses;
        std::printf("  %2d/%d", ok, poses);
        std::fflush(stdout);
      }
      std::printf("\n");
    }
  }
  std::printf("learning ablation (%zu objects, argmax on the authorised part over 36 unseen poses each):\n",
              lib.size());
  for (const Mode& m : modes) {
    const auto& t = totals[m.name];
    std::printf("  %-44s %5.1f %% (%d/%d), training %.1f s total\n", m.name, 100.0 * t.first / t.second, t.first,
                t.second, times[m.name]);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string encoder = std::string(irl::runner::DefaultAssetsDir()) + "/learning/encoder.pt";
  bool ablation = false, band_labels = false;
  int objects = 0, threads = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--ablation") ablation = true;
    else if (a == "--encoder" && i + 1 < argc) encoder = argv[++i];
    else if (a == "--objects" && i + 1 < argc) objects = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--band-labels") band_labels = true;
    else {
      std::cerr << "usage: learning_bench [--ablation [--objects N] [--band-labels]] [--encoder FILE] [--threads T]\n";
      return 2;
    }
  }
  try {
    return ablation ? Ablation(encoder, objects, threads, band_labels) : Timing(encoder, threads);
  } catch (const std::exception& e) {
    std::cerr << "learning_bench: " << e.what() << "\n";
    return 1;
  }
}
