// Tests of agent/memory/procedural_memory.h: skills by name (prior trees, learned steps)
// and the strict JSON reading of the agent-state file.
#include "agent/memory/procedural_memory.h"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "sim/io/json_path.h"

namespace irl::agent::memory {
namespace {
using nlohmann::json;

json PickupTree() {
  return {{"type", "IsHolding"}, {"name", "holding"}, {"parameters", {{"object", "?obj"}}}};
}

ProceduralMemory Example() {
  ProceduralMemory m;
  m.Add({"pickup", {"?obj"}, true, {}, PickupTree(), "prior"});
  m.Add({"putin", {"?loc"}, true, {}, json{{"type", "Retreat"}, {"name", "r"}, {"parameters", json::object()}},
         "prior"});
  m.Add({"give", {"?obj"}, false, {{"pickup", {"?obj"}}, {"putin", {"hand"}}}, nullptr, "human_1 at 3.160 s"});
  return m;
}

void ExpectError(const json& j, const std::string& path, const std::string& what) {
  try {
    ProceduralMemory::FromJson(j);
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

TEST(ProceduralMemory, AddFindAndReplace) {
  ProceduralMemory m = Example();
  ASSERT_NE(m.Find("give"), nullptr);
  EXPECT_FALSE(m.Find("give")->prior);
  EXPECT_EQ(m.Find("give")->steps.size(), 2u);
  EXPECT_EQ(knowledge::ToString(m.Find("give")->steps[1]), "putin(hand)");
  EXPECT_TRUE(m.Find("pickup")->prior);
  EXPECT_EQ(m.Find("pickup")->tree, PickupTree());
  EXPECT_EQ(m.Find("take"), nullptr);
  EXPECT_EQ(m.FindMutable("take"), nullptr);
  m.FindMutable("give")->steps.pop_back();
  EXPECT_EQ(m.Find("give")->steps.size(), 1u);
  m.Add({"give", {"?obj"}, false, {}, nullptr, "again"});  // replaces
  EXPECT_TRUE(m.Find("give")->steps.empty());
  EXPECT_EQ(m.Find("give")->learned_from, "again");
  EXPECT_EQ(m.skills().size(), 3u);
}

TEST(ProceduralMemory, JsonRoundTrip) {
  const json j = Example().ToJson();
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.size(), 3u);
  const ProceduralMemory back = ProceduralMemory::FromJson(j);
  EXPECT_EQ(back.ToJson(), j);
  EXPECT_EQ(back.Find("give")->steps, Example().Find("give")->steps);
  EXPECT_EQ(back.Find("pickup")->params, std::vector<std::string>{"?obj"});
  EXPECT_TRUE(back.Find("give")->tree.is_null());
  EXPECT_EQ(ProceduralMemory::FromJson(json::array()).ToJson(), json::array());
}

TEST(ProceduralMemoryJson, MissingKeysAndWrongTypes) {
  ExpectError(json::object(), "", "expected an array");
  ExpectError(Edited([](json& j) { j[0].erase("prior"); }), "[0]", "missing key \"prior\"");
  ExpectError(Edited([](json& j) { j[1].erase("tree"); }), "[1]", "missing key \"tree\"");
  ExpectError(Edited([](json& j) { j[0]["steps"][0].erase("args"); }), "[0].steps[0]", "missing key \"args\"");
  ExpectError(Edited([](json& j) { j[0]["prior"] = "false"; }), "[0].prior", "expected true or false");
  ExpectError(Edited([](json& j) { j[0]["name"] = 7; }), "[0].name", "expected a string");
  ExpectError(Edited([](json& j) { j[0]["params"] = "?obj"; }), "[0].params", "expected an array");
  ExpectError(Edited([](json& j) { j[0]["params"].push_back(1); }), "[0].params[1]", "expected a string");
  ExpectError(Edited([](json& j) { j[0]["steps"][1]["args"][0] = nullptr; }), "[0].steps[1].args[0]",
              "expected a string");
  ExpectError(Edited([](json& j) { j[0]["steps"] = nullptr; }), "[0].steps", "expected an array");
  ExpectError(Edited([](json& j) { j[0]["steps"][0] = "pickup(?obj)"; }), "[0].steps[0]", "expected an object");
  ExpectError(Edited([](json& j) { j[1]["tree"] = json::array(); }), "[1].tree", "expected a behaviour tree or null");
  ExpectError(Edited([](json& j) { j[1]["tree"] = "tree"; }), "[1].tree", "expected a behaviour tree or null");
  ExpectError(Edited([](json& j) { j[2] = 3; }), "[2]", "expected an object");
}

TEST(ProceduralMemoryJson, UnknownKeys) {
  ExpectError(Edited([](json& j) { j[1]["cost"] = 1; }), "[1].cost", "unknown key");
  ExpectError(Edited([](json& j) { j[0]["steps"][1]["when"] = 1; }), "[0].steps[1].when", "unknown key");
}

TEST(ProceduralMemoryJson, DuplicateAndEmptySkillNames) {
  ExpectError(Edited([](json& j) { j[2]["name"] = "give"; }), "[2].name", "duplicate skill \"give\"");
  ExpectError(Edited([](json& j) { j[0]["name"] = ""; }), "[0].name", "expected a skill name");
}

TEST(ProceduralMemoryJson, AProcedureThatCallsItselfIsRejected) {
  // give -> take -> give would expand forever.
  json j = Example().ToJson();
  j.push_back({{"name", "take"}, {"params", {"?obj"}}, {"prior", false},
               {"steps", {{{"skill", "give"}, {"args", {"?obj"}}}}}, {"tree", nullptr}, {"learned_from", "x"}});
  j[0]["steps"].push_back({{"skill", "take"}, {"args", {"?obj"}}});  // j[0] is give (sorted)
  ASSERT_EQ(j[0]["name"], "give");
  ExpectError(j, "[0].steps[2].skill", "calls itself");
  json self = Example().ToJson();
  self[0]["steps"][0]["skill"] = "give";
  ExpectError(self, "[0].steps[0].skill", "calls itself");
}

}  // namespace
}  // namespace irl::agent::memory
