// Identity tags shown to the wrist camera at the observation pose are detected with the right
// id, centre and orientation (which also checks that the simulator maps the texture right
// way up and un-mirrored on the tag's +z face); parked tags are not seen.
#include "agent/perception/tag_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rendered_cell.h"
#include "sim/world_builder.h"
#include "sim/world_spec.h"

namespace irl::agent::perception {
namespace {

using testing::RenderedCell;

class TagDetectorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = new RenderedCell({{"cup", -0.09, 0.08, 0.0}}, {{"alice", 3}, {"bob", 7}, {"carol", 0}, {"dan", 9}});
  }
  static void TearDownTestSuite() { delete cell_; }
  static RenderedCell* cell_;
};
RenderedCell* TagDetectorTest::cell_ = nullptr;

TEST_F(TagDetectorTest, NoTagShownNoneDetected) {
  RenderedCell& c = *cell_;
  const TagDetector detector;
  EXPECT_TRUE(detector.Detect(c.Wrist(), c.X_BC).empty());
  // Nor in the scene camera.
  EXPECT_TRUE(detector.Detect(c.Scene(), sim::SceneCameraPoseInBase(*c.world, *c.state)).empty());
}

TEST_F(TagDetectorTest, ShownTagsDetectedWithIdCentreAndOrientation) {
  RenderedCell& c = *cell_;
  const TagDetector detector;
  const Eigen::Vector3d cam_W = testing::WristCameraCentreW(c);
  struct Case {
    std::string op;
    int id;
    double below_camera_m, dx, dy, yaw_deg;
  };
  const std::vector<Case> cases = {{"alice", 3, 0.30, 0.0, 0.0, 0.0},    {"alice", 3, 0.25, 0.03, -0.04, 35.0},
                                   {"bob", 7, 0.35, -0.05, 0.02, -120.0}, {"carol", 0, 0.28, 0.02, 0.05, 90.0},
                                   {"dan", 9, 0.32, -0.03, -0.05, 170.0}};
  for (const Case& k : cases) {
    SCOPED_TRACE(k.op + " yaw " + std::to_string(k.yaw_deg));
    const std::string body = sim::TagBodyName(k.op);
    const double yaw = k.yaw_deg * M_PI / 180.0;
    const Eigen::Vector3d p_W = cam_W + Eigen::Vector3d(k.dx, k.dy, -k.below_camera_m);
    c.Place(body, p_W, yaw);
    const io::RgbdFrame frame = c.Wrist();
    const std::vector<TagDetection> found = detector.Detect(frame, c.X_BC);
    c.Park(body);
    ASSERT_EQ(found.size(), 1u);
    const TagDetection& t = found[0];
    EXPECT_EQ(t.id, k.id);
    ASSERT_TRUE(t.has_position);
    // Ground truth: the centre of the tag's +z face, and its body axes, in B.
    const Eigen::Vector3d face_B = c.ToB(p_W + Eigen::Vector3d(0, 0, sim::kTagThickness / 2));
    const Eigen::Matrix3d R_BW = c.X_WB.linear().transpose();
    const Eigen::Vector3d x_B = R_BW * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
    const Eigen::Vector3d y_B = R_BW * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0);
    const double err = (t.centre_B - face_B).norm();
    RecordProperty("centre_error_mm_" + k.op + "_" + std::to_string(static_cast<int>(k.yaw_deg)), std::to_string(err * 1e3));
    EXPECT_LT(err, 0.004) << t.centre_B.transpose() << " vs " << face_B.transpose();
    EXPECT_GT(t.x_axis_B.dot(x_B), std::cos(3.0 * M_PI / 180.0)) << t.x_axis_B.transpose();
    EXPECT_GT(t.up_axis_B.dot(y_B), std::cos(3.0 * M_PI / 180.0)) << t.up_axis_B.transpose();
    // Marker side 6 cm: the image side matches f * side / depth.
    const double side_px = (t.corners_px[1] - t.corners_px[0]).norm();
    const double expect_px = frame.intrinsics.fx * sim::kTagMarkerSide / (k.below_camera_m - sim::kTagThickness / 2);
    EXPECT_NEAR(side_px, expect_px, 0.05 * expect_px);
  }
}

TEST_F(TagDetectorTest, TwoTagsAtOnceSortedById) {
  RenderedCell& c = *cell_;
  const Eigen::Vector3d cam_W = testing::WristCameraCentreW(c);
  c.Place(sim::TagBodyName("bob"), cam_W + Eigen::Vector3d(0.06, 0.06, -0.3), 0.3);
  c.Place(sim::TagBodyName("alice"), cam_W + Eigen::Vector3d(-0.06, -0.06, -0.3), -0.4);
  const std::vector<TagDetection> found = TagDetector().Detect(c.Wrist(), c.X_BC);
  c.Park(sim::TagBodyName("bob"));
  c.Park(sim::TagBodyName("alice"));
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].id, 3);
  EXPECT_EQ(found[1].id, 7);
}

}  // namespace
}  // namespace irl::agent::perception
