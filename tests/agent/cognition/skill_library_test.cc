// Tests of agent/cognition/skill_library.h: the prior templates load through a registry bound to a
// SkillContext and round-trip through JSON; person branches; variable binding; the request
// trees the IRL process grows, their checks in order, and where ticking them stops (the
// impasse) for each missing piece of knowledge.
#include "agent/cognition/skill_library.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agent/bt/observer.h"
#include "agent/bt/serialization.h"
#include "agent/bt/tree.h"
#include "agent/cognition/impasse.h"
#include "tests/agent/cognition/fake_skill_context.h"

namespace irl::agent::cognition {
namespace {
using nlohmann::json;
using testing::FakeSkillContext;

// Every node's name, depth first ("a/b/c" paths).
void Paths(const json& node, const std::string& prefix, std::vector<std::string>* out) {
  const std::string path = prefix.empty() ? node["name"].get<std::string>() : prefix + "/" + node["name"].get<std::string>();
  out->push_back(path);
  if (node.contains("children")) {
    for (const json& c : node["children"]) Paths(c, path, out);
  }
}

std::vector<std::string> ChildNames(const json& node) {
  std::vector<std::string> out;
  for (const json& c : node["children"]) out.push_back(c["name"]);
  return out;
}

const json& GraspByPreference(const json& pickup) {
  for (const json& c : pickup["children"][1]["children"]) {
    if (c["name"] == "grasp_by_preference") return c;
  }
  throw std::logic_error("no grasp_by_preference");
}

void ExpectRoundTrip(const json& tree, SkillContext& ctx) {
  const bt::NodeRegistry registry = MakeRegistry(ctx);
  std::unique_ptr<bt::Node> node;
  ASSERT_NO_THROW(node = bt::NodeFromJson(tree, registry)) << tree.dump(1);
  EXPECT_EQ(bt::ToJson(*node), tree);
  EXPECT_EQ(bt::ToJsonString(*node), tree.dump(2) + "\n");
}

// --- Registry and templates -------------------------------------------------------------------

TEST(SkillLibrary, RegistryKnowsEveryLeafType) {
  FakeSkillContext ctx;
  const bt::NodeRegistry registry = MakeRegistry(ctx);
  for (const LeafType& t : LeafTypes()) EXPECT_TRUE(registry.Contains(t.type)) << t.type;
  for (const char* control : {"Sequence", "Fallback"}) EXPECT_TRUE(registry.Contains(control));
  EXPECT_FALSE(registry.Contains("Teleport"));
}

TEST(SkillLibrary, LeavesRejectUnknownAndNonStringParameters) {
  FakeSkillContext ctx;
  const bt::NodeRegistry registry = MakeRegistry(ctx);
  const json ok = {{"type", "KnowsObject"}, {"name", "k"}, {"parameters", {{"object", "cup"}, {"impasse", "unknown_object"}}}};
  EXPECT_NO_THROW(bt::NodeFromJson(ok, registry));
  json unknown = ok;
  unknown["parameters"]["colour"] = "red";
  EXPECT_THROW(bt::NodeFromJson(unknown, registry), bt::SerializationError);
  json number = ok;
  number["parameters"]["object"] = 3;
  EXPECT_THROW(bt::NodeFromJson(number, registry), bt::SerializationError);
  const json action = {{"type", "Grasp"}, {"name", "g"}, {"parameters", {{"location", "hand"}}}};
  EXPECT_THROW(bt::NodeFromJson(action, registry), bt::SerializationError);
}

TEST(SkillLibrary, PickupTemplateHasTheDocumentedShape) {
  const json t = PickupTemplate();
  std::vector<std::string> paths;
  Paths(t, "", &paths);
  EXPECT_EQ(paths, (std::vector<std::string>{
                       "pickup(?obj)", "pickup(?obj)/holding", "pickup(?obj)/do", "pickup(?obj)/do/sees",
                       "pickup(?obj)/do/grasp_by_preference", "pickup(?obj)/do/grasp_by_preference/default",
                       "pickup(?obj)/do/grasp_by_preference/default/knows_grasp",
                       "pickup(?obj)/do/grasp_by_preference/default/trusts_grasp",
                       "pickup(?obj)/do/grasp_by_preference/default/grasp", "pickup(?obj)/do/post:holding"}));
  const json& knows = GraspByPreference(t)["children"][0]["children"][0];
  EXPECT_EQ(knows["type"], "HasAffordance");
  EXPECT_EQ(knows["parameters"], (json{{"human", "?human"}, {"object", "?obj"}, {"impasse", "missing_affordance"}}));
  EXPECT_EQ(t["type"], "Fallback");
}

TEST(SkillLibrary, PutinTemplateChecksTheReceiver) {
  const json t = PutinTemplate();
  EXPECT_EQ(t["name"], "putin(?loc)");
  EXPECT_EQ(ChildNames(t["children"][1]), (std::vector<std::string>{"holding", "knows_receiver", "move_to", "release",
                                                                       "retreat", "post:delivered"}));
  EXPECT_EQ(t["children"][1]["children"][1]["parameters"], (json{{"impasse", "unknown_human"}}));
}

TEST(SkillLibrary, EveryTemplateRoundTripsThroughTheRegistry) {
  FakeSkillContext ctx;
  ExpectRoundTrip(PickupTemplate(), ctx);
  ExpectRoundTrip(PutinTemplate(), ctx);
  json with_branches = PickupTemplate();
  AddHumanBranch(&with_branches, "human_1");
  AddHumanBranch(&with_branches, "human_2");
  ExpectRoundTrip(with_branches, ctx);
  ExpectRoundTrip(BindVariables(with_branches, {{"?obj", "wrench"}, {"?human", "human_2"}}), ctx);
  ExpectRoundTrip(BindVariables(PutinTemplate(), {{"?loc", "hand"}}), ctx);
}

// --- Person branches ----------------------------------------------------------------------------

TEST(SkillLibrary, AddHumanBranchInsertsBeforeDefaultAndIsIdempotent) {
  json t = PickupTemplate();
  EXPECT_TRUE(AddHumanBranch(&t, "human_1"));
  EXPECT_EQ(ChildNames(GraspByPreference(t)), (std::vector<std::string>{"human_1", "default"}));
  EXPECT_TRUE(AddHumanBranch(&t, "human_2"));
  EXPECT_EQ(ChildNames(GraspByPreference(t)), (std::vector<std::string>{"human_1", "human_2", "default"}));
  const json before = t;
  EXPECT_FALSE(AddHumanBranch(&t, "human_1"));
  EXPECT_FALSE(AddHumanBranch(&t, "human_2"));
  EXPECT_EQ(t, before);
  // The branch: IsHuman, HasAffordance (no impasse: the default branch asks), the act-or-ask
  // gate, Grasp.
  const json& b = GraspByPreference(t)["children"][1];
  EXPECT_EQ(b["type"], "Sequence");
  ASSERT_EQ(b["children"].size(), 4u);
  EXPECT_EQ(b["children"][0]["type"], "IsHuman");
  EXPECT_EQ(b["children"][0]["parameters"], (json{{"human", "human_2"}}));
  EXPECT_EQ(b["children"][1]["type"], "HasAffordance");
  EXPECT_EQ(b["children"][1]["parameters"], (json{{"human", "human_2"}, {"object", "?obj"}}));
  EXPECT_EQ(b["children"][2]["type"], "TrustsGrasp");
  EXPECT_EQ(b["children"][2]["parameters"],
            (json{{"human", "human_2"}, {"object", "?obj"}, {"impasse", "uncertain_prediction"}}));
  EXPECT_EQ(b["children"][3]["type"], "Grasp");
  EXPECT_EQ(b["children"][3]["parameters"], (json{{"human", "human_2"}, {"object", "?obj"}}));
}

TEST(SkillLibrary, AddHumanBranchOnAnotherTreeThrowsAndChangesNothing) {
  for (json t : {PutinTemplate(), json{{"type", "IsHolding"}, {"name", "h"}, {"parameters", {{"object", "?obj"}}}},
                 json(nullptr), json{{"type", "Fallback"}, {"name", "p"}, {"parameters", json::object()},
                                     {"children", {{{"type", "Retreat"}, {"name", "r"}, {"parameters", json::object()}}}}}}) {
    const json before = t;
    EXPECT_THROW(AddHumanBranch(&t, "human_1"), std::invalid_argument) << before.dump();
    EXPECT_EQ(t, before) << "a failed AddHumanBranch changed the tree";
  }
}

// --- Variables -----------------------------------------------------------------------------------

TEST(SkillLibrary, BindVariablesReplacesEveryStringButNotKeys) {
  json t = PickupTemplate();
  AddHumanBranch(&t, "human_1");
  const json b = BindVariables(t, {{"?obj", "screwdriver"}, {"?human", "human_2"}});
  EXPECT_EQ(b["name"], "pickup(screwdriver)");
  EXPECT_EQ(b.dump().find('?'), std::string::npos) << b.dump();
  const json& def = GraspByPreference(b)["children"][1];
  EXPECT_EQ(def["children"][0]["parameters"],
            (json{{"human", "human_2"}, {"object", "screwdriver"}, {"impasse", "missing_affordance"}}));
  // Keys and non-strings are left alone; an unbound variable stays.
  const json odd = {{"?obj", 3}, {"list", {"?obj", 1.5, true, nullptr, "?loc"}}};
  EXPECT_EQ(BindVariables(odd, {{"?obj", "cup"}}), (json{{"?obj", 3}, {"list", {"cup", 1.5, true, nullptr, "?loc"}}}));
  EXPECT_EQ(BindVariables(t, {}), t);
  // The longer of two variables sharing a prefix wins.
  EXPECT_EQ(BindVariables(json("?obj ?o"), {{"?o", "A"}, {"?obj", "B"}}), json("B A"));
  // Every occurrence, and a value containing the variable is not replaced again.
  EXPECT_EQ(BindVariables(json("?obj+?obj"), {{"?obj", "x?obj"}}), json("x?obj+x?obj"));
}

// --- Request trees --------------------------------------------------------------------------------

struct Memories {
  memory::ProceduralMemory procedures;
  memory::SemanticMemory semantic;
};

// The prior skills; give learned with `steps` of {pickup(?obj), putin(hand)} (goal known if
// steps >= 0; -1: give not learned at all).
Memories WithGive(int steps, const std::vector<std::string>& branches = {}) {
  Memories m;
  json pickup = PickupTemplate();
  for (const auto& b : branches) AddHumanBranch(&pickup, b);
  m.procedures.Add({"pickup", {"?obj"}, true, {}, pickup, "prior"});
  m.procedures.Add({"putin", {"?loc"}, true, {}, PutinTemplate(), "prior"});
  if (steps >= 0) {
    m.semantic.SetTaskGoal("give", *knowledge::ParseGoal("In(?obj, hand)"));
    memory::SkillRecord give{"give", {"?obj"}, false, {}, nullptr, "human_1 at 1.000 s"};
    const std::vector<knowledge::SkillStep> all = {{"pickup", {"?obj"}}, {"putin", {"hand"}}};
    for (int i = 0; i < steps; ++i) give.steps.push_back(all[i]);
    m.procedures.Add(give);
  }
  return m;
}

const Request kGiveScrewdriver{"give", {"screwdriver"}, "human_1"};

// The leaf checks at the top of a request tree: (type, parameters).
std::vector<std::pair<std::string, json>> Checks(const json& tree) {
  std::vector<std::pair<std::string, json>> out;
  for (const json& c : tree["children"]) out.emplace_back(c["type"], c["parameters"]);
  return out;
}

TEST(RequestTree, UnknownTaskChecksPersonGoalAndObjects) {
  const Memories m = WithGive(-1);
  const json t = RequestTree(kGiveScrewdriver, m.procedures, m.semantic);
  EXPECT_EQ(t["type"], "Sequence");
  EXPECT_EQ(t["name"], "request:give(screwdriver)");
  EXPECT_EQ(Checks(t), (std::vector<std::pair<std::string, json>>{
                           {"KnowsHuman", {{"impasse", "unknown_human"}}},
                           {"KnowsGoal", {{"task", "give"}, {"impasse", "unknown_goal"}}},
                           {"KnowsObject", {{"object", "screwdriver"}, {"impasse", "unknown_object"}}}}));
  EXPECT_EQ(ChildNames(t), (std::vector<std::string>{"knows_human", "knows_goal", "knows:screwdriver"}));
}

TEST(RequestTree, LearnedTaskWithNoStepYet) {
  const Memories m = WithGive(0);
  const json t = RequestTree(kGiveScrewdriver, m.procedures, m.semantic);
  EXPECT_EQ(ChildNames(t), (std::vector<std::string>{"knows_human", "knows_goal", "knows:screwdriver",
                                                      "give(screwdriver)", "goal_reached"}));
  const json& achieve = t["children"][3];
  EXPECT_EQ(achieve["type"], "Fallback");
  EXPECT_EQ(ChildNames(achieve), (std::vector<std::string>{"goal_holds", "procedure"}));
  EXPECT_EQ(achieve["children"][0]["parameters"], (json{{"goal", "In(screwdriver, hand)"}}));
  EXPECT_TRUE(achieve["children"][1]["children"].empty());
  EXPECT_EQ(t["children"][4]["type"], "GoalHolds");
  EXPECT_EQ(t["children"][4]["parameters"],
            (json{{"goal", "In(screwdriver, hand)"}, {"task", "give"}, {"impasse", "unknown_procedure_step"}}));
}

TEST(RequestTree, LearnedTaskExpandsItsSteps) {
  for (int steps : {1, 2}) {
    const Memories m = WithGive(steps, {"human_2"});
    const json t = RequestTree(kGiveScrewdriver, m.procedures, m.semantic);
    const json& procedure = t["children"][3]["children"][1];
    ASSERT_EQ(procedure["children"].size(), static_cast<std::size_t>(steps));
    // Each step is its skill's tree bound to the request's arguments and person.
    EXPECT_EQ(procedure["children"][0],
              BindVariables(m.procedures.Find("pickup")->tree, {{"?obj", "screwdriver"}, {"?human", "human_1"}}));
    if (steps == 2) {
      EXPECT_EQ(procedure["children"][1], BindVariables(PutinTemplate(), {{"?loc", "hand"}, {"?human", "human_1"}}));
    }
    EXPECT_EQ(t["children"].back()["name"], "goal_reached");
    FakeSkillContext ctx;
    ExpectRoundTrip(t, ctx);
  }
}

TEST(RequestTree, GoalKnownButNoProcedureRecord) {
  Memories m = WithGive(-1);
  m.semantic.SetTaskGoal("give", *knowledge::ParseGoal("In(?obj, hand)"));
  const json t = RequestTree(kGiveScrewdriver, m.procedures, m.semantic);
  EXPECT_EQ(ChildNames(t), (std::vector<std::string>{"knows_human", "knows_goal", "knows:screwdriver", "goal_reached"}));
  EXPECT_EQ(t["children"][3]["parameters"]["goal"], "In(screwdriver, hand)");
}

TEST(RequestTree, PriorSkillHasNoGoalChecks) {
  Memories m = WithGive(2);
  m.semantic.SetTaskGoal("pickup", *knowledge::ParseGoal("Holds(?obj)"));  // not used for a prior skill
  const json t = RequestTree({"pickup", {"wrench"}, "human_2"}, m.procedures, m.semantic);
  EXPECT_EQ(Checks(t)[0].first, "KnowsHuman");
  EXPECT_EQ(Checks(t)[1], (std::pair<std::string, json>{"KnowsObject", {{"object", "wrench"}, {"impasse", "unknown_object"}}}));
  ASSERT_EQ(t["children"].size(), 3u);
  EXPECT_EQ(t["children"][2], BindVariables(PickupTemplate(), {{"?obj", "wrench"}, {"?human", "human_2"}}));
  // A location argument is not an object to learn.
  const json put = RequestTree({"putin", {"hand"}, "human_1"}, m.procedures, m.semantic);
  EXPECT_EQ(ChildNames(put), (std::vector<std::string>{"knows_human", "putin(hand)"}));
}

TEST(RequestTree, ExpandSkillOfAnUnknownSkillThrows) {
  Memories m = WithGive(2);
  EXPECT_THROW(ExpandSkill("dance", {}, m.procedures, m.semantic, "human_1"), std::invalid_argument);
  m.procedures.Add({"juggle", {"?obj"}, false, {{"dance", {"?obj"}}}, nullptr, "x"});
  EXPECT_THROW(RequestTree({"juggle", {"cup"}, "human_1"}, m.procedures, m.semantic), std::invalid_argument);
  EXPECT_EQ(ToString(kGiveScrewdriver), "give(screwdriver)");
  EXPECT_TRUE(IsLocationSymbol("hand"));
  EXPECT_TRUE(IsLocationSymbol("table"));
  EXPECT_FALSE(IsLocationSymbol("wrench"));
}

// --- Ticking a request tree -------------------------------------------------------------------------

struct TickResult {
  bt::Status status = bt::Status::kIdle;
  std::string impasse;  // "" if none
  std::string path;
};

// Ticks the request tree once and finds the impasse the way the agent does: the last leaf
// that turned to failure, if it has an "impasse" parameter.
TickResult TickOnce(const Request& r, const Memories& m, FakeSkillContext& ctx) {
  const bt::NodeRegistry registry = MakeRegistry(ctx);
  bt::Tree tree = bt::TreeFromJson(RequestTree(r, m.procedures, m.semantic), registry);
  bt::StatusRecorder rec;
  tree.AddObserver(&rec);
  TickResult out;
  out.status = tree.Tick(1.0);
  for (std::size_t i = rec.changes().size(); i-- > 0;) {
    const bt::StatusChange& c = rec.changes()[i];
    if (c.current != bt::Status::kFailure) continue;
    if (c.kind != bt::NodeKind::kCondition && c.kind != bt::NodeKind::kAction) continue;
    const json p = tree.Find(c.path)->parameters();
    if (p.contains("impasse")) {
      out.impasse = p["impasse"];
      out.path = c.path;
    }
    break;
  }
  tree.RemoveObserver(&rec);
  return out;
}

FakeSkillContext KnowsEverything() {
  FakeSkillContext ctx;
  ctx.goals = {"give"};
  ctx.objects = {"screwdriver", "wrench"};
  ctx.affordances = {{"human_1", "screwdriver"}};
  return ctx;
}

TEST(RequestTreeTick, EachMissingPieceStopsAtItsImpasse) {
  const Memories m = WithGive(2);
  {
    FakeSkillContext ctx = KnowsEverything();
    ctx.human_known = false;
    const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
    EXPECT_EQ(r.status, bt::Status::kFailure);
    EXPECT_EQ(r.impasse, "unknown_human");
    EXPECT_EQ(r.path, "request:give(screwdriver)/knows_human");
    EXPECT_EQ(ctx.conditions.size(), 1u) << "nothing after the first failing check is evaluated";
  }
  {
    FakeSkillContext ctx = KnowsEverything();
    ctx.goals.clear();
    const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
    EXPECT_EQ(r.status, bt::Status::kFailure);
    EXPECT_EQ(r.impasse, "unknown_goal");
    EXPECT_EQ(r.path, "request:give(screwdriver)/knows_goal");
  }
  {
    FakeSkillContext ctx = KnowsEverything();
    ctx.objects = {"wrench"};
    const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
    EXPECT_EQ(r.status, bt::Status::kFailure);
    EXPECT_EQ(r.impasse, "unknown_object");
    EXPECT_EQ(r.path, "request:give(screwdriver)/knows:screwdriver");
    EXPECT_TRUE(ctx.actions.empty());
  }
  {
    FakeSkillContext ctx = KnowsEverything();
    ctx.affordances = {{"human_2", "screwdriver"}, {"human_1", "wrench"}};
    const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
    EXPECT_EQ(r.status, bt::Status::kFailure);
    EXPECT_EQ(r.impasse, "missing_affordance");
    EXPECT_EQ(r.path, "request:give(screwdriver)/give(screwdriver)/procedure/pickup(screwdriver)/do/"
                      "grasp_by_preference/default/knows_grasp");
    EXPECT_TRUE(ctx.actions.empty()) << "no grasp without a known affordance";
  }
}

TEST(RequestTreeTick, AnIncompleteProcedureAsksForTheNextStep) {
  for (int steps : {0, 1}) {
    const Memories m = WithGive(steps);
    FakeSkillContext ctx = KnowsEverything();
    const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
    EXPECT_EQ(r.status, bt::Status::kFailure) << steps;
    EXPECT_EQ(r.impasse, "unknown_procedure_step") << steps;
    EXPECT_EQ(r.path, "request:give(screwdriver)/goal_reached");
    EXPECT_EQ(ctx.holding, steps == 1 ? "screwdriver" : "") << "the steps known so far are executed";
  }
}

TEST(RequestTreeTick, EverythingKnownSucceeds) {
  const Memories m = WithGive(2);
  FakeSkillContext ctx = KnowsEverything();
  const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
  EXPECT_EQ(r.status, bt::Status::kSuccess);
  EXPECT_EQ(r.impasse, "");
  EXPECT_EQ(ctx.actions, (std::vector<std::string>{R"(Grasp{"human":"human_1","object":"screwdriver"})",
                                                   R"(MoveTo{"location":"hand"})", "OpenGripper{}", "Retreat{}"}));
  EXPECT_EQ(ctx.delivered_object, "screwdriver");
  EXPECT_EQ(ctx.delivered, "hand");
}

TEST(RequestTreeTick, APersonsBranchIsUsedForThatPersonOnly) {
  const Memories m = WithGive(2, {"human_2"});
  {
    FakeSkillContext ctx = KnowsEverything();
    ctx.current_human = "human_2";
    ctx.affordances = {{"human_2", "wrench"}};
    const TickResult r = TickOnce({"give", {"wrench"}, "human_2"}, m, ctx);
    EXPECT_EQ(r.status, bt::Status::kSuccess);
    ASSERT_FALSE(ctx.actions.empty());
    EXPECT_EQ(ctx.actions[0], R"(Grasp{"human":"human_2","object":"wrench"})");
  }
  {
    // human_1 asks for the wrench: human_2's branch is skipped, the default branch asks.
    FakeSkillContext ctx = KnowsEverything();
    ctx.affordances = {{"human_2", "wrench"}};
    const TickResult r = TickOnce({"give", {"wrench"}, "human_1"}, m, ctx);
    EXPECT_EQ(r.status, bt::Status::kFailure);
    EXPECT_EQ(r.impasse, "missing_affordance");
    EXPECT_EQ(r.path, "request:give(wrench)/give(wrench)/procedure/pickup(wrench)/do/grasp_by_preference/default/"
                      "knows_grasp");
  }
}

TEST(RequestTreeTick, AFailingActionIsNotAnImpasse) {
  const Memories m = WithGive(2);
  FakeSkillContext ctx = KnowsEverything();
  ctx.actions_succeed = false;
  const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
  EXPECT_EQ(r.status, bt::Status::kFailure);
  EXPECT_EQ(r.impasse, "");
}

TEST(Impasse, NamesRoundTrip) {
  ASSERT_EQ(ImpasseNames().size(), 12u);
  for (const std::string& n : ImpasseNames()) {
    const auto t = ImpasseFromName(n);
    ASSERT_TRUE(t.has_value()) << n;
    EXPECT_EQ(ImpasseName(*t), n);
  }
  EXPECT_STREQ(ImpasseName(ImpasseType::kMissingAffordance), "missing_affordance");
  EXPECT_STREQ(ImpasseName(ImpasseType::kUnclearWord), "unclear_word");
  EXPECT_STREQ(ImpasseName(ImpasseType::kUnknownWord), "unknown_word");
  EXPECT_STREQ(ImpasseName(ImpasseType::kSynonym), "synonym");
  EXPECT_STREQ(ImpasseName(ImpasseType::kContradiction), "contradiction");
  EXPECT_FALSE(ImpasseFromName("unknown").has_value());
}

}  // namespace
}  // namespace irl::agent::cognition

