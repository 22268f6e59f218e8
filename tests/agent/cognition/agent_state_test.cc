// Tests of IrlAgent::SaveState / LoadState (agent/cognition/irl_agent.h): the saved memories load
// back to the same state, and a malformed state (user input: `--agent-state FILE`) throws
// io::JsonInputError (key path, what is wrong) and leaves the agent as it was. Also
// replays the inputs the agent-state fuzzer found (tests/data/fuzz_regressions/agent_state/).
#include "agent/cognition/irl_agent.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/io/json_path.h"
#include "tests/support/build_paths.h"

namespace irl::agent::cognition {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

IrlAgentConfig Config() {
  IrlAgentConfig c;
  c.body.urdf_path = std::string(::irl::test_support::AssetsDir()) + "/robot/ur10e.urdf";
  knowledge::Human alice;
  alice.tag_id = 1;
  alice.name = "Alice";
  alice.dominant_hand = "right";
  c.known_humans = {alice};
  return c;
}

// The state after a give(screwdriver) lesson, built with the memories' own writers (so that it
// follows their format): give learned with two steps and its goal, the screwdriver's
// appearance, Alice's grasp and her branch of pickup, Bob (tag 2) characterised.
json LearnedState(const IrlAgent& fresh) {
  json s = fresh.SaveState();
  memory::SemanticMemory sem = memory::SemanticMemory::FromJson(s["semantic"]);
  const int give = sem.AddConcept(memory::ConceptKind::kTask, "give", {"give"}, "human_1 at 3.160 s");
  const int sd = sem.AddConcept(memory::ConceptKind::kObject, "screwdriver", {"screwdriver"}, "human_1 at 5.000 s");
  sem.Relate(sem.Find(memory::ConceptKind::kSkill, "pickup")->id, "step_of", give);
  sem.Relate(sd, "is_a", sd);
  sem.SetTaskGoal("give", *knowledge::ParseGoal("In(?obj, hand)"));
  knowledge::Human bob;
  bob.tag_id = 2;
  bob.name = "Bob";
  bob.dominant_hand = "left";
  sem.UpsertHuman(bob, "human_2 at 40.000 s");
  s["semantic"] = sem.ToJson();

  memory::ProceduralMemory proc = memory::ProceduralMemory::FromJson(s["procedural"]);
  proc.Add({"give", {"?obj"}, false, {{"pickup", {"?obj"}}, {"putin", {"hand"}}}, nullptr, "human_1 at 3.160 s"});
  AddHumanBranch(&proc.FindMutable("pickup")->tree, "human_1");
  s["procedural"] = proc.ToJson();

  memory::PerceptualMemory perc = memory::PerceptualMemory::FromJson(s["perceptual"]);
  knowledge::ObjectAppearance a;
  a.mean_rgb = {189.28, 58.84, 54.41};
  a.height_m = 0.0257;
  a.length_m = 0.1999;
  a.width_m = 0.0282;
  perc.LearnAppearance("screwdriver", a);
  memory::AffordanceModel m;
  memory::AffordanceDemo d;
  d.thumb_B = {0.7886, -0.1166, 0.0127};
  d.index_B = {0.7721, -0.0699, 0.0127};
  d.midpoint_O = {-0.0173, -0.0026};
  d.height_m = 0.0127;
  d.closing_O = 1.6298;
  d.time_s = 7.88;
  m.demos.push_back(d);
  d.authorised = false;
  d.midpoint_O = {0.0805, -0.0024};
  m.demos.push_back(d);
  m.learned_from = "human_1 at 10.720 s";
  perc.SetAffordance("human_1", "screwdriver", m);
  s["perceptual"] = perc.ToJson();
  s["part_words"] = json::array({{{"human", "human_1"}, {"object", "screwdriver"}, {"part", "handle"}}});
  return s;
}

// Index of the skill `name` in the state's procedural array.
std::size_t SkillIndex(const json& s, const std::string& name) {
  for (std::size_t i = 0; i < s["procedural"].size(); ++i) {
    if (s["procedural"][i]["name"] == name) return i;
  }
  throw std::logic_error("no skill " + name);
}

class AgentState : public ::testing::Test {
 protected:
  void SetUp() override {
    agent_ = std::make_unique<IrlAgent>(Config());
    learned_ = LearnedState(*agent_);
  }

