// The grown part region (agent/learning/part_region.h) on rendered wrist frames of every library
// object: each object alone at the workspace centre at a few yaws, the arm at the observation
// pose; the virtual person's pinch of each named part (operators/pinch.h, with the protocols'
// 1.5 mm hand jitter) seen as a fingertip gesture; the region grown from the agent's shape I
// compared with the part's true mask in the same crop. Ground truth (test only): the crop pixels
// whose wrist depth changes when that part's geom is moved out of view, by the same half-of-the-
// block rule as the shape. The IoU table is printed; every part must reach 0.9 except the listed
// known misses, which must stay at their measured floor.
#include "agent/learning/part_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "operators/pinch.h"
#include "sim/io/seed.h"
#include "sim/state_edit.h"
#include "sim/world_spec.h"
#include "tests/agent/perception/rendered_cell.h"

namespace irl::agent::learning {
namespace {

using perception::testing::RenderedCell;

constexpr double kYawsDeg[] = {0.0, 35.0, 110.0};
constexpr double kTargetIoU = 0.9;

// Parts whose region misses the target, with the lowest IoU measured over the yaws (the test
// fails if one drops below it) and the cause.
struct KnownMiss {
  double floor;
  const char* cause;
};
const std::map<std::string, KnownMiss>& KnownMisses() {
  static const std::map<std::string, KnownMiss> m = {
      {"bulb1/foot", {0.84, "the globe's rounded end widens without a step; the neck cut lands 1-2 rows off"}},
      {"bulb2/foot", {0.76, "the same at the tube globe's rounded end"}},
      {"light_bulb/foot", {0.87, "the same at the globe"}},
      {"pliers/head", {0.86, "about one row of the 4 px wide head off at the handles (yaw 110)"}},
      {"screw/head", {0.33, "the head is 2 x 5 crop px; a one-pixel error is 10-20 % of it"}},
      {"screw/thread", {0.89, "one row of the head kept at the 3 px wide thread's junction (yaw 0)"}},
      {"screwdriver/handle", {0.36, "yaw 35: the walk stops early on both sides (not yet diagnosed)"}},
      {"socket_wrench/head", {0.86, "yaw 110: the round head keeps a few of the handle's pixels at the junction"}},
      {"small_wrench/handle", {0.70, "yaw 110: the walk stops early towards the handle's end (not yet diagnosed)"}},
  };
  return m;
}

struct Case {
  std::string model, part;
  double yaw_deg;
  double iou;
  int region_px, truth_px;
  PartRegion region;
};

// Full-image object mask of `frame` and the crop mask of `full` by ShapeFromDepth's rule (a crop
// pixel is set when at least half of its stride x stride block is).
std::vector<std::uint8_t> CropMask(const std::vector<std::uint8_t>& full, int w, int h, const ShapeImage& s) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(s.size) * s.size, 0);
  for (int row = 0; row < s.size; ++row)
    for (int col = 0; col < s.size; ++col) {
      int on = 0;
      for (int dv = 0; dv < s.stride; ++dv)
        for (int du = 0; du < s.stride; ++du) {
          const int u = s.origin_u + col * s.stride + du, v = s.origin_v + row * s.stride + dv;
          if (u >= 0 && u < w && v >= 0 && v < h) on += full[static_cast<std::size_t>(v) * w + u];
        }
      out[static_cast<std::size_t>(row) * s.size + col] = 2 * on >= s.stride * s.stride ? 1 : 0;
    }
  return out;
}

