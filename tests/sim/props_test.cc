// The props (identity tags, fingertip markers): named mocap bodies, visual only, parked out
// of every camera's view; SetMocapPose / GetMocapPose / ParkMocap; the scene camera's
// optical pose; recordings keep the props' poses and replays render them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "sim/ground_truth.h"
#include "sim/hash.h"
#include "sim/recording.h"
#include "sim/renderer.h"
#include "sim/sim_error.h"
#include "sim/world.h"
#include "sim/world_builder.h"
#include "tests/support/build_paths.h"

namespace irl::sim {
namespace {

WorldSpec PropSpec() {
  WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  ObjectInstance o;
  o.id = "box";
  o.model.model = "box";
  PartModel p;
  p.name = "body";
  p.shape = PartShape::kBox;
  p.size = {0.03, 0.02, 0.02};
  p.pos = {0, 0, 0.02};
  p.mass_kg = 0.1;
  p.rgba = {0.2, 0.3, 0.8, 1};
  o.model.parts = {p};
  o.x = 0.03;
  spec.objects = {o};
  spec.tags = {{"alice", 3}, {"bob", 7}};
  // The wrist camera over the table (the agent's observation pose is tested in
  // tests/agent/perception/; here any view of the workspace will do).
  spec.initial_joints = {0.0, -1.2, 1.6, -1.9708, -1.5708, 0.0};
  return spec;
}

std::uint64_t Hash(const io::RgbdFrame& f) {
  return Fnv1a64(f.rgb.data(), f.rgb.size(), Fnv1a64(f.depth.data(), f.depth.size() * sizeof(float)));
}

TEST(Props, AreVisualOnlyMocapBodiesParkedBelowTheFloor) {
  auto world = World::Create(PropSpec());
  const mjModel* m = world->model();
  SimState state(*world);
  for (const std::string body : {"tag:alice", "tag:bob", "marker:thumb", "marker:index"}) {
    SCOPED_TRACE(body);
    EXPECT_EQ(TagBodyName("alice"), "tag:alice");
    const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
    ASSERT_GE(id, 0);
    EXPECT_GE(MocapIndex(*world, body), 0);
    ASSERT_EQ(m->body_geomnum[id], 1);
    const int g = m->body_geomadr[id];
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
    EXPECT_DOUBLE_EQ(GetMocapPose(*world, state, body).translation().z(), kParkedZ);
  }
  const int thumb = m->body_geomadr[mj_name2id(m, mjOBJ_BODY, kThumbMarkerBody)];
  EXPECT_EQ(m->geom_type[thumb], mjGEOM_SPHERE);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * thumb], kFingertipMarkerRadius);
  const int tag = m->body_geomadr[mj_name2id(m, mjOBJ_BODY, "tag:alice")];
  EXPECT_DOUBLE_EQ(2 * m->geom_size[3 * tag], kTagSide);
  EXPECT_GE(m->geom_matid[tag], 0);
  EXPECT_GE(m->mat_texid[m->geom_matid[tag]], 0) << "the tag carries its texture";
  // One texture per ArUco id, 128 x 128.
  EXPECT_EQ(m->ntex, 2);
  EXPECT_EQ(m->tex_width[0], 128);
  // The existing mocap bodies keep their indices (props come after them).
  EXPECT_EQ(MocapIndex(*world, "operator_left_hand"), 0);
  EXPECT_EQ(MocapIndex(*world, "operator_right_hand"), 1);
  EXPECT_EQ(MocapIndex(*world, "base_link"), -1);
  EXPECT_EQ(MocapIndex(*world, "no_such_body"), -1);
}

