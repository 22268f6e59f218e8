// Tests of agent/memory/perceptual_memory.h: object appearances, per-(person, object)
// affordance models and their grasp point, and the strict JSON reading of the agent state.
#include "agent/memory/perceptual_memory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/io/json_path.h"

namespace irl::agent::memory {
namespace {
using nlohmann::json;

AffordanceDemo Demo(bool authorised, double x, double y) {
  AffordanceDemo d;
  d.authorised = authorised;
  d.thumb_B = {0.7, -0.1, 0.013};
  d.index_B = {0.72, -0.06, 0.012};
  d.midpoint_O = {x, y};
  d.height_m = 0.0125;
  d.closing_O = 1.5;
  d.time_s = 7.88;
  return d;
}

PerceptualMemory Example() {
  PerceptualMemory m;
  knowledge::ObjectAppearance a;
  a.mean_rgb = {189.3, 58.8, 54.4};
  a.height_m = 0.0257;
  a.length_m = 0.1999;
  a.width_m = 0.0282;
  m.LearnAppearance("screwdriver", a);
  a.mean_rgb = {96, 96, 101};
  m.LearnAppearance("wrench", a);
  AffordanceModel model;
  model.demos = {Demo(true, -0.017, -0.003), Demo(false, 0.08, -0.002)};
  model.learned_from = "human_1 at 10.720 s";
  m.SetAffordance("human_1", "screwdriver", model);
  model.demos = {Demo(true, 0.02, 0.0)};
  m.SetAffordance("human_2", "wrench", model);
  m.SetAffordance("human_1", "wrench", model);
  return m;
}

void ExpectError(const json& j, const std::string& path, const std::string& what) {
  try {
    PerceptualMemory::FromJson(j);
    ADD_FAILURE() << "accepted " << j.dump();
  } catch (const io::JsonInputError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos) << "expected `" << what << "` in: " << e.what();
  }
}

json Edited(const std::function<void(json&)>& edit) {
  json j = Example().ToJson();
  edit(j);
  return j;
}

TEST(PerceptualMemory, AppearancesByWord) {
  const PerceptualMemory m = Example();
  ASSERT_NE(m.Appearance("wrench"), nullptr);
  EXPECT_EQ(m.Appearance("wrench")->mean_rgb[2], 101);
  EXPECT_EQ(m.Appearance("hammer"), nullptr);
  EXPECT_EQ(m.appearances().size(), 2u);
}

TEST(PerceptualMemory, AffordancesArePerPersonAndObject) {
  const PerceptualMemory m = Example();
  ASSERT_NE(m.Affordance("human_1", "screwdriver"), nullptr);
  EXPECT_EQ(m.Affordance("human_2", "screwdriver"), nullptr) << "another person's preference is not reused";
  EXPECT_EQ(m.Affordance("human_1", "hammer"), nullptr);
  EXPECT_EQ(m.Affordance("human_1", "screwdriver")->demos.size(), 2u);
  EXPECT_EQ(m.affordances().size(), 3u);
}

// A word taught wrongly is withdrawn with everything learned under it, and only that.
TEST(PerceptualMemory, ForgettingAnObjectWithdrawsItsAppearanceAndEveryonesGrasp) {
  PerceptualMemory m = Example();
  m.ForgetObject("wrench");
  EXPECT_EQ(m.Appearance("wrench"), nullptr);
  EXPECT_EQ(m.Affordance("human_1", "wrench"), nullptr);
  EXPECT_EQ(m.Affordance("human_2", "wrench"), nullptr);
  ASSERT_NE(m.Appearance("screwdriver"), nullptr);
  ASSERT_NE(m.Affordance("human_1", "screwdriver"), nullptr);
  EXPECT_EQ(m.affordances().size(), 1u);
  EXPECT_FALSE(m.ToJson().dump().find("wrench") != std::string::npos) << m.ToJson().dump();
  m.ForgetObject("hammer");  // nothing learned under it: nothing changes
  EXPECT_EQ(m.appearances().size(), 1u);
}

TEST(PerceptualMemory, GraspPointIsTheMeanOfAuthorisedDemonstrations) {
  AffordanceModel model;
  EXPECT_FALSE(model.GraspPoint_O().has_value());
  model.demos = {Demo(false, 0.08, 0.0)};
  EXPECT_FALSE(model.GraspPoint_O().has_value()) << "a prohibited area alone gives no grasp";
  model.demos = {Demo(true, -0.02, 0.002), Demo(false, 0.08, 0.0), Demo(true, -0.04, -0.004)};
  const auto g = model.GraspPoint_O();
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->x(), -0.03, 1e-12);
  EXPECT_NEAR(g->y(), -0.001, 1e-12);
  EXPECT_EQ(model.method, AffordanceMethod::kDemonstratedPoint);
}