class PartRegionOnLibrary : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
    models_ = new std::vector<std::string>(lib.ModelNames());
    std::vector<std::tuple<std::string, double, double, double>> objects;
    for (std::size_t i = 0; i < models_->size(); ++i)
      objects.emplace_back((*models_)[i], -0.36 + 0.18 * (i % 5), i < 5 ? -0.25 : 0.25, 0.0);
    cell_ = new RenderedCell(objects);
    cell_->Park(sim::kThumbMarkerBody);
    cell_->Park(sim::kIndexMarkerBody);
    cases_ = new std::vector<Case>(Measure());
  }
  static void TearDownTestSuite() {
    delete cases_;
    delete cell_;
    delete models_;
  }

  // The object alone at the workspace centre (the others out of view), without stepping.
  static void Show(int object, double yaw_deg) {
    RenderedCell& c = *cell_;
    for (std::size_t o = 0; o < c.world->objects().size(); ++o) {
      const bool shown = static_cast<int>(o) == object;
      const Eigen::Vector3d p(sim::kWorkspaceCentreX + (shown ? 0.01 : 3.0 + o), sim::kWorkspaceCentreY - 0.02,
                              sim::kTableTopZ);
      sim::PlaceObject(*c.world, *c.state, static_cast<int>(o), sim::YawPose(p, shown ? yaw_deg * M_PI / 180.0 : 0.0));
    }
    sim::RefreshKinematics(*c.world, *c.state);
  }

  static std::vector<Case> Measure() {
    RenderedCell& c = *cell_;
    const int w = c.world->image_width(), h = c.world->image_height();
    ShapeOptions so;
    so.table_z_B = c.ToB(Eigen::Vector3d(0, 0, sim::kTableTopZ)).z();
    std::vector<Case> out;
    for (std::size_t o = 0; o < c.world->objects().size(); ++o) {
      const sim::ObjectIds& ids = c.world->objects()[o];
      for (double yaw : kYawsDeg) {
        Show(static_cast<int>(o), yaw);
        const io::RgbdFrame frame = c.Wrist();
        const ShapeImage shape = ShapeFromDepth(frame, c.X_BC, so);
        for (std::size_t p = 0; p < ids.part_names.size(); ++p) {
          const std::string& part = ids.part_names[p];
          // The true part: the pixels whose depth changes when its geom goes 5 m below the table.
          mjData* d = c.state->data();
          d->geom_xpos[3 * ids.part_geoms[p] + 2] -= 5.0;
          const io::RgbdFrame without = c.Wrist();
          sim::RefreshKinematics(*c.world, *c.state);
          std::vector<std::uint8_t> full(static_cast<std::size_t>(w) * h, 0);
          for (std::size_t i = 0; i < full.size(); ++i) full[i] = frame.depth[i] != without.depth[i];
          std::vector<std::uint8_t> truth = CropMask(full, w, h, shape);
          for (std::size_t i = 0; i < truth.size(); ++i) truth[i] = truth[i] && shape.pixels[i];

          std::mt19937_64 rng(io::StreamSeed(7, "part_region." + ids.id + "." + part + "." + std::to_string(yaw)));
          std::normal_distribution<double> noise(0.0, 0.0015);
          const auto jitter = [&] {
            const double x = noise(rng), y = noise(rng), z = noise(rng);
            return Eigen::Vector3d(x, y, 0.3 * z);
          };
          Eigen::Vector3d thumb_W, index_W;
          EXPECT_TRUE(operators::PinchPoints(*c.world, *c.state, static_cast<int>(o), part, jitter, &thumb_W, &index_W));
          const FingertipGesture g = GestureFromBase(c.ToB(thumb_W), c.ToB(index_W), true, frame.intrinsics, c.X_BC);
          Case k{ids.id, part, yaw, 0.0, 0, 0, GrowPartRegion(shape, g)};
          int inter = 0, uni = 0;
          for (std::size_t i = 0; i < truth.size(); ++i) {
            inter += k.region.mask[i] && truth[i];
            uni += k.region.mask[i] || truth[i];
            k.truth_px += truth[i];
          }
          k.region_px = k.region.pixels;
          k.iou = uni > 0 ? static_cast<double>(inter) / uni : 0.0;
          out.push_back(std::move(k));
        }
      }
    }
    return out;
  }

  static std::vector<std::string>* models_;
  static RenderedCell* cell_;
  static std::vector<Case>* cases_;
};
std::vector<std::string>* PartRegionOnLibrary::models_ = nullptr;
RenderedCell* PartRegionOnLibrary::cell_ = nullptr;
std::vector<Case>* PartRegionOnLibrary::cases_ = nullptr;

TEST_F(PartRegionOnLibrary, EveryPartReachesTheTargetOrItsKnownFloor) {
  std::printf("%-14s %-8s %5s %6s %6s %6s %6s %5s %-9s %-9s\n", "object", "part", "yaw", "IoU", "region", "truth",
              "band", "r0", "stop-", "stop+");
  for (const Case& k : *cases_) {
    std::printf("%-14s %-8s %5.0f %6.3f %6d %6d %6d %5.2f %-9s %-9s\n", k.model.c_str(), k.part.c_str(), k.yaw_deg,
                k.iou, k.region_px, k.truth_px, k.region.band_pixels, k.region.thickness_px,
                k.region.stop_minus.c_str(), k.region.stop_plus.c_str());
  }
  for (const Case& k : *cases_) {
    EXPECT_GT(k.truth_px, 0) << k.model << "/" << k.part << " is not seen at yaw " << k.yaw_deg;
    const auto miss = KnownMisses().find(k.model + "/" + k.part);
    const double floor = miss == KnownMisses().end() ? kTargetIoU : miss->second.floor;
    EXPECT_GE(k.iou, floor) << k.model << "/" << k.part << " at yaw " << k.yaw_deg;
  }
}

}  // namespace
}  // namespace irl::agent::learning
