// Tests of runner/input/mistake_reader.cc (the people's scripted mistakes and repairs: a say
// step's "mistake" {wrong_part | wrong_word} and "corrects", the "stop" step): each parses to
// the expected ScriptStep fields; each misuse is an InputError naming the key path, and through
// `irlbench validate` exit 2 naming the file and the key.
#include "runner/input/mistake_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <unistd.h>

#include "runner/input/input_error.h"
#include "runner/input/scenario.h"
#include "tests/runner/irlbench_process.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {
using operators::ScriptStep;

const std::string kAssets = irl::test_support::AssetsDir();

// Alice (screwdriver: handle, not shaft; wrench: head, not handle) and Bob; a request, a return, a stop.
const char* kBase = R"JSON({
  "schema_version": 1, "name": "mistakes", "seed": 3,
  "world": {"objects": [
    {"id": "screwdriver_1", "model": "screwdriver", "word": "screwdriver", "pose": {"x": 0.08, "y": -0.085}},
    {"id": "wrench_1", "model": "socket_wrench", "word": "wrench", "pose": {"x": -0.08, "y": 0.085}}]},
  "render": {"wrist": false, "scene": false},
  "task": {"type": "interaction"},
  "agent": {"known_humans": [{"tag": 1, "name": "Alice", "dominant_hand": "right"}]},
  "operators": [
    {"id": "h1", "tag": 1, "name": "Alice", "dominant_hand": "right",
     "preferences": {"screwdriver": {"authorised": ["handle"], "prohibited": ["shaft"]},
                     "socket_wrench": {"authorised": ["head"], "prohibited": ["handle"]}},
     "teaching": {"give": {"goal": "the goal is {object} in hand", "steps": ["pickup {object}", "putin hand"]}}},
    {"id": "h2", "tag": 2, "name": "Bob", "dominant_hand": "left"}],
  "script": [
    {"operator": "h1", "arrive": true},
    {"operator": "h1", "say": "give screwdriver"},
    {"operator": "h1", "stop": true, "concurrent": true, "delay_s": 4},
    {"operator": "h1", "return": "screwdriver"}],
  "limits": {"max_sim_time_s": 60}
})JSON";

Json Base() { return ParseJsonText(kBase, "mistakes.json"); }

