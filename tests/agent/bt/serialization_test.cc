#include "agent/bt/serialization.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "agent/bt/decorators.h"
#include "agent/bt/fallback.h"
#include "agent/bt/leaves.h"
#include "agent/bt/parallel.h"
#include "agent/bt/sequence.h"
#include "tests/agent/bt/test_nodes.h"

namespace irl::agent::bt {
namespace {

using testing::FlagCondition;
using testing::ScriptedAction;

// A registry as the agent would make one: leaves bound to a (here trivial) world model.
struct World {
  bool in_hand = false;
};

NodeRegistry MakeRegistry(World* world) {
  NodeRegistry registry;
  registry.Register("IsInHand", [world](const std::string& name, const nlohmann::json& p) {
    CheckParameterKeys(p, {"object"});
    const std::string object = GetString(p, "object");
    return std::make_unique<Condition>(
        name, [world](double) { return world->in_hand; }, "IsInHand", nlohmann::json{{"object", object}});
  });
  registry.Register("PickUp", [world](const std::string& name, const nlohmann::json& p) {
    CheckParameterKeys(p, {"object", "speed_m_s"});
    const nlohmann::json params{{"object", GetString(p, "object")},
                                {"speed_m_s", GetDouble(p, "speed_m_s")}};
    return std::make_unique<Action>(
        name,
        [world](double) {
          world->in_hand = true;
          return Status::kSuccess;
        },
        "PickUp", params);
  });
  registry.Register("ScriptedAction", [](const std::string& name, const nlohmann::json& p) {
    CheckParameterKeys(p, {"result", "running_ticks"});
    const auto result = StatusFromString(GetString(p, "result"));
    if (!result) throw ParameterError("result", "expected a status name");
    return std::make_unique<ScriptedAction>(name, *result, static_cast<int>(GetInt(p, "running_ticks")));
  });
  registry.Register("Flag", [](const std::string& name, const nlohmann::json& p) {
    CheckParameterKeys(p, {"value"});
    return std::make_unique<FlagCondition>(name, GetBool(p, "value"));
  });
  registry.Register("ForHuman", [](const std::string& name, const nlohmann::json& p) {
    CheckParameterKeys(p, {"human"});
    return std::make_unique<FunctionDecorator>(
        name, [](Node& child, double now_s) { return child.Tick(now_s); }, "ForHuman",
        nlohmann::json{{"human", GetString(p, "human")}});
  });
  return registry;
}

// Every built-in type plus registered leaves and a user-defined decorator.
std::unique_ptr<Node> MakeSkillTree(World* world, const NodeRegistry& registry) {
  auto root = std::make_unique<ReactiveFallback>("give");
  root->AddChild(registry.Create("IsInHand", "done", {{"object", "screwdriver"}}));
  auto& steps = root->Emplace<Sequence>("steps");
  auto& par = steps.Emplace<Parallel>("look", 2, -1);
  par.Emplace<FlagCondition>("scene_seen", true);
  par.Emplace<FlagCondition>("human_seen", true);
  par.Emplace<ScriptedAction>("listen", Status::kSuccess, 1);
  auto& retry = steps.Emplace<Retry>("try_pickup", 3);
  retry.SetChild(registry.Create("PickUp", "pickup", {{"object", "screwdriver"}, {"speed_m_s", 0.25}}));
  auto& inv = steps.Emplace<Inverter>("not_busy");
  inv.SetChild(std::make_unique<FlagCondition>("busy", false));
  auto& rs = steps.Emplace<ReactiveSequence>("guarded");
  rs.Emplace<FlagCondition>("safe", true);
  auto& fb = rs.Emplace<Fallback>("hand");
  auto for_alice = registry.Create("ForHuman", "for_alice", {{"human", "alice"}});
  static_cast<Decorator&>(*for_alice).SetChild(
      std::make_unique<ScriptedAction>("right_hand", Status::kSuccess, 0));
  fb.AddChild(std::move(for_alice));
  fb.Emplace<ScriptedAction>("default_hand", Status::kFailure, 2);
  return root;
}

TEST(SerializationTest, RoundTripIsIdentical) {
  World world;
  const NodeRegistry registry = MakeRegistry(&world);
  const auto tree = MakeSkillTree(&world, registry);
  const nlohmann::json json = ToJson(*tree);
  const auto loaded = NodeFromJson(json, registry);
  EXPECT_EQ(ToJson(*loaded), json);
  EXPECT_EQ(ToJsonString(*loaded), ToJsonString(*tree));
  // and from text, as stored on disk
  const auto reloaded = NodeFromJsonString(ToJsonString(*tree), registry);
  EXPECT_EQ(ToJsonString(*reloaded), ToJsonString(*tree));
  // the loaded tree is the same tree
  int nodes_a = 0, nodes_b = 0;
  ForEachNode(*tree, [&](const Node&, int) { ++nodes_a; });
  ForEachNode(*loaded, [&](const Node&, int) { ++nodes_b; });
  EXPECT_EQ(nodes_a, 17);
  EXPECT_EQ(nodes_a, nodes_b);
  ASSERT_NE(FindNode(*loaded, "give/steps/guarded/hand/for_alice/right_hand"), nullptr);
  EXPECT_EQ(FindNode(*loaded, "give/steps/try_pickup")->parameters()["num_attempts"], 3);
}

TEST(SerializationTest, LoadedTreeBehavesLikeTheOriginal) {
  World world_a, world_b;
  const NodeRegistry registry_a = MakeRegistry(&world_a);
  const NodeRegistry registry_b = MakeRegistry(&world_b);
  Tree a(MakeSkillTree(&world_a, registry_a));
  Tree b(NodeFromJson(ToJson(*MakeSkillTree(&world_b, registry_b)), registry_b));
  StatusRecorder ra, rb;
  a.AddObserver(&ra);
  b.AddObserver(&rb);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(a.Tick(0.1 * k), b.Tick(0.1 * k)) << k;
  }
  EXPECT_EQ(a.status(), Status::kSuccess);
  ASSERT_EQ(ra.changes().size(), rb.changes().size());
  for (std::size_t i = 0; i < ra.changes().size(); ++i) {
    EXPECT_EQ(ToJson(ra.changes()[i]), ToJson(rb.changes()[i])) << i;
  }
}

TEST(SerializationTest, Format) {
  Retry retry("try", 2, std::make_unique<FlagCondition>("ok", true));
  EXPECT_EQ(ToJsonString(retry, -1),
            R"({"children":[{"name":"ok","parameters":{"value":true},"type":"Flag"}],)"
            R"("name":"try","parameters":{"num_attempts":2},"type":"Retry"})");
  Sequence empty("empty");
  EXPECT_EQ(ToJson(empty), (nlohmann::json{{"type", "Sequence"}, {"name", "empty"},
                                           {"parameters", nlohmann::json::object()},
                                           {"children", nlohmann::json::array()}}));
  Tree tree(std::make_unique<Parallel>("p", 1, 1));
  EXPECT_EQ(ToJson(tree)["parameters"], (nlohmann::json{{"success_threshold", 1}, {"failure_threshold", 1}}));
  // "parameters" and "children" may be omitted when loading
  const NodeRegistry registry;
  const auto loaded = NodeFromJson(nlohmann::json{{"type", "Sequence"}, {"name", "s"}}, registry);
  EXPECT_EQ(loaded->type(), "Sequence");
  EXPECT_EQ(loaded->child_count(), 0u);
}

// The error a load throws: json_path and message.
std::pair<std::string, std::string> LoadError(const std::string& text, const NodeRegistry& registry) {
  try {
    NodeFromJsonString(text, registry);
  } catch (const SerializationError& e) {
    EXPECT_NE(std::string(e.what()).find(e.message()), std::string::npos);
    return {e.json_path(), e.message()};
  }
  ADD_FAILURE() << "no error for " << text;
  return {};
}

TEST(SerializationTest, UnknownTypeNamesItsJsonPath) {
  World world;
  const NodeRegistry registry = MakeRegistry(&world);
  const auto [path, message] = LoadError(R"({"type": "Sequence", "name": "root", "children": [
      {"type": "Flag", "name": "a", "parameters": {"value": true}},
      {"type": "Fallback", "name": "b", "children": [{"type": "Grab", "name": "g"}]}]})",
                                         registry);
  EXPECT_EQ(path, "children[1].children[0].type");
  EXPECT_NE(message.find("unknown node type 'Grab'"), std::string::npos) << message;
  EXPECT_NE(message.find("IsInHand"), std::string::npos) << message;  // lists the known types
  try {
    NodeFromJson(nlohmann::json{{"type", "Grab"}, {"name", "g"}}, registry);
    FAIL();
  } catch (const SerializationError& e) {
    EXPECT_EQ(e.json_path(), "type");
    EXPECT_NE(std::string(e.what()).find("behaviour-tree JSON at type: unknown node type 'Grab'"),
              std::string::npos)
        << e.what();
  }
}