namespace irl::agent::cognition {
namespace {

// The act-or-ask gate on crafted tau: below tau_thresh the agent grasps, at or above it
// the request stops at the gate with the impasse uncertain_prediction, and nothing is grasped.
TEST(RequestTreeTick, TheTrustGateActsBelowTheThresholdAndAsksAtOrAboveIt) {
  const Memories m = WithGive(2);
  const std::string gate_path =
      "request:give(screwdriver)/give(screwdriver)/procedure/pickup(screwdriver)/do/grasp_by_preference/default/"
      "trusts_grasp";
  for (const double tau : {0.0, 0.49, 0.5, 0.51, 1.0}) {
    FakeSkillContext ctx = KnowsEverything();
    ctx.taus = {tau};
    const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
    ASSERT_EQ(ctx.decisions.size(), 1u) << tau;
    EXPECT_DOUBLE_EQ(ctx.decisions[0].threshold, 0.5);
    if (tau < 0.5) {
      EXPECT_EQ(r.status, bt::Status::kSuccess) << tau;
      EXPECT_FALSE(ctx.decisions[0].ask);
      EXPECT_EQ(ctx.holding.empty() ? ctx.delivered_object : ctx.holding, "screwdriver");
    } else {
      EXPECT_EQ(r.status, bt::Status::kFailure) << tau;
      EXPECT_TRUE(ctx.decisions[0].ask);
      EXPECT_EQ(r.impasse, "uncertain_prediction") << tau;
      EXPECT_EQ(r.path, gate_path);
      for (const std::string& a : ctx.actions) EXPECT_EQ(a.rfind("Grasp", 0), std::string::npos) << a;
    }
  }
}

TEST(RequestTreeTick, APersonsGateFallsThroughToTheDefaultGateWithTheSameDecision) {
  const Memories m = WithGive(2, {"human_1"});
  FakeSkillContext ctx = KnowsEverything();
  ctx.taus = {0.9, 0.1};  // the second would be trusted: it must not be drawn in this tick
  const TickResult r = TickOnce(kGiveScrewdriver, m, ctx);
  EXPECT_EQ(r.status, bt::Status::kFailure);
  EXPECT_EQ(r.impasse, "uncertain_prediction");
  EXPECT_EQ(r.path, "request:give(screwdriver)/give(screwdriver)/procedure/pickup(screwdriver)/do/"
                    "grasp_by_preference/default/trusts_grasp");
  ASSERT_EQ(ctx.decisions.size(), 1u) << "one decision, asked once";
  EXPECT_EQ(ctx.taus.size(), 1u);
}

}  // namespace
}  // namespace irl::agent::cognition

