// Grasp trials and counterfactual grasp outcomes (runner/episode/grasp_trial.h): the screwdriver of the
// object library at a known pose, grasped by its handle, its shaft and beside it, judged with the
// person's preference; the counterfactual leaves the real state bit-identical, is repeatable, and
// an episode with counterfactuals interleaved follows the same trajectory (and renders the same
// wrist image) as one without.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "agent/geometry/robot_model.h"
#include "runner/episode/grasp_trial.h"
#include "runner/input/object_library.h"
#include "sim/grasp_watch.h"
#include "sim/ground_truth.h"
#include "sim/hash.h"
#include "sim/renderer.h"
#include "sim/world.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

constexpr char kObject[] = "sd";

sim::WorldSpec ScrewdriverSpec() {
  const ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  sim::WorldSpec spec;
  spec.robot_mjcf_path = irl::test_support::AssetsDir() + "/robot/ur10e_2f85.xml";
  sim::ObjectInstance o;
  o.id = kObject;
  o.model = lib.Load("screwdriver");
  o.x = 0.02;
  o.y = -0.03;
  o.yaw_deg = 20.0;
  spec.objects = {o};
  return spec;
}

// The object settles on the table for 0.5 s, the arm holding its initial pose.
void Settle(const sim::World& world, sim::SimState& state) {
  for (int i = 0; i < 25; ++i) sim::StepTick(world, state);
  sim::RefreshKinematics(world, state);
}

class GraspTrialTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = sim::World::Create(ScrewdriverSpec()).release();
    robot_ = new agent::geometry::RobotModel(irl::test_support::AssetsDir() + "/robot/ur10e.urdf");
  }
  static void TearDownTestSuite() {
    delete world_;
    delete robot_;
  }

  void SetUp() override {
    state_ = std::make_unique<sim::SimState>(*world_);
    Settle(*world_, *state_);
  }

  GraspTrialOptions Options(std::set<std::string> authorised, std::set<std::string> prohibited) const {
    GraspTrialOptions o;
    o.robot_model = robot_;
    o.agent_seed = 11;
    o.preferences["screwdriver"] = {std::move(authorised), std::move(prohibited)};
    return o;
  }

  io::Grasp PartGrasp(const std::string& part) const {
    io::Grasp g;
    double width = 0.0;
    EXPECT_TRUE(sim::GraspForPart(*world_, *state_, world_->ObjectIndex(kObject), part, &g, &width));
    return g;
  }

  static const sim::World* world_;
  static const agent::geometry::RobotModel* robot_;
  std::unique_ptr<sim::SimState> state_;
};

const sim::World* GraspTrialTest::world_ = nullptr;
const agent::geometry::RobotModel* GraspTrialTest::robot_ = nullptr;

std::vector<std::uint8_t> Bytes(const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  return std::vector<std::uint8_t>(b, b + n);
}

// Every byte of the dynamic state that stepping reads or writes.
std::uint64_t StateHash(const sim::World& world, const sim::SimState& state) {
  const mjModel* m = world.model();
  const mjData* d = state.data();
  std::uint64_t h = sim::Fnv1a64(d->qpos, sizeof(mjtNum) * m->nq);
  h = sim::Fnv1a64(d->qvel, sizeof(mjtNum) * m->nv, h);
  h = sim::Fnv1a64(d->act, sizeof(mjtNum) * m->na, h);
  h = sim::Fnv1a64(d->qacc_warmstart, sizeof(mjtNum) * m->nv, h);
  h = sim::Fnv1a64(d->ctrl, sizeof(mjtNum) * m->nu, h);
  h = sim::Fnv1a64(&d->time, sizeof(d->time), h);
  return h;
}

TEST_F(GraspTrialTest, HandleGraspIsHeldInTheAuthorisedArea) {
  const GraspTrialResult r =
      CounterfactualGrasp(*world_, *state_, PartGrasp("handle"), Options({"handle"}, {"shaft"}));
  const std::string dump = GraspTrialJson(r).dump(2);
  EXPECT_EQ(r.end_reason, "done") << dump;
  EXPECT_TRUE(r.failure_reason.empty()) << dump;
  EXPECT_EQ(r.held_object, kObject) << dump;
  EXPECT_GE(r.held_object_rise_m, sim::kHeldMinRiseM) << dump;
  EXPECT_TRUE(r.held_by_both_pads) << dump;
  EXPECT_EQ(r.evaluated_object, kObject);
  EXPECT_EQ(r.evaluated_model, "screwdriver");
  EXPECT_EQ(r.parts_touched, std::set<std::string>{"handle"}) << dump;
  EXPECT_TRUE(r.held);
  EXPECT_TRUE(r.authorised_only);
  EXPECT_TRUE(r.in_authorised_area);
  EXPECT_FALSE(r.prohibited_contact);
  EXPECT_FALSE(r.wrong);
  EXPECT_TRUE(r.sensed_success);
  EXPECT_GT(r.sensed_width_m, 0.02);  // the 28 mm handle between the pads
  EXPECT_LT(r.sensed_width_m, 0.035);
  EXPECT_EQ(r.physics_warnings, 0);
  EXPECT_GT(r.sim_time_s, 2.0);
  EXPECT_LT(r.sim_time_s, 20.0);
  EXPECT_EQ(r.ticks, std::llround(r.sim_time_s / 0.02));
}

