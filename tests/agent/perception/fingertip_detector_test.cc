// The fingertip markers placed at known positions in the real cell are found by colour in
// the wrist frame and located in 3D (sphere centre) within 5 mm; a marker cut by the image
// border is flagged, parked markers are not seen; the index fingertip's pointing target is
// the proto-object it is next to.
#include "agent/perception/fingertip_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rendered_cell.h"
#include "sim/world_spec.h"

namespace irl::agent::perception {
namespace {

using testing::RenderedCell;

class FingertipTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = new RenderedCell({{"screwdriver", 0.07, 0.06, 30.0}, {"cup", -0.09, 0.08, 0.0}, {"pliers", -0.02, -0.09, -60.0}});
  }
  static void TearDownTestSuite() { delete cell_; }
  void TearDown() override {
    cell_->Park(sim::kThumbMarkerBody);
    cell_->Park(sim::kIndexMarkerBody);
  }
  // Workspace centre on the table, W.
  static Eigen::Vector3d K(double x, double y, double z) {
    return {sim::kWorkspaceCentreX + x, sim::kWorkspaceCentreY + y, sim::kTableTopZ + z};
  }
  // A point beside a part: its centre pushed out horizontally along `dir_W` until a sphere of
  // the marker's radius clears it by 1 mm.
  static Eigen::Vector3d Beside(const std::string& object, int part, const Eigen::Vector3d& dir_W) {
    const RenderedCell& c = *cell_;
    const int g = c.world->objects()[c.world->ObjectIndex(object)].part_geoms[part];
    const Eigen::Vector3d u = dir_W.normalized();
    return sim::GeomPose(*c.world, *c.state, g).translation() +
           (sim::GeomHalfExtent(*c.world, *c.state, g, u) + sim::kFingertipMarkerRadius + 0.001) * u;
  }
  static RenderedCell* cell_;
};
RenderedCell* FingertipTest::cell_ = nullptr;

TEST_F(FingertipTest, OptionsMatchTheProps) {
  EXPECT_DOUBLE_EQ(FingertipDetectorOptions{}.marker_radius_m, sim::kFingertipMarkerRadius);
}

TEST_F(FingertipTest, ParkedMarkersAreNotSeen) {
  const Fingertips f = DetectFingertips(cell_->Wrist(), cell_->X_BC);
  EXPECT_FALSE(f.thumb.visible);
  EXPECT_FALSE(f.index.visible);
  EXPECT_EQ(f.thumb.pixels, 0);
  EXPECT_EQ(f.index.pixels, 0);
}

TEST_F(FingertipTest, LocatedWithin5mm) {
  RenderedCell& c = *cell_;
  struct Case {
    const char* what;
    Eigen::Vector3d thumb_W, index_W;
  };
  const double r = sim::kFingertipMarkerRadius;
  const std::vector<Case> cases = {
      {"in the air", K(0.02, -0.03, 0.06), K(-0.04, 0.02, 0.10)},
      {"on the table", K(0.10, -0.10, r), K(-0.12, -0.02, r)},
      {"pinching the screwdriver handle", Beside("screwdriver", 0, {-0.5, 0.866, 0}), Beside("screwdriver", 0, {0.5, -0.866, 0})},
      {"beside the cup and above the pliers", Beside("cup", 0, {0.5, -1, 0}), K(-0.02, -0.09, 0.05)},
      {"far corner, near the top edge", K(0.17, 0.25, 0.02), K(0.16, -0.25, 0.02)},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.what);
    c.Place(sim::kThumbMarkerBody, k.thumb_W);
    c.Place(sim::kIndexMarkerBody, k.index_W);
    const Fingertips f = DetectFingertips(c.Wrist(), c.X_BC);
    ASSERT_TRUE(f.thumb.visible);
    ASSERT_TRUE(f.index.visible);
    const double e_thumb = (f.thumb.p_B - c.ToB(k.thumb_W)).norm();
    const double e_index = (f.index.p_B - c.ToB(k.index_W)).norm();
    RecordProperty(std::string("error_mm ") + k.what, std::to_string(e_thumb * 1e3) + " " + std::to_string(e_index * 1e3));
    EXPECT_LT(e_thumb, 0.005) << f.thumb.p_B.transpose() << " vs " << c.ToB(k.thumb_W).transpose();
    EXPECT_LT(e_index, 0.005) << f.index.p_B.transpose() << " vs " << c.ToB(k.index_W).transpose();
    EXPECT_GT(f.thumb.pixels, 100);
    EXPECT_GT(f.index.pixels, 100);
  }
}