void FailsAt(const Json& bad, const std::string& key, const std::string& words) {
  try {
    ParseScenario(bad.dump(), "mistakes.json", kAssets);
    ADD_FAILURE() << bad["script"].dump() << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(MistakeReader, AStopStepIsSaidDuringTheRequestBeforeIt) {
  const Scenario s = ParseScenario(kBase, "mistakes.json", kAssets);
  const ScriptStep& st = s.interaction->script[2];
  EXPECT_EQ(st.kind, ScriptStep::Kind::kStop);
  EXPECT_TRUE(st.concurrent);
  EXPECT_DOUBLE_EQ(st.delay_s, 4.0);
  Json j = Base();
  j["script"][2].erase("concurrent");
  FailsAt(j, "script[2].stop", "concurrent");
  j = Base();
  j["script"][2]["stop"] = false;
  FailsAt(j, "script[2].stop", "expected true");
  j = Base();
  j["script"][2]["say"] = "stop";
  FailsAt(j, "script[2]", "exactly one of");
  j = Base();  // after an arrival, not a request
  j["script"][1] = {{"operator", "h1"}, {"stop", true}, {"concurrent", true}};
  FailsAt(j, "script[1].stop", "follows the request");
}

TEST(MistakeReader, AWrongPartIsAnotherPartOfTheRequestedObject) {
  Json j = Base();
  j["script"][1]["mistake"] = {{"wrong_part", "shaft"}};
  const Scenario s = ParseScenario(j.dump(), "mistakes.json", kAssets);
  EXPECT_EQ(s.interaction->script[1].wrong_part, "shaft");
  EXPECT_TRUE(s.interaction->script[1].wrong_word.empty());
  j["script"][1]["mistake"] = {{"wrong_part", "blade"}};
  FailsAt(j, "script[1].mistake.wrong_part", "has no part `blade`");
  j["script"][1]["mistake"] = {{"wrong_part", "handle"}};
  FailsAt(j, "script[1].mistake.wrong_part", "no mistake");
  j["script"][1]["mistake"] = {{"wrong_part", "shaft"}, {"wrong_word", "wrench"}};
  FailsAt(j, "script[1].mistake", "exactly one of");
  j["script"][1]["mistake"] = {{"wrong_parts", "shaft"}};
  FailsAt(j, "script[1].mistake.wrong_parts", "wrong_part");
  j = Base();  // Bob has no preference for the screwdriver: no grasp of his is shown
  j["script"][0]["operator"] = "h2";
  j["script"][1]["operator"] = "h2";
  j["script"][2]["operator"] = "h2";
  j["script"][3]["operator"] = "h2";
  j["script"][1]["mistake"] = {{"wrong_part", "shaft"}};
  FailsAt(j, "script[1].mistake.wrong_part", "no preference");
  j = Base();
  j["script"][3] = {{"operator", "h1"}, {"say", "why"}, {"mistake", {{"wrong_part", "shaft"}}}};
  FailsAt(j, "script[3].mistake", "only a `say` step that is a request");
}

TEST(MistakeReader, AWrongWordIsSaidForTheObjectMeantAndCorrectedLater) {
  Json j = Base();
  j["script"][1] = {{"operator", "h1"}, {"say", "give wrench"},
                    {"request", {{"task", "give"}, {"objects", {"screwdriver"}}}}, {"mistake", {{"wrong_word", "wrench"}}}};
  j["script"].push_back({{"operator", "h1"}, {"say", "that is not the wrench, it is the screwdriver"}, {"corrects", "wrench"}});
  const Scenario s = ParseScenario(j.dump(), "mistakes.json", kAssets);
  EXPECT_EQ(s.interaction->script[1].wrong_word, "wrench");
  EXPECT_EQ(s.interaction->script[1].objects, std::vector<std::string>{"screwdriver"});
  const ScriptStep& c = s.interaction->script[4];
  EXPECT_EQ(c.corrects, "wrench");
  EXPECT_EQ(c.corrected_to, "screwdriver");
  EXPECT_TRUE(c.task.empty());  // a correction is no request
  Json bad = j;
  bad["script"][1]["mistake"] = {{"wrong_word", "hammer"}};
  FailsAt(bad, "script[1].mistake.wrong_word", "no object is called `hammer`");
  bad["script"][1]["mistake"] = {{"wrong_word", "screwdriver"}};
  FailsAt(bad, "script[1].mistake.wrong_word", "no mistake");
  bad = j;
  bad["script"][1]["say"] = "give it to me";
  FailsAt(bad, "script[1].mistake.wrong_word", "must hold `wrench`");
  bad = j;
  bad["script"][4]["corrects"] = "screwdriver";
  FailsAt(bad, "script[4].corrects", "uncorrected mistake");
  bad = j;
  bad["script"][4]["say"] = "the wrench is wrong";
  FailsAt(bad, "script[4].corrects", "not the wrench");
  bad = j;
  bad["script"][4]["case"] = "variant";
  FailsAt(bad, "script[4].corrects", "not a request");
  bad = j;
  bad["script"].push_back(bad["script"][4]);  // corrected twice
  FailsAt(bad, "script[5].corrects", "uncorrected mistake");
}

TEST(MistakeReader, YouAreWrongFollowsARequestOfTheSamePerson) {
  Json j = Base();
  j["script"].push_back({{"operator", "h1"}, {"say", "you are wrong"}, {"you_are_wrong", true}});
  const Scenario s = ParseScenario(j.dump(), "mistakes.json", kAssets);
  EXPECT_TRUE(s.interaction->script[4].you_are_wrong);
  EXPECT_TRUE(s.interaction->script[4].task.empty());
  Json bad = j;
  bad["script"][4]["you_are_wrong"] = false;
  FailsAt(bad, "script[4].you_are_wrong", "expected true");
  bad = j;
  bad["script"][4]["say"] = "that was bad";
  FailsAt(bad, "script[4].you_are_wrong", "\"you are wrong\"");
  bad = j;
  bad["script"][4]["request"] = {{"task", "give"}, {"objects", {"screwdriver"}}};
  FailsAt(bad, "script[4].you_are_wrong", "not a request");
  bad = j;  // Bob asked for nothing
  bad["script"][4]["operator"] = "h2";
  FailsAt(bad, "script[4].you_are_wrong", "no earlier request of operator `h2`");
}

TEST(MistakeReader, AStopStepMayNameTheSpeedAtWhichItIsSaid) {
  Json j = Base();
  EXPECT_DOUBLE_EQ(ParseScenario(j.dump(), "mistakes.json", kAssets).interaction->script[2].stop_at_rad_s, 0.1);
  j["script"][2]["stop_at_rad_s"] = 1.0;
  EXPECT_DOUBLE_EQ(ParseScenario(j.dump(), "mistakes.json", kAssets).interaction->script[2].stop_at_rad_s, 1.0);
  Json bad = j;
  bad["script"][2]["stop_at_rad_s"] = 0.0;
  FailsAt(bad, "script[2].stop_at_rad_s", "");
  bad = j;
  bad["script"][1]["stop_at_rad_s"] = 1.0;
  FailsAt(bad, "script[1].stop_at_rad_s", "only a `stop` step");
}

// Concurrent: said during the grasp of the request just before it, by the same person.
TEST(MistakeReader, YouAreWrongDuringAGraspFollowsTheRequestItInterrupts) {
  Json j = Base();
  j["script"][2] = {{"operator", "h1"}, {"say", "you are wrong"}, {"you_are_wrong", true}, {"concurrent", true}};
  const Scenario s = ParseScenario(j.dump(), "mistakes.json", kAssets);
  EXPECT_TRUE(s.interaction->script[2].you_are_wrong);
  EXPECT_TRUE(s.interaction->script[2].concurrent);
  Json bad = j;  // after the return, not during a request
  bad["script"].push_back(bad["script"][2]);
  FailsAt(bad, "script[4].you_are_wrong", "during the grasp of the request it follows");
}

// Or once the object is lifted that much (the fingers closed on it): only beside a concurrent one.
TEST(MistakeReader, YouAreWrongDuringAGraspMayWaitUntilTheObjectIsLifted) {
  Json j = Base();
  j["script"][2] = {{"operator", "h1"}, {"say", "you are wrong"}, {"you_are_wrong", true}, {"concurrent", true},
                    {"once_lifted_m", 0.1}};
  EXPECT_DOUBLE_EQ(ParseScenario(j.dump(), "mistakes.json", kAssets).interaction->script[2].once_lifted_m, 0.1);
  Json bad = j;
  bad["script"][2]["once_lifted_m"] = 0.0;
  FailsAt(bad, "script[2].once_lifted_m", "");
  bad = j;
  bad["script"][2].erase("concurrent");
  FailsAt(bad, "script[2].once_lifted_m", "only a `concurrent`");
  bad = j;
  bad["script"][1]["once_lifted_m"] = 0.1;
  FailsAt(bad, "script[1].once_lifted_m", "only a `you_are_wrong` step");
}

TEST(MistakeReader, BinaryExitsTwoNamingFileAndKey) {
  Json j = Base();
  j["script"][1]["mistake"] = {{"wrong_part", "blade"}};
  const std::string path = "/tmp/irlbench_mistake_reader_" + std::to_string(getpid()) + ".json";
  std::ofstream(path) << j.dump(2);
  const test_support::CmdResult r = test_support::Irlbench("validate " + path);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ": script[1].mistake.wrong_part: "), std::string::npos) << r.output;
  std::remove(path.c_str());
}

TEST(MistakeReader, TheRepairScenariosParse) {
  for (const char* name : {"dialogue/mistakes_and_repair.json", "dialogue/stop_mid_motion.json",
                           "dialogue/stop_at_full_speed.json", "dialogue/wrong_during_grasp.json",
                           "dialogue/wrong_while_carried.json"}) {
    const std::string path = std::string(irl::test_support::SourceDir()) + "/scenarios/" + name;
    EXPECT_NO_THROW(ReadScenario(path, irl::test_support::AssetsDir())) << path;
  }
}

}  // namespace
}  // namespace irl::runner