TEST_F(GraspTrialTest, HandleGraspIsWrongWhenOnlyTheShaftIsAuthorised) {
  const GraspTrialResult r = CounterfactualGrasp(*world_, *state_, PartGrasp("handle"), Options({"shaft"}, {}));
  const std::string dump = GraspTrialJson(r).dump(2);
  EXPECT_TRUE(r.held) << dump;
  EXPECT_FALSE(r.authorised_only) << dump;
  EXPECT_FALSE(r.in_authorised_area);
  EXPECT_FALSE(r.prohibited_contact);
  EXPECT_TRUE(r.wrong);
}

TEST_F(GraspTrialTest, GraspBesideTheObjectIsNotHeld) {
  io::Grasp g = PartGrasp("handle");
  // 10 cm from the handle's centre, across the screwdriver's axis (yaw 20 deg in W; B's
  // horizontal axes are W's up to the base's yaw, so offset along the jaw direction's normal).
  g.x += 0.10 * -std::sin(g.theta);
  g.y += 0.10 * std::cos(g.theta);
  const GraspTrialResult r = CounterfactualGrasp(*world_, *state_, g, Options({"handle"}, {"shaft"}));
  const std::string dump = GraspTrialJson(r).dump(2);
  EXPECT_EQ(r.end_reason, "done") << dump;
  EXPECT_TRUE(r.held_object.empty()) << dump;
  EXPECT_TRUE(r.contacts.empty()) << dump;
  EXPECT_TRUE(r.evaluated_object.empty());
  EXPECT_FALSE(r.held);
  EXPECT_FALSE(r.in_authorised_area);
  EXPECT_FALSE(r.prohibited_contact);
  EXPECT_TRUE(r.wrong);
  EXPECT_FALSE(r.sensed_success);  // the fingers closed on nothing
}

TEST_F(GraspTrialTest, ShaftGraspReportsProhibitedContact) {
  const GraspTrialResult r = CounterfactualGrasp(*world_, *state_, PartGrasp("shaft"), Options({"handle"}, {"shaft"}));
  const std::string dump = GraspTrialJson(r).dump(2);
  EXPECT_EQ(r.evaluated_object, kObject) << dump;
  EXPECT_TRUE(r.parts_touched.count("shaft")) << dump;
  EXPECT_TRUE(r.prohibited_contact) << dump;
  EXPECT_FALSE(r.in_authorised_area);
  EXPECT_TRUE(r.wrong);
}

TEST_F(GraspTrialTest, CounterfactualLeavesTheStateBitIdenticalAndIsRepeatable) {
  const mjModel* m = world_->model();
  const mjData* d = state_->data();
  const std::vector<std::uint8_t> before = Bytes(d->buffer, m->nbuffer);
  const double time_before = d->time;
  const std::int64_t tick_before = state_->tick;
  const int warnings_before = state_->physics_warnings;
  const int ncon_before = d->ncon;

  const GraspTrialOptions options = Options({"handle"}, {"shaft"});
  const io::Grasp g = PartGrasp("handle");
  const GraspTrialResult a = CounterfactualGrasp(*world_, *state_, g, options);
  EXPECT_EQ(Bytes(d->buffer, m->nbuffer), before);
  EXPECT_EQ(d->time, time_before);
  EXPECT_EQ(d->ncon, ncon_before);
  EXPECT_EQ(state_->tick, tick_before);
  EXPECT_EQ(state_->physics_warnings, warnings_before);

  const GraspTrialResult b = CounterfactualGrasp(*world_, *state_, g, options);
  EXPECT_EQ(GraspTrialJson(a).dump(), GraspTrialJson(b).dump());
  EXPECT_EQ(a.held_object_rise_m, b.held_object_rise_m);  // exactly, not rounded
  EXPECT_EQ(a.sensed_width_m, b.sensed_width_m);
  EXPECT_EQ(Bytes(d->buffer, m->nbuffer), before);

  // The trial on the real state itself gives the same outcome as on its copy.
  const GraspTrialResult c = RunGraspTrial(*world_, *state_, g, options);
  EXPECT_EQ(GraspTrialJson(a).dump(), GraspTrialJson(c).dump());
  EXPECT_EQ(a.sensed_width_m, c.sensed_width_m);
  EXPECT_EQ(state_->tick, tick_before + c.ticks);
}