  // LoadState(edited learned state) throws at `path` with `what`, and the agent (which
  // had loaded the learned state) is unchanged.
  void ExpectRejected(const std::function<void(json&)>& edit, const std::string& path, const std::string& what) {
    agent_->LoadState(learned_);
    const json before = agent_->SaveState();
    json bad = learned_;
    edit(bad);
    try {
      agent_->LoadState(bad);
      ADD_FAILURE() << "accepted a malformed state; expected " << path << ": " << what;
    } catch (const io::JsonInputError& e) {
      EXPECT_EQ(e.path(), path) << e.what();
      EXPECT_NE(e.message().find(what), std::string::npos) << "expected `" << what << "` in: " << e.what();
    }
    EXPECT_EQ(agent_->SaveState(), before) << "a rejected state changed the agent";
  }

  std::unique_ptr<IrlAgent> agent_;
  json learned_;
};

TEST_F(AgentState, FreshStateRoundTrips) {
  const json s = agent_->SaveState();
  EXPECT_EQ(s["format"], "irlbench-agent-state");
  EXPECT_EQ(s["version"], 1);
  EXPECT_NO_THROW(agent_->LoadState(s));
  EXPECT_EQ(agent_->SaveState(), s);
  EXPECT_NE(agent_->semantic().FindHuman(1), nullptr);
  EXPECT_TRUE(agent_->procedural().Find("pickup")->prior);
}

TEST_F(AgentState, LearnedStateRoundTrips) {
  agent_->LoadState(learned_);
  const json once = agent_->SaveState();
  EXPECT_EQ(once, learned_);
  IrlAgent other(Config());
  other.LoadState(once);
  EXPECT_EQ(other.SaveState(), once);
  EXPECT_EQ(other.SaveState().dump(2), once.dump(2));
  // What was loaded is what the agent knows.
  EXPECT_EQ(other.procedural().Find("give")->steps.size(), 2u);
  EXPECT_NE(other.perceptual().Affordance("human_1", "screwdriver"), nullptr);
  EXPECT_EQ(other.semantic().FindHuman(2)->dominant_hand, "left");
  const json known = other.KnowledgeReport()["known"];
  EXPECT_EQ(known["tasks"][0]["task"], "give(?obj)");
  EXPECT_EQ(known["grasp_preferences"][0]["part_word"], "handle");
  const json trees = other.SkillTrees();
  EXPECT_TRUE(trees.contains("give"));
}

TEST_F(AgentState, TheWordsPeopleTaughtAreSavedAndUnderstoodAfterLoading) {
  // A fresh agent knows only its prior vocabulary (assets/agent/vocabulary.json).
  EXPECT_FALSE(agent_->vocabulary().Find("give"));
  EXPECT_FALSE(agent_->vocabulary().Find("deliver"));
  EXPECT_TRUE(agent_->vocabulary().Find("pickup"));
  // Taught: give and the screwdriver (LearnedState), and deliver as another word for give.
  json s = learned_;
  memory::SemanticMemory sem = memory::SemanticMemory::FromJson(s["semantic"]);
  sem.AddConcept(memory::ConceptKind::kTask, "give", {"deliver"}, "human_1 at 26.860 s");
  s["semantic"] = sem.ToJson();
  agent_->LoadState(s);
  ASSERT_TRUE(agent_->vocabulary().Find("deliver"));
  EXPECT_EQ(agent_->vocabulary().Find("deliver")->lemma, "give");
  EXPECT_EQ(agent_->vocabulary().Find("deliver")->pos, language::PartOfSpeech::kVerb);
  EXPECT_EQ(agent_->vocabulary().Find("screwdriver")->pos, language::PartOfSpeech::kNoun);
  EXPECT_FALSE(agent_->vocabulary().Find("alice")) << "a person's name is not a word of a request";
  // Saved and loaded by another agent: the same words.
  IrlAgent other(Config());
  other.LoadState(agent_->SaveState());
  EXPECT_EQ(other.vocabulary().Find("deliver")->lemma, "give");
  // Loading the fresh state forgets them.
  other.LoadState(IrlAgent(Config()).SaveState());
  EXPECT_FALSE(other.vocabulary().Find("deliver"));
}

// What the agent says to `text` heard with confidence 0.9 at `time_s` (no camera frame: the
// words alone), as the questions it asks ("unknown_word", "unclear_speech", ...).
std::vector<std::string> QuestionsTo(IrlAgent& agent, const std::string& text, double time_s) {
  io::Observation obs;
  obs.time_s = time_s;
  io::Heard heard;
  io::Speech s;
  s.speaker = "operator:h1";
  s.text = text;
  s.confidence = 0.9;
  s.time_s = time_s;
  heard.speech.push_back(s);
  std::vector<std::string> asked;
  for (const io::Speech& said : agent.Tick(obs, heard).speech) {
    if (said.act == "ask") asked.push_back(said.question + ":" + said.about);
  }
  return asked;
}

TEST_F(AgentState, AWordDeniedBeforeIsSavedAndNeverAgainTakenForANewWord) {
  // "drive" (heard for "give screwdriver") is asked about, and denied.
  ASSERT_EQ(QuestionsTo(*agent_, "drive", 1.0), (std::vector<std::string>{"unknown_word:drive"}));
  QuestionsTo(*agent_, "no, I said give screwdriver", 2.0);
  const json s = agent_->SaveState();
  ASSERT_TRUE(s.contains("misheard_words")) << s.dump(1).substr(0, 400);
  EXPECT_EQ(s["misheard_words"], json::array({"drive"}));
  // Another agent, from that state: "drive" is repaired, not asked about as a new word.
  IrlAgent other(Config());
  other.LoadState(s);
  EXPECT_EQ(other.SaveState(), s);
  EXPECT_EQ(QuestionsTo(other, "drive", 1.0), (std::vector<std::string>{"unclear_speech:a word denied before"}));
  // A fresh agent asks about it.
  IrlAgent fresh(Config());
  EXPECT_EQ(QuestionsTo(fresh, "drive", 1.0), (std::vector<std::string>{"unknown_word:drive"}));
  // States without the key load (saved before it existed); a malformed one is refused at the key.
  EXPECT_FALSE(learned_.contains("misheard_words"));
  ExpectRejected([](json& st) { st["misheard_words"] = "drive"; }, "misheard_words", "expected an array");
  ExpectRejected([](json& st) { st["misheard_words"] = json::array({"drive", 3}); }, "misheard_words[1]",
                 "expected a non-empty string");
}

TEST_F(AgentState, AMissingVocabularyFileIsAnErrorNamingIt) {
  IrlAgentConfig c = Config();
  c.vocabulary_file = "/nonexistent/vocabulary.json";
  try {
    IrlAgent bad(c);
    ADD_FAILURE() << "built without its vocabulary";
  } catch (const io::JsonInputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/vocabulary.json");
  }
}

TEST_F(AgentState, TheScenarioPeopleStayKnown) {
  // A state saved by an agent that knew nobody: the configuration's people are added.
  IrlAgent nobody([] {
    IrlAgentConfig c = Config();
    c.known_humans.clear();
    return c;
  }());
  const json s = nobody.SaveState();
  EXPECT_TRUE(s["semantic"]["humans"].empty());
  agent_->LoadState(s);
  ASSERT_NE(agent_->semantic().FindHuman(1), nullptr);
  EXPECT_EQ(agent_->semantic().FindHuman(1)->name, "Alice");
}

TEST_F(AgentState, WrongFormatOrVersion) {
  ExpectRejected([](json& s) { s["format"] = "irlbench-agent"; }, "format", "expected \"irlbench-agent-state\"");
  ExpectRejected([](json& s) { s["format"] = 1; }, "format", "expected a string");
  ExpectRejected([](json& s) { s["version"] = 2; }, "version", "expected 1");
  ExpectRejected([](json& s) { s["version"] = "1"; }, "version", "expected an integer");
  ExpectRejected([](json& s) { s.erase("version"); }, "", "missing key \"version\"");
  ExpectRejected([](json& s) { s["extra"] = true; }, "extra", "unknown key");
  ExpectRejected([](json& s) { s = json::array(); }, "", "expected an object");
}

TEST_F(AgentState, AMissingMemoryIsNamedAtTheRoot) {
  ExpectRejected([](json& s) { s.erase("semantic"); }, "", "missing key \"semantic\"");
  ExpectRejected([](json& s) { s.erase("procedural"); }, "", "missing key \"procedural\"");
  ExpectRejected([](json& s) { s.erase("perceptual"); }, "", "missing key \"perceptual\"");
  ExpectRejected([](json& s) { s.erase("part_words"); }, "", "missing key \"part_words\"");
}

TEST_F(AgentState, ErrorsInsideAMemoryArePrefixedWithItsPointer) {
  ExpectRejected([](json& s) { s["semantic"]["humans"][0]["dominant_hand"] = "up"; },
                 "semantic.humans[0].dominant_hand", "expected \"left\"");
  ExpectRejected([](json& s) { s["semantic"] = 3; }, "semantic", "expected an object");
  ExpectRejected([](json& s) { s["semantic"]["edges"][0]["to"] = 12345; }, "semantic.edges[0].to",
                 "no concept has this id");
  ExpectRejected([](json& s) { s["procedural"] = json::object(); }, "procedural", "expected an array");
  ExpectRejected([](json& s) { s["procedural"][0]["prior"] = 1; }, "procedural[0].prior", "expected true or false");
  ExpectRejected([](json& s) { s["perceptual"]["objects"]["screwdriver"]["height_m"] = "tall"; },
                 "perceptual.objects.screwdriver.height_m", "expected a number");
  ExpectRejected([](json& s) { s["part_words"][0].erase("part"); }, "part_words[0]", "missing key \"part\"");
  ExpectRejected([](json& s) { s["part_words"][0]["part"] = 3; }, "part_words[0].part", "expected a string");
  ExpectRejected([](json& s) { s["part_words"] = "handle"; }, "part_words", "expected an array");
}

TEST_F(AgentState, MissingPriorSkill) {
  ExpectRejected([](json& s) { s["procedural"].erase(SkillIndex(s, "putin")); }, "procedural",
                 "the prior skill \"putin\" is missing");
  ExpectRejected([](json& s) { s["procedural"][SkillIndex(s, "pickup")]["prior"] = false; }, "procedural",
                 "the prior skill \"pickup\" is missing");
}

TEST_F(AgentState, LearnedStepNamingAnUnknownSkill) {
  ExpectRejected([](json& s) { s["procedural"][SkillIndex(s, "give")]["steps"][1]["skill"] = "dance"; },
                 "procedural", "skill \"give\" step 1 uses an unknown skill");
}

TEST_F(AgentState, ProcedureCallingItself) {
  ExpectRejected([](json& s) { s["procedural"][SkillIndex(s, "give")]["steps"][0]["skill"] = "give"; },
                 "procedural[0].steps[0].skill", "calls itself");
  // Through another learned task: SkillTrees() would recurse forever.
  ExpectRejected(
      [](json& s) {
        json take = s["procedural"][SkillIndex(s, "give")];
        take["name"] = "take";
        take["steps"] = json::array({{{"skill", "give"}, {"args", {"?obj"}}}});
        s["procedural"].push_back(take);
        s["procedural"][SkillIndex(s, "give")]["steps"].push_back({{"skill", "take"}, {"args", {"?obj"}}});
      },
      "procedural[0].steps[2].skill", "calls itself");
}

TEST_F(AgentState, CorruptTrees) {
  ExpectRejected([](json& s) { s["procedural"][SkillIndex(s, "pickup")]["tree"]["type"] = "Teleport"; },
                 "procedural", "skill \"pickup\" tree does not load");
  ExpectRejected([](json& s) { s["procedural"][SkillIndex(s, "putin")]["tree"] = nullptr; }, "procedural",
                 "skill \"putin\" tree does not load");
  ExpectRejected(
      [](json& s) { s["procedural"][SkillIndex(s, "pickup")]["tree"]["children"][0]["parameters"]["impasse"] = 7; },
      "procedural", "skill \"pickup\" tree does not load");
  ExpectRejected([](json& s) { s["procedural"][SkillIndex(s, "putin")]["tree"]["children"][0]["children"] =
                      json::array({{{"type", "Retreat"}, {"name", "r"}, {"parameters", json::object()}}}); },
                 "procedural", "skill \"putin\" tree does not load");
  // A tree that loads but is not a pickup the agent can grow (no grasp_by_preference
  // fallback): learning a grasp would fail in the middle of an episode.
  ExpectRejected(
      [](json& s) { s["procedural"][SkillIndex(s, "pickup")]["tree"] = s["procedural"][SkillIndex(s, "putin")]["tree"]; },
      "procedural", "skill \"pickup\"");
}

// Every input the agent-state fuzzer found: a clean load or a std::invalid_argument, and a
// loaded state is usable (its trees expand and it saves and loads back identically).
TEST(AgentStateFuzzRegressions, ReplayEveryInput) {
  const fs::path dir = fs::path(::irl::test_support::TestDataDir()) / "fuzz_regressions" / "agent_state";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no regression inputs yet";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const json j = json::parse(text.str(), nullptr, false);
    if (j.is_discarded()) continue;
    ++n;
    IrlAgent agent(Config());
    const json before = agent.SaveState();
    try {
      agent.LoadState(j);
    } catch (const std::invalid_argument& ex) {
      EXPECT_EQ(agent.SaveState(), before) << e.path();
      EXPECT_NO_THROW((void)json(std::string(ex.what())).dump()) << e.path();
      continue;
    }
    EXPECT_NO_THROW(agent.SkillTrees()) << e.path();
    const json saved = agent.SaveState();
    IrlAgent again(Config());
    again.LoadState(saved);
    EXPECT_EQ(again.SaveState(), saved) << e.path();
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace irl::agent::cognition
