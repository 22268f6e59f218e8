// Tests of agent/memory/semantic_memory.h: concepts with unique ids grounded to words,
// relations, task goals, the database of people, and the strict JSON reading of the
// agent-state file (each error names its key path, sim/io/json_path.h).
#include "agent/memory/semantic_memory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>

#include "sim/io/json_path.h"

namespace irl::agent::memory {
namespace {
using nlohmann::json;

knowledge::Human H(int tag, const std::string& name, const std::string& hand) {
  knowledge::Human h;
  h.tag_id = tag;
  h.name = name;
  h.dominant_hand = hand;
  return h;
}

SemanticMemory Example() {
  SemanticMemory m;
  const int give = m.AddConcept(ConceptKind::kTask, "give", {"give", "hand_over"}, "human_1 at 3.000 s");
  const int pickup = m.AddConcept(ConceptKind::kSkill, "pickup", {"pickup"}, "prior");
  const int sd = m.AddConcept(ConceptKind::kObject, "screwdriver", {"screwdriver"}, "human_1 at 5.000 s");
  m.AddConcept(ConceptKind::kLocation, "hand", {"hand"}, "prior");
  m.AddConcept(ConceptKind::kRelation, "In", {"in"}, "prior");
  m.Relate(pickup, "step_of", give);
  m.Relate(sd, "is_a", sd);
  m.SetTaskGoal("give", *knowledge::ParseGoal("In(?obj, hand)"));
  m.UpsertHuman(H(1, "Alice", "right"), "prior");
  m.UpsertHuman(H(2, "", ""), "human_2 at 40.000 s");
  return m;
}

// FromJson(j) throws io::JsonInputError at `path` whose message contains `what`.
void ExpectError(const json& j, const std::string& path, const std::string& what) {
  try {
    SemanticMemory::FromJson(j);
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

TEST(SemanticMemory, ConceptIdsAreUniqueAndStable) {
  SemanticMemory m;
  std::set<int> ids;
  for (const auto& label : {"give", "screwdriver", "wrench", "hand"}) {
    ids.insert(m.AddConcept(ConceptKind::kObject, label, {label}, "prior"));
  }
  EXPECT_EQ(ids.size(), 4u);
  for (int id : ids) EXPECT_GE(id, 1);
  // The same kind and label is the same concept; another kind with the label is another.
  const int sd = m.Find(ConceptKind::kObject, "screwdriver")->id;
  EXPECT_EQ(m.AddConcept(ConceptKind::kObject, "screwdriver", {"driver"}, "later"), sd);
  const int task = m.AddConcept(ConceptKind::kTask, "screwdriver", {}, "prior");
  EXPECT_NE(task, sd);
  EXPECT_EQ(ids.count(task), 0u);
  EXPECT_EQ(m.concepts().size(), 5u);
  EXPECT_EQ(m.Get(sd)->label, "screwdriver");
  EXPECT_EQ(m.Get(9999), nullptr);
  // Adding words again keeps the first provenance and does not duplicate words.
  const Concept* c = m.Get(sd);
  EXPECT_EQ(c->learned_from, "prior");
  EXPECT_EQ(c->words, (std::vector<std::string>{"screwdriver", "driver"}));
  m.AddConcept(ConceptKind::kObject, "screwdriver", {"driver", "screwdriver"}, "again");
  EXPECT_EQ(m.Get(sd)->words.size(), 2u);
}

TEST(SemanticMemory, WordsGroundToConceptsOfTheirKind) {
  const SemanticMemory m = Example();
  const Concept* give = m.Ground("hand_over", ConceptKind::kTask);
  ASSERT_NE(give, nullptr);
  EXPECT_EQ(give->label, "give");
  EXPECT_EQ(m.Ground("give", ConceptKind::kTask), give);
  EXPECT_EQ(m.Ground("give", ConceptKind::kObject), nullptr);
  EXPECT_EQ(m.Ground("wrench", ConceptKind::kObject), nullptr) << "an unknown object word grounds to nothing";
  EXPECT_EQ(m.Ground("in", ConceptKind::kRelation)->label, "In");
  EXPECT_EQ(m.Find(ConceptKind::kLocation, "hand")->words, std::vector<std::string>{"hand"});
  EXPECT_EQ(m.Find(ConceptKind::kObject, "hand"), nullptr);
}

TEST(SemanticMemory, RelationsAreLabelledDeduplicatedEdges) {
  SemanticMemory m;
  const int give = m.AddConcept(ConceptKind::kTask, "give", {"give"}, "prior");
  const int pickup = m.AddConcept(ConceptKind::kSkill, "pickup", {"pickup"}, "prior");
  const int putin = m.AddConcept(ConceptKind::kSkill, "putin", {"putin"}, "prior");
  m.Relate(give, "has_step", pickup);
  m.Relate(give, "has_step", putin);
  m.Relate(give, "has_step", pickup);  // again: no new edge
  m.Relate(pickup, "step_of", give);
  EXPECT_EQ(m.edges().size(), 3u);
  EXPECT_EQ(m.Related(give, "has_step"), (std::vector<int>{pickup, putin}));
  EXPECT_EQ(m.Related(give, "step_of"), std::vector<int>{});
  EXPECT_EQ(m.Related(pickup, "step_of"), std::vector<int>{give});
}

TEST(SemanticMemory, TaskGoals) {
  SemanticMemory m;
  EXPECT_FALSE(m.TaskGoal("give").has_value());
  m.SetTaskGoal("give", *knowledge::ParseGoal("In(?obj, hand)"));
  ASSERT_TRUE(m.TaskGoal("give").has_value());
  EXPECT_EQ(knowledge::ToString(*m.TaskGoal("give")), "In(?obj, hand)");
  m.SetTaskGoal("give", *knowledge::ParseGoal("On(?obj, table)"));  // replaced
  EXPECT_EQ(knowledge::ToString(*m.TaskGoal("give")), "On(?obj, table)");
  EXPECT_FALSE(m.TaskGoal("take").has_value());
}

TEST(SemanticMemory, PeopleDatabase) {
  SemanticMemory m;
  EXPECT_EQ(m.FindHuman(1), nullptr);
  m.UpsertHuman(H(2, "", ""), "human_2 at 1.000 s");  // seen, not characterised yet
  ASSERT_NE(m.FindHuman(2), nullptr);
  EXPECT_FALSE(m.FindHuman(2)->Characterised());
  const Concept* c = m.Find(ConceptKind::kHuman, "human_2");
  ASSERT_NE(c, nullptr);
  const int id = c->id;
  EXPECT_TRUE(c->words.empty());
  m.UpsertHuman(H(2, "Bob", "left"), "human_2 at 9.000 s");
  EXPECT_EQ(m.FindHuman(2)->name, "Bob");
  EXPECT_EQ(m.FindHuman(2)->dominant_hand, "left");
  EXPECT_TRUE(m.FindHuman(2)->Characterised());
  EXPECT_EQ(m.Find(ConceptKind::kHuman, "human_2")->id, id) << "one concept per person";
  EXPECT_EQ(m.Ground("Bob", ConceptKind::kHuman)->id, id);
  EXPECT_EQ(m.humans().size(), 1u);
}

TEST(SemanticMemory, JsonRoundTrip) {
  const SemanticMemory m = Example();
  const json j = m.ToJson();
  const SemanticMemory back = SemanticMemory::FromJson(j);
  EXPECT_EQ(back.ToJson(), j);
  EXPECT_EQ(back.concepts().size(), m.concepts().size());
  EXPECT_EQ(back.edges().size(), 2u);
  EXPECT_EQ(back.FindHuman(1)->name, "Alice");
  EXPECT_EQ(knowledge::ToString(*back.TaskGoal("give")), "In(?obj, hand)");
  EXPECT_EQ(back.Ground("hand_over", ConceptKind::kTask)->label, "give");
  // The empty memory too.
  EXPECT_EQ(SemanticMemory::FromJson(SemanticMemory().ToJson()).ToJson(), SemanticMemory().ToJson());
}

TEST(SemanticMemory, NewIdsAfterLoadingAreFresh) {
  json j = Example().ToJson();
  j["concepts"][3]["id"] = 41;  // ids need not be dense (no edge uses this one)
  SemanticMemory m = SemanticMemory::FromJson(j);
  std::set<int> ids;
  for (const Concept& c : m.concepts()) ids.insert(c.id);
  const int id = m.AddConcept(ConceptKind::kObject, "wrench", {"wrench"}, "later");
  EXPECT_EQ(ids.count(id), 0u);
  EXPECT_GT(id, 41);
}

TEST(SemanticMemoryJson, MissingKeys) {
  ExpectError(Edited([](json& j) { j.erase("concepts"); }), "", "missing key \"concepts\"");
  ExpectError(Edited([](json& j) { j.erase("humans"); }), "", "missing key \"humans\"");
  ExpectError(Edited([](json& j) { j["concepts"][2].erase("label"); }), "concepts[2]", "missing key \"label\"");
  ExpectError(Edited([](json& j) { j["edges"][0].erase("to"); }), "edges[0]", "missing key \"to\"");
  ExpectError(Edited([](json& j) { j["humans"][1].erase("dominant_hand"); }), "humans[1]",
              "missing key \"dominant_hand\"");
}

TEST(SemanticMemoryJson, WrongTypes) {
  ExpectError(json::array(), "", "expected an object");
  ExpectError(Edited([](json& j) { j["concepts"] = json::object(); }), "concepts", "expected an array");
  ExpectError(Edited([](json& j) { j["concepts"][0]["id"] = "1"; }), "concepts[0].id", "expected an integer");
  ExpectError(Edited([](json& j) { j["concepts"][0]["id"] = 1.5; }), "concepts[0].id", "expected an integer");
  ExpectError(Edited([](json& j) { j["concepts"][1]["words"] = "pickup"; }), "concepts[1].words",
              "expected an array");
  ExpectError(Edited([](json& j) { j["concepts"][1]["words"][0] = 3; }), "concepts[1].words[0]",
              "expected a string");
  ExpectError(Edited([](json& j) { j["concepts"][0]["kind"] = "verb"; }), "concepts[0].kind", "expected task");
  ExpectError(Edited([](json& j) { j["edges"][0]["relation"] = nullptr; }), "edges[0].relation",
              "expected a string");
  ExpectError(Edited([](json& j) { j["task_goals"] = json::array(); }), "task_goals", "expected an object");
  ExpectError(Edited([](json& j) { j["humans"][0]["tag_id"] = true; }), "humans[0].tag_id",
              "expected an integer");
  ExpectError(Edited([](json& j) { j["humans"][0] = 1; }), "humans[0]", "expected an object");
}

TEST(SemanticMemoryJson, UnknownKeys) {
  ExpectError(Edited([](json& j) { j["colour"] = 1; }), "colour", "unknown key");
  ExpectError(Edited([](json& j) { j["concepts"][3]["weight"] = 1; }), "concepts[3].weight", "unknown key");
  ExpectError(Edited([](json& j) { j["edges"][1]["label"] = "x"; }), "edges[1].label", "unknown key");
  ExpectError(Edited([](json& j) { j["humans"][0]["age"] = 30; }), "humans[0].age", "unknown key");
  // A key is written as it is.
  ExpectError(Edited([](json& j) { j["humans"][0]["a/b~c"] = 30; }), "humans[0].a/b~c", "unknown key");
}

TEST(SemanticMemoryJson, DuplicatesAndDanglingEdges) {
  ExpectError(Edited([](json& j) { j["concepts"][3]["id"] = j["concepts"][1]["id"]; }), "concepts[3].id",
              "duplicate id");
  ExpectError(Edited([](json& j) { j["humans"][1]["tag_id"] = 1; }), "humans[1].tag_id", "duplicate tag id");
  ExpectError(Edited([](json& j) { j["edges"][1]["to"] = 999; }), "edges[1].to", "no concept has this id");
  ExpectError(Edited([](json& j) { j["edges"][0]["from"] = 0; }), "edges[0].from", "no concept has this id");
}

TEST(SemanticMemoryJson, IdsAndTagsOutOfRange) {
  ExpectError(Edited([](json& j) { j["concepts"][0]["id"] = 0; }), "concepts[0].id", "1..1000000");
  ExpectError(Edited([](json& j) { j["concepts"][0]["id"] = -3; }), "concepts[0].id", "1..1000000");
  ExpectError(Edited([](json& j) { j["concepts"][0]["id"] = 1000001; }), "concepts[0].id", "1..1000000");
  // 2^32 + 1 must not be read as 1 (an int conversion would wrap it).
  ExpectError(Edited([](json& j) { j["concepts"][0]["id"] = 4294967297LL; }), "concepts[0].id", "1..1000000");
  ExpectError(Edited([](json& j) { j["edges"][0]["to"] = 4294967297LL + 2; }), "edges[0].to",
              "no concept has this id");
  ExpectError(Edited([](json& j) { j["humans"][0]["tag_id"] = 50; }), "humans[0].tag_id", "0..49");
  ExpectError(Edited([](json& j) { j["humans"][0]["tag_id"] = -1; }), "humans[0].tag_id", "0..49");
  ExpectError(Edited([](json& j) { j["humans"][0]["tag_id"] = 4294967297LL; }), "humans[0].tag_id", "0..49");
}

TEST(SemanticMemoryJson, BadGoalText) {
  ExpectError(Edited([](json& j) { j["task_goals"]["give"] = "In(?obj, hand"; }), "task_goals.give",
              "expected a goal");
  ExpectError(Edited([](json& j) { j["task_goals"]["give"] = ""; }), "task_goals.give", "expected a goal");
  ExpectError(Edited([](json& j) { j["task_goals"]["give"] = 3; }), "task_goals.give", "expected a goal");
  ExpectError(Edited([](json& j) { j["task_goals"]["a/b"] = "nonsense"; }), "task_goals.a/b", "expected a goal");
}

TEST(SemanticMemoryJson, BadDominantHand) {
  ExpectError(Edited([](json& j) { j["humans"][0]["dominant_hand"] = "Right"; }), "humans[0].dominant_hand",
              "expected \"left\", \"right\" or \"\"");
  ExpectError(Edited([](json& j) { j["humans"][0]["dominant_hand"] = "both"; }), "humans[0].dominant_hand",
              "\"left\"");
}

TEST(SemanticMemoryJson, NonFiniteNumberIsNotAnInteger) {
  ExpectError(Edited([](json& j) { j["concepts"][0]["id"] = std::nan(""); }), "concepts[0].id",
              "expected an integer");
  ExpectError(Edited([](json& j) { j["humans"][0]["tag_id"] = INFINITY; }), "humans[0].tag_id",
              "expected an integer");
}

// A word taught wrongly: its concept and its relations are withdrawn; a word no longer grounds.
TEST(SemanticMemory, RemovingAConceptWithdrawsItsWordsAndEdges) {
  SemanticMemory m;
  const int wrench = m.AddConcept(ConceptKind::kObject, "wrench", {"wrench"}, "human_1 at 5.000 s");
  const int screwdriver = m.AddConcept(ConceptKind::kObject, "screwdriver", {"screwdriver"}, "human_1 at 9.000 s");
  const int hand = m.AddConcept(ConceptKind::kLocation, "hand", {"hand"}, "prior");
  m.Relate(wrench, "is_a", screwdriver);
  m.Relate(screwdriver, "goal_of", hand);
  EXPECT_FALSE(m.RemoveConcept(ConceptKind::kLocation, "wrench"));  // of another kind: none
  EXPECT_TRUE(m.RemoveConcept(ConceptKind::kObject, "wrench"));
  EXPECT_EQ(m.Ground("wrench", ConceptKind::kObject), nullptr);
  ASSERT_NE(m.Ground("screwdriver", ConceptKind::kObject), nullptr);
  EXPECT_EQ(m.edges().size(), 1u);
  EXPECT_EQ(m.Related(screwdriver, "goal_of"), std::vector<int>{hand});
  EXPECT_FALSE(m.RemoveConcept(ConceptKind::kObject, "wrench"));
  // A new concept never reuses the withdrawn id.
  EXPECT_GT(m.AddConcept(ConceptKind::kObject, "wrench", {"wrench"}, "human_1 at 20.000 s"), hand);
}

}  // namespace
}  // namespace irl::agent::memory