TEST(SerializationTest, StructuralErrorsNameTheirJsonPath) {
  World world;
  const NodeRegistry registry = MakeRegistry(&world);
  struct Case {
    const char* json;
    const char* path;
    const char* message_part;
  };
  const Case cases[] = {
      {R"([1, 2])", "", "expected a node object"},
      {R"({"name": "x"})", "", "missing \"type\""},
      {R"({"type": 3, "name": "x"})", "type", "expected a string"},
      {R"({"type": "Sequence"})", "", "missing \"name\""},
      {R"({"type": "Sequence", "name": ""})", "name", "non-empty"},
      {R"({"type": "Sequence", "name": "a/b"})", "name", "no '/'"},
      {R"({"type": "Sequence", "name": "s", "colour": "red"})", "colour", "unknown key 'colour'"},
      {R"({"type": "Sequence", "name": "s", "parameters": []})", "parameters", "expected an object"},
      {R"({"type": "Sequence", "name": "s", "parameters": {"x": 1}})", "parameters.x",
       "unknown parameter 'x'"},
      {R"({"type": "Sequence", "name": "s", "children": {}})", "children", "expected an array"},
      {R"({"type": "Sequence", "name": "s", "children": [{"type": "Flag", "name": "a", "parameters": {"value": true}},
                                                         {"type": "Flag", "name": "a", "parameters": {"value": false}}]})",
       "children[1].name", "duplicate sibling name 'a'"},
      {R"({"type": "Retry", "name": "r", "parameters": {"num_attempts": "three"}, "children": [
            {"type": "Flag", "name": "a", "parameters": {"value": true}}]})",
       "parameters.num_attempts", "expected an integer"},
      {R"({"type": "Retry", "name": "r", "parameters": {"num_attempts": 0}, "children": [
            {"type": "Flag", "name": "a", "parameters": {"value": true}}]})",
       "parameters.num_attempts", "1..1000000"},
      {R"({"type": "Retry", "name": "r", "children": [{"type": "Flag", "name": "a", "parameters": {"value": true}}]})",
       "parameters.num_attempts", "missing parameter 'num_attempts'"},
      {R"({"type": "Inverter", "name": "i"})", "", "needs exactly one child, has 0"},
      {R"({"type": "Inverter", "name": "i", "children": [{"type": "Flag", "name": "a", "parameters": {"value": true}},
                                                         {"type": "Flag", "name": "b", "parameters": {"value": true}}]})",
       "children[1]", "needs exactly one child, has 2"},
      {R"({"type": "Flag", "name": "a", "parameters": {"value": true}, "children": [{"type": "Sequence", "name": "s"}]})",
       "children[0]", "has no children"},
      {R"({"type": "Parallel", "name": "p", "parameters": {"success_threshold": 3, "failure_threshold": 1},
           "children": [{"type": "Flag", "name": "a", "parameters": {"value": true}}]})",
       "parameters", "can never succeed"},
      {R"({"type": "Parallel", "name": "p", "parameters": {"success_threshold": 0, "failure_threshold": 1}})",
       "parameters.success_threshold", "non-zero"},
      {R"({"type": "Sequence", "name": "s", "children": [{"type": "IsInHand", "name": "h", "parameters": {"object": 7}}]})",
       "children[0].parameters.object", "expected a string"},
      {R"({"type": "Sequence", "name": "s", "children": [{"type": "IsInHand", "name": "h"}]})",
       "children[0].parameters.object", "missing parameter 'object'"},
      {R"({"type": "Sequence", "name": "s",)", "", "invalid JSON"},
  };
  for (const Case& c : cases) {
    const auto [path, message] = LoadError(c.json, registry);
    EXPECT_EQ(path, c.path) << c.json << "\n" << message;
    EXPECT_NE(message.find(c.message_part), std::string::npos) << c.json << "\n" << message;
  }
}