TEST(PerceptualMemory, JsonRoundTrip) {
  const json j = Example().ToJson();
  const PerceptualMemory back = PerceptualMemory::FromJson(j);
  EXPECT_EQ(back.ToJson(), j);
  EXPECT_EQ(back.ToJson().dump(), j.dump());
  const AffordanceDemo& d = back.Affordance("human_1", "screwdriver")->demos[1];
  EXPECT_FALSE(d.authorised);
  EXPECT_EQ(d.midpoint_O.x(), 0.08);
  EXPECT_EQ(d.index_B.y(), -0.06);
  EXPECT_EQ(PerceptualMemory::FromJson(PerceptualMemory().ToJson()).ToJson(), PerceptualMemory().ToJson());
}

TEST(PerceptualMemoryJson, MissingKeysAndWrongTypes) {
  ExpectError(json::array(), "", "expected an object");
  ExpectError(Edited([](json& j) { j.erase("objects"); }), "", "missing key \"objects\"");
  ExpectError(Edited([](json& j) { j["objects"]["wrench"].erase("width_m"); }), "objects.wrench",
              "missing key \"width_m\"");
  ExpectError(Edited([](json& j) { j["affordances"][0].erase("human"); }), "affordances[0]",
              "missing key \"human\"");
  ExpectError(Edited([](json& j) { j["affordances"][0]["demos"][1].erase("time_s"); }), "affordances[0].demos[1]",
              "missing key \"time_s\"");
  ExpectError(Edited([](json& j) { j["objects"] = json::array(); }), "objects", "expected an object");
  ExpectError(Edited([](json& j) { j["objects"]["wrench"]["height_m"] = "1"; }), "objects.wrench.height_m",
              "expected a number");
  ExpectError(Edited([](json& j) { j["objects"]["wrench"]["mean_rgb"] = {1, 2}; }), "objects.wrench.mean_rgb",
              "expected 3 numbers");
  ExpectError(Edited([](json& j) { j["objects"]["wrench"]["mean_rgb"][1] = "red"; }),
              "objects.wrench.mean_rgb[1]", "expected a finite number");
  ExpectError(Edited([](json& j) { j["affordances"][1]["demos"][0]["authorised"] = 1; }),
              "affordances[1].demos[0].authorised", "expected true or false");
  ExpectError(Edited([](json& j) { j["affordances"][1]["demos"][0]["midpoint_O"] = {0.1, 0.2, 0.3}; }),
              "affordances[1].demos[0].midpoint_O", "expected 2 numbers");
  ExpectError(Edited([](json& j) { j["affordances"] = json::object(); }), "affordances", "expected an array");
}

TEST(PerceptualMemoryJson, UnknownKeysAndMethod) {
  ExpectError(Edited([](json& j) { j["networks"] = json::array(); }), "networks", "unknown key");
  ExpectError(Edited([](json& j) { j["objects"]["wrench"]["shape"] = "long"; }), "objects.wrench.shape",
              "unknown key");
  ExpectError(Edited([](json& j) { j["affordances"][0]["demos"][0]["force"] = 1; }),
              "affordances[0].demos[0].force", "unknown key");
  ExpectError(Edited([](json& j) { j["affordances"][2]["method"] = "network"; }), "affordances[2].method",
              "\"demonstrated_point\"");
}

