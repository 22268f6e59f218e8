// The operator's hands, placed at known positions, are located in the scene camera (with its
// calibration X_BS from the simulator, as the runner gives it) within 3 cm, left and right
// told apart; the props parked out of view are invisible in the scene camera.
#include "agent/perception/hand_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "agent/perception/fingertip_detector.h"
#include "agent/perception/tag_detector.h"
#include "rendered_cell.h"
#include "sim/world_builder.h"
#include "sim/world_spec.h"

namespace irl::agent::perception {
namespace {

using testing::RenderedCell;

constexpr char kLeft[] = "operator_left_hand";
constexpr char kRight[] = "operator_right_hand";

class HandDetectorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = new RenderedCell({{"screwdriver", 0.07, 0.06, 30.0}, {"cup", -0.09, 0.08, 0.0}}, {{"alice", 3}});
  }
  static void TearDownTestSuite() { delete cell_; }
  void TearDown() override {
    cell_->Park(kLeft);
    cell_->Park(kRight);
  }
  static Eigen::Isometry3d X_BS() { return sim::SceneCameraPoseInBase(*cell_->world, *cell_->state); }
  static RenderedCell* cell_;
};
RenderedCell* HandDetectorTest::cell_ = nullptr;

TEST_F(HandDetectorTest, SceneCameraPoseIsOpticalAndLooksAtTheTable) {
  const Eigen::Isometry3d X = X_BS();
  // Its optical axis passes near the scene camera's target (0.95, 0, 0.95) in W.
  const Eigen::Vector3d target_B = cell_->ToB({0.95, 0.0, 0.95});
  const Eigen::Vector3d d = (target_B - X.translation()).normalized();
  EXPECT_GT(d.dot(X.linear().col(2)), std::cos(0.5 * M_PI / 180.0));
  // Image down (+y_C) points downwards in the world.
  EXPECT_LT(X.linear().col(1).z(), 0.0);
}

TEST_F(HandDetectorTest, HandsAtRestLocatedLeftAndRight) {
  RenderedCell& c = *cell_;
  const io::RgbdFrame scene = c.Scene();
  const Hands h = DetectHands(scene, X_BS());
  ASSERT_TRUE(h.left_B && h.right_B) << h.blobs.size() << " blobs";
  const Eigen::Vector3d left_B = c.ToB(sim::GetMocapPose(*c.world, *c.state, kLeft).translation());
  const Eigen::Vector3d right_B = c.ToB(sim::GetMocapPose(*c.world, *c.state, kRight).translation());
  EXPECT_LT((*h.left_B - left_B).norm(), 0.03) << h.left_B->transpose() << " vs " << left_B.transpose();
  EXPECT_LT((*h.right_B - right_B).norm(), 0.03) << h.right_B->transpose() << " vs " << right_B.transpose();
  RecordProperty("rest_error_mm", std::to_string((*h.left_B - left_B).norm() * 1e3) + " " +
                                      std::to_string((*h.right_B - right_B).norm() * 1e3));
}

TEST_F(HandDetectorTest, HandsMovedOverTheTableLocated) {
  RenderedCell& c = *cell_;
  struct Case {
    const char* what;
    Eigen::Vector3d left_W, right_W;
  };
  const std::vector<Case> cases = {
      {"both over the workspace", {0.85, -0.12, 0.90}, {0.80, 0.10, 0.86}},
      {"right reaching to the robot, left low", {1.20, -0.30, 0.82}, {0.60, 0.05, 1.00}},
      {"hands crossed", {1.05, 0.20, 0.95}, {1.10, -0.15, 1.05}},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.what);
    c.Place(kLeft, k.left_W);
    c.Place(kRight, k.right_W);
    const Hands h = DetectHands(c.Scene(), X_BS());
    ASSERT_TRUE(h.left_B && h.right_B) << h.blobs.size() << " blobs";
    // Left/right by y in B: crossed hands swap (the detector cannot tell whose arm it is).
    const bool crossed = k.left_W.y() > k.right_W.y();
    const Eigen::Vector3d left_B = c.ToB(crossed ? k.right_W : k.left_W);
    const Eigen::Vector3d right_B = c.ToB(crossed ? k.left_W : k.right_W);
    const double el = (*h.left_B - left_B).norm(), er = (*h.right_B - right_B).norm();
    RecordProperty(std::string("error_mm ") + k.what, std::to_string(el * 1e3) + " " + std::to_string(er * 1e3));
    EXPECT_LT(el, 0.03) << h.left_B->transpose() << " vs " << left_B.transpose();
    EXPECT_LT(er, 0.03) << h.right_B->transpose() << " vs " << right_B.transpose();
  }
}

TEST_F(HandDetectorTest, OneHandOutOfViewTheOtherStillFound) {
  RenderedCell& c = *cell_;
  c.Park(kLeft);
  c.Place(kLeft, {1.4, -0.28, -1.0});  // below the floor
  c.Place(kRight, {0.9, 0.15, 0.9});
  const Hands h = DetectHands(c.Scene(), X_BS());
  ASSERT_TRUE(h.right_B);
  EXPECT_FALSE(h.left_B);
  EXPECT_LT((*h.right_B - c.ToB({0.9, 0.15, 0.9})).norm(), 0.03);
}

TEST_F(HandDetectorTest, ParkedPropsInvisibleInTheSceneCamera) {
  RenderedCell& c = *cell_;
  const io::RgbdFrame scene = c.Scene();
  EXPECT_TRUE(TagDetector().Detect(scene, X_BS()).empty());
  const Fingertips f = DetectFingertips(scene, X_BS());
  EXPECT_EQ(f.thumb.pixels, 0);
  EXPECT_EQ(f.index.pixels, 0);
  // The same props shown over the table are seen by the scene camera (the test can fail).
  // (At ~2.2 m the 14 mm sphere covers a few pixels only: no minimum blob size here.)
  FingertipDetectorOptions any_blob;
  any_blob.min_pixels = 1;
  EXPECT_EQ(DetectFingertips(scene, X_BS(), any_blob).index.pixels, 0);
  c.Place(sim::kIndexMarkerBody, {0.9, 0.0, 0.9});
  const Fingertips shown = DetectFingertips(c.Scene(), X_BS(), any_blob);
  c.Park(sim::kIndexMarkerBody);
  EXPECT_GT(shown.index.pixels, 0);
}

}  // namespace
}  // namespace irl::agent::perception