// Sampling pad contacts once per control tick (as runner/episode/episode_loop.cc) instead of after every
// physics step changes what is seen, never the physics.
TEST_F(GraspTrialTest, ContactSamplingDoesNotChangeThePhysics) {
  GraspTrialOptions every_step = Options({"handle"}, {"shaft"});
  GraspTrialOptions every_tick = every_step;
  every_tick.contacts_every_physics_step = false;
  const io::Grasp g = PartGrasp("handle");
  const auto a_state = state_->Clone(*world_);
  const auto b_state = state_->Clone(*world_);
  const GraspTrialResult a = RunGraspTrial(*world_, *a_state, g, every_step);
  const GraspTrialResult b = RunGraspTrial(*world_, *b_state, g, every_tick);
  EXPECT_EQ(StateHash(*world_, *a_state), StateHash(*world_, *b_state));
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.held, b.held);
  EXPECT_EQ(a.in_authorised_area, b.in_authorised_area);
  EXPECT_TRUE(std::includes(a.contacts.begin(), a.contacts.end(), b.contacts.begin(), b.contacts.end()));
}

TEST_F(GraspTrialTest, TargetObjectMustExist) {
  GraspTrialOptions o = Options({"handle"}, {});
  o.target_object = "nothing";
  EXPECT_THROW(CounterfactualGrasp(*world_, *state_, PartGrasp("handle"), o), std::invalid_argument);
}

// The real episode: hold the screwdriver (a real grasp of its handle, from the current pose), then
// sway the arm for 150 ticks. Run twice from fresh states, once with a counterfactual grasp every
// 50 ticks; the trajectories (qpos, qvel, act, warm start, ctrl, time per tick) and the final
// wrist image are identical.
TEST_F(GraspTrialTest, InterleavedCounterfactualsDoNotDisturbTheEpisode) {
  const GraspTrialOptions options = Options({"handle"}, {"shaft"});
  GraspTrialOptions real = options;
  real.start_at_observation_pose = false;
  const io::Grasp handle = PartGrasp("handle");
  const io::Grasp shaft = PartGrasp("shaft");

  const auto run = [&](bool interleave, std::vector<std::uint64_t>* trajectory) {
    auto state = std::make_unique<sim::SimState>(*world_);
    Settle(*world_, *state);
    const GraspTrialResult grasp = RunGraspTrial(*world_, *state, handle, real);
    EXPECT_TRUE(grasp.held) << GraspTrialJson(grasp).dump(2);
    io::ArmCommand cmd;
    for (int j = 0; j < io::kArmDof; ++j) cmd.position[j] = state->data()->ctrl[world_->arm_actuators()[j]];
    cmd.gripper_closing = 1.0;
    const io::JointVector q0 = cmd.position;
    for (int k = 0; k < 150; ++k) {
      if (interleave && k % 50 == 0) {
        const GraspTrialResult cf = CounterfactualGrasp(*world_, *state, k % 100 == 0 ? shaft : handle, options);
        EXPECT_FALSE(cf.end_reason.empty());
      }
      sim::RefreshKinematics(*world_, *state);
      cmd.position[0] = q0[0] + 0.1 * std::sin(0.05 * k);
      cmd.position[5] = q0[5] + 0.2 * std::sin(0.03 * k);
      sim::ApplyCommand(*world_, *state, cmd);
      sim::StepTick(*world_, *state);
      trajectory->push_back(StateHash(*world_, *state));
    }
    sim::RefreshKinematics(*world_, *state);
    sim::Renderer renderer(*world_);
    const io::RgbdFrame f = renderer.Render(*state, world_->wrist_camera(), "wrist");
    return sim::Fnv1a64(f.rgb.data(), f.rgb.size(), sim::Fnv1a64(f.depth.data(), f.depth.size() * sizeof(float)));
  };
  std::vector<std::uint64_t> plain, interleaved;
  const std::uint64_t image_plain = run(false, &plain);
  const std::uint64_t image_interleaved = run(true, &interleaved);
  ASSERT_EQ(plain.size(), interleaved.size());
  for (std::size_t k = 0; k < plain.size(); ++k) ASSERT_EQ(plain[k], interleaved[k]) << "tick " << k;
  EXPECT_EQ(image_plain, image_interleaved);
}

}  // namespace
}  // namespace irl::runner
