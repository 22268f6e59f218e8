// Tests of runner/input/script_knowledge.h: the testbench's record of what a script taught is
// written and read back unchanged, and a malformed file is an InputError naming the key path.
#include "runner/input/script_knowledge.h"

#include <gtest/gtest.h>

#include <string>

#include "runner/input/input_error.h"

namespace irl::runner {
namespace {

ScriptKnowledge Taught() {
  ScriptKnowledge k;
  k.humans = {1, 2};
  k.task_steps = {{"give", 2}, {"pickup", 0}, {"putin", 0}};
  k.tasks_with_pickup = {"give", "pickup"};
  k.objects = {"screwdriver", "wrench"};
  k.grasps = {{1, "screwdriver"}, {2, "wrench"}};
  return k;
}

TEST(ScriptKnowledge, RoundTrip) {
  const std::string text = ScriptKnowledgeText(Taught());
  const ScriptKnowledge back = ParseScriptKnowledge(text, "t.taught.json");
  EXPECT_EQ(back.humans, Taught().humans);
  EXPECT_EQ(back.task_steps, Taught().task_steps);
  EXPECT_EQ(back.tasks_with_pickup, Taught().tasks_with_pickup);
  EXPECT_EQ(back.objects, Taught().objects);
  EXPECT_EQ(back.grasps, Taught().grasps);
  EXPECT_EQ(ScriptKnowledgeText(back), text);
}

TEST(ScriptKnowledge, CompanionFileName) {
  EXPECT_EQ(TaughtFileFor("out/agent_state.json"), "out/agent_state.taught.json");
  EXPECT_EQ(TaughtFileFor("state"), "state.taught.json");
}

void ExpectRejected(const std::string& text, const std::string& key, const std::string& word) {
  try {
    ParseScriptKnowledge(text, "bad.taught.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.taught.json");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
}

TEST(ScriptKnowledge, StrictReader) {
  const std::string head = R"({"format": "irlbench-script-knowledge", "version": 1, )";
  ExpectRejected(head + R"("humans": [], "tasks": [], "objects": [], "grasps": [], "extra": 1})", "extra", "unknown key");
  ExpectRejected(head + R"("humans": ["1"], "tasks": [], "objects": [], "grasps": []})", "humans[0]", "string");
  ExpectRejected(head + R"("humans": [], "tasks": [{"task": "give", "steps": 2}], "objects": [], "grasps": []})",
                 "tasks[0].picks_up", "missing");
  ExpectRejected(head + R"("humans": [], "tasks": [], "objects": [], "grasps": [{"tag": 1, "objct": "x"}]})",
                 "grasps[0].objct", "did you mean `object`");
  ExpectRejected(R"({"format": "irlbench-agent-state", "version": 1, "humans": [], "tasks": [], "objects": [], "grasps": []})",
                 "format", "irlbench-script-knowledge");
  ExpectRejected(head + R"("humans": [1, 1], "tasks": [], "objects": [], "grasps": []})", "humans[1]", "twice");
}

}  // namespace
}  // namespace irl::runner
