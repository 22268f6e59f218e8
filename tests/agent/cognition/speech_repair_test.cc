// Tests of the speech repair of IrlAgent (agent/cognition/speech_repair.cc) on words alone (no
// camera frame): a request heard without its object, then its object word alone, is one request.
#include "agent/cognition/irl_agent.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/support/build_paths.h"

namespace irl::agent::cognition {
namespace {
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

// An agent that knows give (its goal and steps) and the words screwdriver and wrench.
std::unique_ptr<IrlAgent> Taught() {
  auto agent = std::make_unique<IrlAgent>(Config());
  json s = agent->SaveState();
  memory::SemanticMemory sem = memory::SemanticMemory::FromJson(s["semantic"]);
  const int give = sem.AddConcept(memory::ConceptKind::kTask, "give", {"give"}, "human_1 at 3.160 s");
  sem.AddConcept(memory::ConceptKind::kObject, "screwdriver", {"screwdriver"}, "human_1 at 5.000 s");
  sem.AddConcept(memory::ConceptKind::kObject, "wrench", {"wrench"}, "human_1 at 25.000 s");
  sem.Relate(sem.Find(memory::ConceptKind::kSkill, "pickup")->id, "step_of", give);
  sem.SetTaskGoal("give", *knowledge::ParseGoal("In(?obj, hand)"));
  s["semantic"] = sem.ToJson();
  memory::ProceduralMemory proc = memory::ProceduralMemory::FromJson(s["procedural"]);
  proc.Add({"give", {"?obj"}, false, {{"pickup", {"?obj"}}, {"putin", {"hand"}}}, nullptr, "human_1 at 3.160 s"});
  s["procedural"] = proc.ToJson();
  agent->LoadState(s);
  return agent;
}

struct Reply {
  std::vector<std::string> asked;  // "question:about"
  std::vector<json> trace;
};

Reply Hear(IrlAgent& agent, const std::string& text, double confidence, double time_s) {
  io::Observation obs;
  obs.time_s = time_s;
  io::Heard heard;
  io::Speech s;
  s.speaker = "operator:h1";
  s.text = text;
  s.confidence = confidence;
  s.time_s = time_s;
  heard.speech.push_back(s);
  Reply r;
  const io::AgentOutput out = agent.Tick(obs, heard);
  for (const io::Speech& said : out.speech) {
    if (said.act == "ask") r.asked.push_back(said.question + ":" + said.about);
  }
  for (const std::string& t : out.trace) r.trace.push_back(json::parse(t));
  return r;
}

bool Traced(const Reply& r, const char* key, const std::string& value) {
  for (const json& t : r.trace) {
    if (t.contains(key) && t[key] == value) return true;
  }
  return false;
}

TEST(SpeechRepair, AnObjectWordAloneCompletesTheRequestHeardWithoutIt) {
  std::unique_ptr<IrlAgent> agent = Taught();
  EXPECT_EQ(Hear(*agent, "give", 0.9, 1.0).asked,
            (std::vector<std::string>{"unclear_speech:a request without all its arguments"}));
  const Reply r = Hear(*agent, "wrench", 0.9, 2.0);
  for (const std::string& q : r.asked) EXPECT_EQ(q.rfind("unclear", 0), std::string::npos) << q;  // (no one in view: who?)
  EXPECT_TRUE(Traced(r, "understood", "give wrench")) << json(r.trace).dump(1);
  EXPECT_TRUE(Traced(r, "request_started", "give(wrench)")) << json(r.trace).dump(1);
}

TEST(SpeechRepair, AnObjectWordAloneWithNoRequestBeforeItIsNoRequest) {
  std::unique_ptr<IrlAgent> agent = Taught();
  EXPECT_EQ(Hear(*agent, "wrench", 0.9, 1.0).asked, (std::vector<std::string>{"unclear_speech:not a request"}));
}

}  // namespace
}  // namespace irl::agent::cognition