TEST(PerceptualMemoryJson, DuplicatePairAndNoAuthorisedDemonstration) {
  ExpectError(Edited([](json& j) { j["affordances"][2]["human"] = j["affordances"][1]["human"]; }),
              "affordances[2]", "duplicate (human, object) pair");
  ExpectError(Edited([](json& j) { j["affordances"][0]["demos"][0]["authorised"] = false; }),
              "affordances[0].demos", "at least one authorised demonstration");
  ExpectError(Edited([](json& j) { j["affordances"][1]["demos"] = json::array(); }), "affordances[1].demos",
              "at least one authorised demonstration");
}

TEST(PerceptualMemoryJson, NonFiniteNumbers) {
  const double inf = std::numeric_limits<double>::infinity();
  ExpectError(Edited([&](json& j) { j["objects"]["wrench"]["height_m"] = inf; }), "objects.wrench.height_m",
              "expected a finite number");
  ExpectError(Edited([](json& j) { j["objects"]["screwdriver"]["mean_rgb"][0] = std::nan(""); }),
              "objects.screwdriver.mean_rgb[0]", "expected a finite number");
  ExpectError(Edited([&](json& j) { j["affordances"][0]["demos"][1]["thumb_B"][2] = -inf; }),
              "affordances[0].demos[1].thumb_B[2]", "expected a finite number");
  ExpectError(Edited([](json& j) { j["affordances"][0]["demos"][0]["closing_O"] = std::nan(""); }),
              "affordances[0].demos[0].closing_O", "expected a finite number");
}

TEST(PerceptualMemoryJson, ObjectWordsAreEscapedInThePointer) {
  json j = Example().ToJson();
  j["objects"]["a/b~c"] = j["objects"]["wrench"];
  j["objects"]["a/b~c"]["length_m"] = nullptr;
  ExpectError(j, "objects.a/b~c.length_m", "expected a number");
}

// Preference reuse: a person who uses another's model (ShareAffordance) gets that model, follows
// its refinement, gets their own again with SetAffordance, and the state keeps who uses whose.
TEST(PerceptualMemory, ASharedPreferenceIsTheOwnersModel) {
  PerceptualMemory m = Example();
  m.ShareAffordance("human_3", "screwdriver", "human_1");
  EXPECT_EQ(m.Affordance("human_3", "screwdriver"), m.Affordance("human_1", "screwdriver"));
  ASSERT_NE(m.SharedFrom("human_3", "screwdriver"), nullptr);
  EXPECT_EQ(*m.SharedFrom("human_3", "screwdriver"), "human_1");
  EXPECT_EQ(m.SharedFrom("human_1", "screwdriver"), nullptr) << "an own model is shared from nobody";
  EXPECT_EQ(m.Affordance("human_3", "wrench"), nullptr) << "shared for that object only";
  EXPECT_EQ(m.affordances().size(), 3u) << "no copy: one model";
  AffordanceModel refined = *m.Affordance("human_1", "screwdriver");
  refined.demos.push_back(Demo(true, -0.03, 0.0));
  m.SetAffordance("human_1", "screwdriver", refined);
  EXPECT_EQ(m.Affordance("human_3", "screwdriver")->demos.size(), 3u) << "the sharer follows the owner's model";
  AffordanceModel own;
  own.demos = {Demo(true, 0.05, 0.0)};
  m.SetAffordance("human_3", "screwdriver", own);
  EXPECT_EQ(m.SharedFrom("human_3", "screwdriver"), nullptr);
  EXPECT_EQ(m.Affordance("human_3", "screwdriver")->demos.size(), 1u);
  // Sharing replaces an own model.
  m.ShareAffordance("human_3", "screwdriver", "human_1");
  EXPECT_EQ(m.affordances().count({"human_3", "screwdriver"}), 0u);
  EXPECT_THROW(m.ShareAffordance("human_4", "screwdriver", "human_2"), std::logic_error) << "human_2 has no model of it";
  EXPECT_THROW(m.ShareAffordance("human_1", "screwdriver", "human_1"), std::logic_error);
}

