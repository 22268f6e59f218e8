// The grown part region (agent/learning/part_region.h) on rendered wrist frames of every library
// object: each object alone at the workspace centre at a few yaws, the arm at the observation
// pose; the virtual person's pinch of each named part (operators/pinch.h, with the protocols'
// 1.5 mm hand jitter) seen as a fingertip gesture; the region grown from the agent's shape I
// compared with the part's true mask in the same crop. Ground truth (test only): the crop pixels
// whose wrist depth changes when that part's geom is moved out of view, by the same half-of-the-
// block rule as the shape. The IoU table is printed; every part must reach 0.9 except the listed
// known misses, which must stay at their measured floor (and leave the list once they reach 0.9).
// A drawn two-part shape checks the rule's cuts and the label map without rendering.
#include "agent/learning/part_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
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
      {"bolt/head", {0.15, "the head is 2-3 crop px wide; at yaw 110 the junction with the 5 px wide thread "
                           "holds no cut and the head's columns go with the thread"}},
      {"bolt/thread", {0.86, "yaws 35, 110: the junction columns of the head stay with the thread"}},
      {"bulb2/foot", {0.82, "the tube globe's rounded end meets the foot at the foot's width, so the silhouette "
                            "holds no cut there; the globe's first 1-2 columns go with the foot (yaws 35, 110)"}},
      {"nut/collar", {0.74, "the lock nut's collar stands on its hex: the top-view silhouette is one disc, "
                            "and a band across it cannot separate two concentric parts"}},
      {"nut/hex", {0.27, "the hex is the ring around the collar in the silhouette; see nut/collar"}},
      {"screw/head", {0.53, "the head is 2 x 5 crop px; at yaws 35 and 110 the junction column with the thread "
                            "(a chord between the head's and the thread's) stays with the head and one head "
                            "column is lost, and a one-pixel error is 10-20 % of it"}},
      {"screw/thread", {0.89, "yaw 0: one column of the head stays with the 3 px wide thread at the junction"}},
      {"socket_wrench/head", {0.86, "yaw 110: the round head keeps the handle's first column at the junction"}},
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

// The crop mask of a full-image mask by ShapeFromDepth's rule: a crop pixel is set when at least
// half of its stride x stride block of full-image pixels is.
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

// ---------------------------------------------------------------------------------------------
// A drawn screwdriver: an 8 px wide handle and a 2 px wide shaft, crop = image (stride 1).

ShapeImage DrawnScrewdriver() {
  ShapeImage s;
  s.size = 32;
  s.pixels.assign(32 * 32, 0);
  s.metres_per_px = 0.0035;
  for (int row = 12; row <= 19; ++row)
    for (int col = 4; col <= 17; ++col) s.pixels[row * 32 + col] = 1;
  for (int row = 15; row <= 16; ++row)
    for (int col = 18; col <= 29; ++col) s.pixels[row * 32 + col] = 1;
  return s;
}

bool InHandle(int col, int row) { return row >= 12 && row <= 19 && col >= 4 && col <= 17; }

// A pinch across the part at column `col` (the fingers 2 mm off the part's sides, as a person's).
FingertipGesture PinchAcross(double col, double half_width_px, bool authorised) {
  const double half = half_width_px + (0.007 + 0.002) / 0.0035;
  return {{col, 15.5 - half}, {col, 15.5 + half}, authorised};
}

TEST(PartRegion, TheHandlePinchCoversTheWholeHandleAndNoShaft) {
  const ShapeImage s = DrawnScrewdriver();
  const PartRegion r = GrowPartRegion(s, PinchAcross(10.5, 4.0, true));
  ASSERT_TRUE(r.on_object);
  int in = 0, out = 0;
  for (int row = 0; row < 32; ++row)
    for (int col = 0; col < 32; ++col) {
      if (!r.at(col, row)) continue;
      EXPECT_TRUE(s.at(col, row));
      (InHandle(col, row) ? in : out) += 1;
    }
  EXPECT_EQ(out, 0);
  EXPECT_GE(in, 14 * 8 - 4);  // the handle, give or take its corners
  EXPECT_EQ(r.pixels, in + out);
}

TEST(PartRegion, TheShaftPinchCoversTheShaftAndNoHandle) {
  const ShapeImage s = DrawnScrewdriver();
  const PartRegion r = GrowPartRegion(s, PinchAcross(24.0, 1.0, true));
  int in = 0, out = 0;
  for (int row = 0; row < 32; ++row)
    for (int col = 0; col < 32; ++col)
      if (r.at(col, row)) (InHandle(col, row) ? out : in) += 1;
  EXPECT_EQ(out, 0);
  EXPECT_GE(in, 12 * 2 - 2);
  EXPECT_EQ(r.stop_plus, "wider");  // +a = d turned +90 deg = -x: towards the handle
  EXPECT_EQ(r.stop_minus, "end");
}

TEST(PartRegion, LabelMapMarksEachGrownPartAndProhibitedWins) {
  const ShapeImage s = DrawnScrewdriver();
  const LabelMap l = MakePartLabelMap(s, {PinchAcross(10.5, 4.0, true), PinchAcross(24.0, 1.0, false)});
  EXPECT_EQ(l.at(5, 13), 1);
  EXPECT_EQ(l.at(25, 15), -1);
  EXPECT_EQ(l.at(2, 2), 0);  // table
  const LabelMap both = MakePartLabelMap(s, {PinchAcross(10.5, 4.0, true), PinchAcross(10.5, 4.0, false)});
  EXPECT_EQ(both.Count(1), 0);
  EXPECT_GT(both.Count(-1), 100);
}

TEST(PartRegion, APinchOffTheObjectGrowsNothing) {
  const PartRegion r = GrowPartRegion(DrawnScrewdriver(), {{10.0, 0.0}, {16.0, 0.0}, true});
  EXPECT_FALSE(r.on_object);
  EXPECT_EQ(r.pixels, 0);
}

TEST(PartRegion, InvalidInputIsRefused) {
  ShapeImage s = DrawnScrewdriver();
  PartRegionOptions o;
  o.jump_ratio = 1.0;
  EXPECT_THROW(GrowPartRegion(s, PinchAcross(10.5, 4.0, true), o), std::invalid_argument);
  s.metres_per_px = 0.0;
  EXPECT_THROW(GrowPartRegion(s, PinchAcross(10.5, 4.0, true)), std::invalid_argument);
  s.pixels.pop_back();
  EXPECT_THROW(MakePartLabelMap(s, {}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------

class PartRegionOnLibrary : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
    models_ = new std::vector<std::string>(lib.ModelNames());
    std::vector<std::tuple<std::string, double, double, double>> objects;
    for (std::size_t i = 0; i < models_->size(); ++i)
      objects.emplace_back((*models_)[i], -0.36 + 0.18 * (i % 5), i < 5 ? -0.25 : (i < 10 ? 0.25 : 0.0), 0.0);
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
  std::map<std::string, double> lowest;  // per model/part, over the yaws
  for (const Case& k : *cases_) {
    const std::string key = k.model + "/" + k.part;
    lowest[key] = lowest.count(key) ? std::min(lowest[key], k.iou) : k.iou;
  }
  for (const auto& [key, miss] : KnownMisses()) {
    ASSERT_TRUE(lowest.count(key)) << key << " is listed but not in the library";
    EXPECT_LT(lowest[key], kTargetIoU) << key << " now reaches the target: take it off the known misses";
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