TEST(SerializationTest, KeyPathsWriteKeysAsTheyAre) {
  const NodeRegistry registry;
  const auto [path, message] = LoadError(R"({"type": "Sequence", "name": "s", "a/b": 1})", registry);
  EXPECT_EQ(path, "a/b");
}

TEST(NodeRegistryTest, BuiltInsAndRegistration) {
  NodeRegistry registry;
  EXPECT_EQ(registry.types(), (std::vector<std::string>{"Fallback", "Inverter", "Parallel", "ReactiveFallback",
                                                        "ReactiveSequence", "Retry", "Sequence"}));
  auto factory = [](const std::string& name, const nlohmann::json&) {
    return std::make_unique<FlagCondition>(name);
  };
  EXPECT_THROW(registry.Register("Sequence", factory), std::invalid_argument);
  EXPECT_THROW(registry.Register("", factory), std::invalid_argument);
  EXPECT_THROW(registry.Register("X", nullptr), std::invalid_argument);
  registry.Register("Flag", factory);
  EXPECT_THROW(registry.Register("Flag", factory), std::invalid_argument);
  EXPECT_TRUE(registry.Contains("Flag"));
  EXPECT_THROW(registry.Create("Nope", "n", nlohmann::json::object()), std::out_of_range);
  // This factory ignores the parameters: FlagCondition reports {"value": true}, not {}.
  EXPECT_THROW(registry.Create("Flag", "f", nlohmann::json::object()), std::logic_error);
  registry.Register("Liar", [](const std::string& name, const nlohmann::json&) {
    return std::make_unique<Sequence>(name);
  });
  EXPECT_THROW(registry.Create("Liar", "l", nlohmann::json::object()), std::logic_error);
  const auto [path, message] = LoadError(R"({"type": "Liar", "name": "l"})", registry);
  EXPECT_EQ(path, "");
  EXPECT_NE(message.find("made a node of type 'Sequence'"), std::string::npos) << message;
}

}  // namespace
}  // namespace irl::agent::bt