TEST_F(FingertipTest, PartlyHiddenUnderThePartStillLocated) {
  RenderedCell& c = *cell_;
  // Against the cup's body on the handle's side, at mid-height: the handle (z 25..75 mm)
  // hides most of the sphere from above.
  const Eigen::Vector3d thumb_W = Beside("cup", 0, {1, 0, 0});
  c.Place(sim::kThumbMarkerBody, thumb_W);
  const Fingertips f = DetectFingertips(c.Wrist(), c.X_BC);
  ASSERT_TRUE(f.thumb.visible);
  EXPECT_LT(f.thumb.pixels, 60) << "mostly hidden";
  EXPECT_LT((f.thumb.p_B - c.ToB(thumb_W)).norm(), 0.005);
  RecordProperty("hidden_error_mm", std::to_string((f.thumb.p_B - c.ToB(thumb_W)).norm() * 1e3));
}

TEST_F(FingertipTest, MarkerCutByTheImageBorderIsFlagged) {
  RenderedCell& c = *cell_;
  // The image's right edge is along -y_B (= -y_W); at 0.5 m depth it is 0.5 * (W/2) / fx away.
  const io::RgbdFrame probe = c.Wrist();
  const double depth = 0.55 - 0.05;
  const double edge_y = -depth * (probe.intrinsics.width - 1 - probe.intrinsics.cx) / probe.intrinsics.fx;
  const Eigen::Vector3d cam_W = testing::WristCameraCentreW(c);
  c.Place(sim::kIndexMarkerBody, Eigen::Vector3d(cam_W.x(), cam_W.y() + edge_y, sim::kTableTopZ + 0.05));
  c.Place(sim::kThumbMarkerBody, Eigen::Vector3d(cam_W.x(), cam_W.y() + edge_y + 0.05, sim::kTableTopZ + 0.05));
  const Fingertips f = DetectFingertips(c.Wrist(), c.X_BC);
  EXPECT_TRUE(f.index.clipped);
  EXPECT_FALSE(f.index.visible);
  EXPECT_GT(f.index.pixels, 0);
  EXPECT_TRUE(f.thumb.visible) << "whole, 5 cm inside the border";
  EXPECT_FALSE(f.thumb.clipped);
}

TEST_F(FingertipTest, PointingTargetIsTheObjectNextToTheIndex) {
  RenderedCell& c = *cell_;
  // Proto-objects seen before the hand comes in (a marker in view is a proto-object itself).
  const std::vector<ProtoObject> objects = DetectProtoObjects(c.Wrist(), c.X_BC, ProtoObjectOptions{});
  ASSERT_EQ(objects.size(), 3u);
  const auto nearest = [&](const Eigen::Vector3d& p_W) {
    int best = -1;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (best < 0 || (objects[i].centroid_B - c.ToB(p_W)).head<2>().norm() <
                          (objects[best].centroid_B - c.ToB(p_W)).head<2>().norm()) best = static_cast<int>(i);
    }
    return best;
  };
  for (const char* object : {"screwdriver", "cup", "pliers"}) {
    SCOPED_TRACE(object);
    const int o = c.world->ObjectIndex(object);
    const Eigen::Vector3d centre_W = sim::BodyPose(*c.world, *c.state, c.world->objects()[o].body).translation();
    // Index fingertip 2 cm beside the first part, 3 cm up.
    const Eigen::Vector3d tip_W = Beside(object, 0, {0, -1, 0}) + Eigen::Vector3d(0, -0.01, 0.03);
    c.Place(sim::kIndexMarkerBody, tip_W);
    const Fingertips f = DetectFingertips(c.Wrist(), c.X_BC);
    ASSERT_TRUE(f.index.visible);
    const std::optional<int> target = PointingTarget(f.index, objects);
    ASSERT_TRUE(target.has_value());
    EXPECT_EQ(*target, nearest(centre_W));
  }
  // Over bare table, far from everything: no target.
  c.Place(sim::kIndexMarkerBody, K(0.12, -0.22, 0.03));
  const Fingertips f = DetectFingertips(c.Wrist(), c.X_BC);
  ASSERT_TRUE(f.index.visible);
  EXPECT_FALSE(PointingTarget(f.index, objects).has_value());
  // Not visible: no target.
  EXPECT_FALSE(PointingTarget(FingertipMarker{}, objects).has_value());
}

}  // namespace
}  // namespace irl::agent::perception