namespace irl::agent::cognition {
namespace {

// The bin skill (thesis 4.2): prior, its tree checks the person only (the bin is a location, not
// an object to learn), clears the bin once and stops when it looks empty.
TEST(RequestTree, BinpickIsAPriorSkillOnTheBin) {
  Memories m = WithGive(2);
  m.procedures.Add({"binpick", {"?loc"}, true, {}, BinpickTemplate(), "prior"});
  EXPECT_TRUE(IsLocationSymbol("bin"));
  const Request r{"binpick", {"bin"}, "human_1"};
  const json t = RequestTree(r, m.procedures, m.semantic);
  EXPECT_EQ(ChildNames(t), (std::vector<std::string>{"knows_human", "binpick(bin)"}));
  EXPECT_EQ(ChildNames(t["children"][1]), (std::vector<std::string>{"bin_empty", "do"}));
  FakeSkillContext ctx;
  ExpectRoundTrip(t, ctx);

  const TickResult done = TickOnce(r, m, ctx);
  EXPECT_EQ(done.status, bt::Status::kSuccess);
  EXPECT_EQ(ctx.actions, (std::vector<std::string>{R"(ClearBin{"location":"bin"})"}));
  // Seen empty already: nothing to do.
  ctx.actions.clear();
  EXPECT_EQ(TickOnce(r, m, ctx).status, bt::Status::kSuccess);
  EXPECT_TRUE(ctx.actions.empty());
  // A clearing that stops at its move budget fails the request, without an impasse to ask about.
  FakeSkillContext fails;
  fails.actions_succeed = false;
  const TickResult failed = TickOnce(r, m, fails);
  EXPECT_EQ(failed.status, bt::Status::kFailure);
  EXPECT_EQ(failed.impasse, "");
}

}  // namespace
}  // namespace irl::agent::cognition