TEST(Props, SetGetParkMocapPose) {
  auto world = World::Create(PropSpec());
  SimState state(*world);
  const Eigen::Vector3d p(0.8, 0.05, 1.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  SetMocapPose(*world, state, "tag:bob", p, Eigen::Quaterniond(2.0 * q.coeffs()));  // normalised
  const Eigen::Isometry3d X = GetMocapPose(*world, state, "tag:bob");
  EXPECT_LT((X.translation() - p).norm(), 1e-12);
  EXPECT_LT((X.linear() - q.toRotationMatrix()).norm(), 1e-12);
  RefreshKinematics(*world, state);
  const int body = mj_name2id(world->model(), mjOBJ_BODY, "tag:bob");
  EXPECT_LT((BodyPose(*world, state, body).translation() - p).norm(), 1e-12);
  ParkMocap(*world, state, "tag:bob");
  EXPECT_DOUBLE_EQ(GetMocapPose(*world, state, "tag:bob").translation().z(), kParkedZ);
  EXPECT_THROW(SetMocapPose(*world, state, "tag:nobody", p, q), SimError);
  EXPECT_THROW(SetMocapPose(*world, state, "base_link", p, q), SimError);
  EXPECT_THROW(GetMocapPose(*world, state, "marker:middle"), SimError);
}

TEST(Props, BadTagsAreRejected) {
  WorldSpec spec = PropSpec();
  spec.tags = {{"alice", 3}, {"alice", 4}};
  EXPECT_THROW(World::Create(spec), SimError);
  spec.tags = {{"alice", 10}};
  EXPECT_THROW(World::Create(spec), SimError);
  spec.tags = {{"", 1}};
  EXPECT_THROW(World::Create(spec), SimError);
  spec.tags = {{"alice", 2}, {"bob", 2}};  // two operators may share a marker id
  EXPECT_NO_THROW(World::Create(spec));
}

TEST(Props, TagTextureFoundNextToTheRobotFile) {
  // The MJCF names the texture without a folder (recordings do not depend on the checkout's
  // location); World reads it from <assets>/tags/ into MuJoCo's VFS.
  const std::string xml = BuildWorldXml(PropSpec());
  EXPECT_NE(xml.find("file=\"aruco_4x4_50_3.png\""), std::string::npos);
  EXPECT_EQ(xml.find("/tags/"), std::string::npos) << "no folder in the MJCF";
  EXPECT_EQ(TagTextureDir(PropSpec()), std::filesystem::path(irl::test_support::AssetsDir() + "/tags").lexically_normal());
  // A copy of the robot file in an assets folder without tags/.
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "irl_props_test_assets" / "robot";
  fs::create_directories(dir);
  fs::copy_file(irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml", dir / "ur10e_2f85.xml", fs::copy_options::overwrite_existing);
  WorldSpec spec = PropSpec();
  spec.robot_mjcf_path = (dir / "ur10e_2f85.xml").string();
  try {
    BuildWorldXml(spec);
    ADD_FAILURE() << "no error";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("aruco_4x4_50_3.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("alice"), std::string::npos) << e.what();
  }
}

// Parked props change neither the images of either camera nor the physics: the same world
// with the prop bodies cut out of its MJCF renders and steps identically.
TEST(Props, ParkedPropsChangeNoImageAndNoPhysics) {
  auto with = World::Create(PropSpec());
  const std::string stripped =
      std::regex_replace(with->xml(), std::regex(R"(    <body name="(tag|marker):[^"]*" mocap[\s\S]*?</body>\n)"), "");
  ASSERT_LT(stripped.size(), with->xml().size());
  auto without = World::FromXml(stripped, PropSpec());
  ASSERT_EQ(without->model()->nmocap, 2);
  ASSERT_EQ(with->model()->nmocap, 6);
  SimState a(*with), b(*without);
  for (int i = 0; i < 30; ++i) {
    StepTick(*with, a);
    StepTick(*without, b);
  }
  for (int i = 0; i < with->model()->nq; ++i) ASSERT_EQ(a.data()->qpos[i], b.data()->qpos[i]) << i;
  RefreshKinematics(*with, a);
  RefreshKinematics(*without, b);
  Renderer ra(*with), rb(*without);
  for (const char* cam : {"wrist", "scene"}) {
    SCOPED_TRACE(cam);
    const int ca = mj_name2id(with->model(), mjOBJ_CAMERA, cam), cb = mj_name2id(without->model(), mjOBJ_CAMERA, cam);
    const io::RgbdFrame fa = ra.Render(a, ca, cam), fb = rb.Render(b, cb, cam);
    EXPECT_EQ(Hash(fa), Hash(fb));
  }
  // And a shown prop does change the wrist image (the comparison can fail).
  const Eigen::Vector3d cam_W = CameraPose(*with, a, with->wrist_camera()).translation();
  SetMocapPose(*with, a, "marker:index", cam_W - Eigen::Vector3d(0, 0, 0.3), Eigen::Quaterniond::Identity());
  RefreshKinematics(*with, a);
  EXPECT_NE(Hash(ra.Render(a, with->wrist_camera(), "wrist")), Hash(rb.Render(b, without->wrist_camera(), "wrist")));
}

TEST(Props, RecordingKeepsPropPosesAndReplayRendersThem) {
  auto world = World::Create(PropSpec());
  SimState state(*world);
  RefreshKinematics(*world, state);
  const Eigen::Vector3d cam_W = CameraPose(*world, state, world->wrist_camera()).translation();
  SetMocapPose(*world, state, "tag:alice", cam_W - Eigen::Vector3d(0.02, 0, 0.3), Eigen::Quaterniond::Identity());
  SetMocapPose(*world, state, "marker:thumb", cam_W - Eigen::Vector3d(-0.06, 0.05, 0.35), Eigen::Quaterniond::Identity());
  RefreshKinematics(*world, state);
  Renderer renderer(*world);
  const std::uint64_t live = Hash(renderer.Render(state, world->wrist_camera(), "wrist"));
  const TickRecord rec = CaptureTick(*world, state);
  ASSERT_EQ(rec.mocap_pos.size(), 3u * 6);
  // Replay: the recorded MJCF (as irlbench replay does, with the assets folder for the tag
  // textures), the recorded tick restored. Without the assets folder it says what is missing.
  EXPECT_THROW(World::FromXml(world->xml(), WorldSpec{}), SimError);
  WorldSpec assets;
  assets.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  auto replay_world = World::FromXml(world->xml(), assets);
  SimState replay(*replay_world);
  Renderer replay_renderer(*replay_world);
  const std::uint64_t parked = Hash(replay_renderer.Render(replay, replay_world->wrist_camera(), "wrist"));
  RestoreTick(*replay_world, replay, rec);
  EXPECT_EQ(Hash(replay_renderer.Render(replay, replay_world->wrist_camera(), "wrist")), live);
  EXPECT_NE(parked, live);
}

// X_BS is the scene camera in the OpenCV optical convention: the operator's right hand,
// projected with it and the scene intrinsics, lands on a pixel whose depth is the hand's
// front surface.
TEST(Props, SceneCameraPoseInBaseProjectsTheHand) {
  auto world = World::Create(PropSpec());
  SimState state(*world);
  RefreshKinematics(*world, state);
  Renderer renderer(*world);
  const io::RgbdFrame f = renderer.Render(state, world->scene_camera(), "scene");
  const Eigen::Isometry3d X_BS = SceneCameraPoseInBase(*world, state);
  const Eigen::Isometry3d X_WB = BaseInWorld(*world, state);
  for (const char* hand : {"operator_left_hand", "operator_right_hand"}) {
    SCOPED_TRACE(hand);
    const Eigen::Vector3d p_S = X_BS.inverse() * (X_WB.inverse() * GetMocapPose(*world, state, hand).translation());
    ASSERT_GT(p_S.z(), 0.0);
    const double u = f.intrinsics.fx * p_S.x() / p_S.z() + f.intrinsics.cx;
    const double v = f.intrinsics.fy * p_S.y() / p_S.z() + f.intrinsics.cy;
    const int ui = static_cast<int>(std::lround(u)), vi = static_cast<int>(std::lround(v));
    ASSERT_TRUE(ui >= 0 && ui < f.intrinsics.width && vi >= 0 && vi < f.intrinsics.height);
    const float depth = f.depth[static_cast<std::size_t>(vi) * f.intrinsics.width + ui];
    EXPECT_NEAR(depth, p_S.z() - 0.045, 0.006);
    const std::uint8_t* px = &f.rgb[3 * (static_cast<std::size_t>(vi) * f.intrinsics.width + ui)];
    EXPECT_GT(px[0], px[2]) << "skin: red above blue";
  }
  // The wrist camera too, through the generic accessor (X_BC: +z_C along the MuJoCo -z).
  const Eigen::Isometry3d X_BC = OpticalCameraPoseInBase(*world, state, world->wrist_camera());
  const Eigen::Isometry3d X_WCm = CameraPose(*world, state, world->wrist_camera());
  EXPECT_LT((X_WB.linear() * X_BC.linear().col(2) + X_WCm.linear().col(2)).norm(), 1e-12);
}

}  // namespace
}  // namespace irl::sim