// Withdrawing a lesson also withdraws the uses of it: no pointer to a model that is gone (the
// state would not load again).
TEST(PerceptualMemory, ForgettingAPreferenceWithdrawsItsUses) {
  PerceptualMemory m = Example();
  m.ShareAffordance("human_3", "screwdriver", "human_1");
  m.ForgetAffordance("human_1", "screwdriver");
  EXPECT_EQ(m.Affordance("human_1", "screwdriver"), nullptr);
  EXPECT_EQ(m.Affordance("human_3", "screwdriver"), nullptr);
  EXPECT_TRUE(m.shares().empty());
  EXPECT_NO_THROW(PerceptualMemory::FromJson(m.ToJson()));
  m = Example();
  m.ShareAffordance("human_3", "screwdriver", "human_1");
  m.ForgetAffordance("human_3", "screwdriver");  // the user's own withdrawal keeps the owner's
  EXPECT_EQ(m.Affordance("human_3", "screwdriver"), nullptr);
  EXPECT_NE(m.Affordance("human_1", "screwdriver"), nullptr);
  m.ShareAffordance("human_3", "screwdriver", "human_1");
  m.ForgetObject("screwdriver");
  EXPECT_TRUE(m.shares().empty());
  EXPECT_NO_THROW(PerceptualMemory::FromJson(m.ToJson()));
}

TEST(PerceptualMemory, SharedPreferencesSurviveTheJsonRoundTrip) {
  EXPECT_FALSE(Example().ToJson().contains("shared_affordances")) << "a state without reuse keeps its form";
  PerceptualMemory m = Example();
  m.ShareAffordance("human_3", "wrench", "human_2");
  const json j = m.ToJson();
  ASSERT_TRUE(j.contains("shared_affordances"));
  EXPECT_EQ(j["shared_affordances"], json::parse(R"([{"human": "human_3", "object": "wrench", "uses": "human_2"}])"));
  const PerceptualMemory back = PerceptualMemory::FromJson(j);
  EXPECT_EQ(back.ToJson().dump(), j.dump());
  ASSERT_NE(back.SharedFrom("human_3", "wrench"), nullptr);
  EXPECT_EQ(*back.SharedFrom("human_3", "wrench"), "human_2");
  EXPECT_EQ(back.Affordance("human_3", "wrench"), back.Affordance("human_2", "wrench"));
}

TEST(PerceptualMemoryJson, SharedPreferencesNeedTheOwnersModel) {
  PerceptualMemory m = Example();
  m.ShareAffordance("human_3", "wrench", "human_2");
  const json good = m.ToJson();
  json j = good;
  j["shared_affordances"][0]["uses"] = "human_4";
  ExpectError(j, "shared_affordances[0].uses", "no model of wrench of human_4");
  j = good;
  j["shared_affordances"][0]["human"] = "human_1";
  ExpectError(j, "shared_affordances[0]", "own model");
  j = good;
  j["shared_affordances"].push_back(j["shared_affordances"][0]);
  ExpectError(j, "shared_affordances[1]", "duplicate");
  j = good;
  j["shared_affordances"][0].erase("uses");
  ExpectError(j, "shared_affordances[0]", "missing key \"uses\"");
  j = good;
  j["shared_affordances"][0]["colour"] = 1;
  ExpectError(j, "shared_affordances[0].colour", "unknown key");
}

}  // namespace
}  // namespace irl::agent::memory
