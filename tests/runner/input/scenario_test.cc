// Tests of runner/input/scenario.cc and runner/input/json_reader.cc: good scenarios parse to the expected
// structs; every class of bad input throws InputError with the exact key path and a message
// naming the file and what was expected. tests/data is used as a fake assets directory.
#include "runner/input/scenario.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"
#include "tests/runner/input/scenario_test_support.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using namespace scenario_test;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// ---------------------------------------------------------------------------------------------
// Good files.

TEST(ScenarioTest, GoodFileParsesEveryField) {
  const std::string path = ScenarioPath("good_pick_by_part.json");
  const Scenario s = ReadScenario(path, DataDir());
  EXPECT_EQ(s.file, path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(s.source_text, bytes);
  EXPECT_EQ(s.schema_version, 1);
  EXPECT_EQ(s.name, "pick_by_part");
  EXPECT_EQ(s.description, "pick the screwdriver by its handle");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.world.seed, 7u);
  EXPECT_EQ(s.world.robot_mjcf_path, (fs::path(DataDir()) / "robot/ur10e_2f85.xml").string());

  ASSERT_EQ(s.world.objects.size(), 3u);
  const sim::ObjectInstance& sd = s.world.objects[0];
  EXPECT_EQ(sd.id, "screwdriver_1");
  EXPECT_EQ(sd.model.model, "screwdriver");
  ASSERT_EQ(sd.model.parts.size(), 3u);
  EXPECT_EQ(sd.model.parts[1].name, "shaft");
  EXPECT_DOUBLE_EQ(sd.x, -0.06);
  EXPECT_DOUBLE_EQ(sd.y, 0.0);
  EXPECT_DOUBLE_EQ(sd.yaw_deg, 30.0);
  EXPECT_EQ(s.world.objects[1].id, "mug_1");
  EXPECT_DOUBLE_EQ(s.world.objects[1].yaw_deg, 0.0);  // default
  EXPECT_DOUBLE_EQ(s.world.objects[2].yaw_deg, -45.0);

  const double expected_deg[6] = {0, -90, 90, -90, -90, 180};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(s.world.initial_joints[i], expected_deg[i] * kDegToRad, 1e-12) << i;
  }
  EXPECT_EQ(s.world.physics_steps_per_tick, 5);
  EXPECT_FALSE(s.world.render.wrist);
  EXPECT_TRUE(s.world.render.scene);

  EXPECT_EQ(s.task.object_id, "screwdriver_1");
  EXPECT_EQ(s.task.part, "handle");
  EXPECT_EQ(s.task.authorised, (std::vector<std::string>{"handle"}));
  EXPECT_EQ(s.task.prohibited, (std::vector<std::string>{"shaft"}));
  EXPECT_DOUBLE_EQ(s.task.instruct_at_s, 2.5);
  EXPECT_DOUBLE_EQ(s.max_sim_time_s, 45.0);

  // Written order is kept.
  ASSERT_EQ(s.expect.size(), 5u);
  EXPECT_EQ(s.expect[0].metric, "success");
  EXPECT_EQ(s.expect[0].min, 1.0);
  EXPECT_EQ(s.expect[0].max, 1.0);
  EXPECT_EQ(s.expect[1].metric, "grasp_in_authorised_rate");
  EXPECT_EQ(s.expect[1].min, 1.0);
  EXPECT_FALSE(s.expect[1].max.has_value());
  EXPECT_EQ(s.expect[2].metric, "physics_warnings");
  EXPECT_FALSE(s.expect[2].min.has_value());
  EXPECT_EQ(s.expect[2].max, 0.0);
  EXPECT_EQ(s.expect[3].metric, "sim_time_s");
  EXPECT_EQ(s.expect[3].min, 1.0);
  EXPECT_EQ(s.expect[3].max, 40.0);
  EXPECT_EQ(s.expect[4].metric, "questions_asked");
  EXPECT_EQ(s.expect[4].min, 2.0);
  EXPECT_EQ(s.expect[4].max, 2.0);
}

TEST(ScenarioTest, MinimalFileGetsDefaults) {
  const Scenario s = ReadScenario(ScenarioPath("good_minimal.json"), DataDir());
  const sim::WorldSpec defaults;
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.world.initial_joints, defaults.initial_joints);
  EXPECT_EQ(s.world.physics_steps_per_tick, 10);
  EXPECT_TRUE(s.world.render.wrist);
  EXPECT_TRUE(s.world.render.scene);
  EXPECT_DOUBLE_EQ(s.max_sim_time_s, 30.0);
  EXPECT_DOUBLE_EQ(s.task.instruct_at_s, 1.0);
  EXPECT_EQ(s.task.authorised, (std::vector<std::string>{"handle"}));  // default [part]
  EXPECT_EQ(s.task.prohibited, (std::vector<std::string>{"body"}));    // every other part
  EXPECT_TRUE(s.expect.empty());
}

TEST(ScenarioTest, ParseScenarioFromMemoryMatchesFile) {
  const std::string path = ScenarioPath("good_pick_by_part.json");
  const Scenario from_file = ReadScenario(path, DataDir());
  const Scenario from_text = ParseScenario(from_file.source_text, "memory.json", DataDir());
  EXPECT_EQ(from_text.file, "memory.json");
  EXPECT_EQ(from_text.name, from_file.name);
  EXPECT_EQ(from_text.world.objects.size(), from_file.world.objects.size());
  EXPECT_EQ(from_text.expect.size(), from_file.expect.size());
}

TEST(ScenarioTest, LargestSeedBelowTwoTo63IsAccepted) {
  const std::string text =
      R"({"schema_version": 1, "name": "s", "seed": 9223372036854775807,
          "world": {"objects": [{"id": "c", "model": "cube", "pose": {"x": 0.15, "y": -0.15}}]},
          "task": {"type": "pick_by_part", "object": "c", "part": "body", "prohibited": []}})";
  const Scenario s = ParseScenario(text, "seed.json", DataDir());
  EXPECT_EQ(s.seed, 9223372036854775807ull);
  EXPECT_TRUE(s.task.prohibited.empty());
}

TEST(ScenarioTest, ExpectMetricNamesAreTheDocumentedOnes) {
  const std::vector<std::string> expected{
      "success", "questions_asked", "questions_oracle_min", "grasp_attempts",
      "grasp_in_authorised_rate", "prohibited_contact_rate", "handover_max_error_m",
      "physics_warnings", "sim_time_s", "ticks",
      // Interaction scenarios' scripted mistakes (runner/episode/repair_grading.h, docs/dialogue.md).
      "mistakes_injected", "mistakes_repaired", "wrong_knowledge_at_end", "stop_halt_max_s",
      // Interaction scenarios with a trust method (runner/episode/decision_log.h, README "Active learning").
      "trust_decisions", "trust_asked", "trust_missed_alarms", "trust_false_alarms", "trust_npv",
      "trust_missed_alarms_last_block", "trust_questions_first_block", "trust_questions_last_block",
      // Interaction scenarios: grasp lessons (docs/dialogue.md, preference reuse).
      "trainings", "trainings_saved"};
  EXPECT_EQ(ExpectMetricNames(), expected);
}

// ---------------------------------------------------------------------------------------------
// File-level errors.

TEST(ScenarioErrorTest, MissingFile) {
  ExpectScenarioError("no_such_file.json", "", {"no such file"});
}

TEST(ScenarioErrorTest, Directory) {
  const std::string path = DataDir() + "/scenarios";
  const InputError e = ReadExpectingError(path, DataDir());
  EXPECT_EQ(e.key(), "");
  EXPECT_EQ(e.file(), path);
  EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
}

TEST(ScenarioErrorTest, Unreadable) {
  if (geteuid() == 0) GTEST_SKIP() << "root can read a mode-000 file";
  const std::string path = ::testing::TempDir() + "/irl_unreadable_scenario.json";
  { std::ofstream(path) << "{}"; }
  fs::permissions(path, fs::perms::none);
  const InputError e = ReadExpectingError(path, DataDir());
  fs::permissions(path, fs::perms::owner_all);
  fs::remove(path);
  EXPECT_EQ(e.key(), "");
  EXPECT_NE(std::string(e.what()).find("cannot be opened"), std::string::npos) << e.what();
}

TEST(ScenarioErrorTest, EmptyFile) {
  ExpectScenarioError("bad_empty.json", "", {"empty", "expected a JSON object"});
}

TEST(ScenarioErrorTest, WhitespaceOnlyIsEmpty) {
  try {
    ParseScenario("  \n\t\n", "blank.json", DataDir());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "");
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
}

TEST(ScenarioErrorTest, NotJsonGivesLineAndColumn) {
  // Line 3 is `  "name" "x",`: the string "x" (ending at column 12) stands where ':' belongs.
  ExpectScenarioError("bad_syntax.json", "line 3, column 12", {"not valid JSON", "':'"});
}

TEST(ScenarioErrorTest, TruncatedFile) {
  // The file stops after line 8 `        "id": "mug_1",` and its newline: the end is line 9.
  ExpectScenarioError("bad_truncated.json", "line 9, column 1",
                      {"truncated JSON", "unexpected end of input"});
}

TEST(ScenarioErrorTest, NumberTooLargeForDouble) {
  // Line 3: `  "world": {"objects": [{"id": "mug_1", "model": "mug", "pose": {"x": 1e400, ...`
  ExpectScenarioError("bad_number_overflow.json", "line 3, column 71", {"1e400", "too large"});
}

TEST(ScenarioErrorTest, WrongRootType) {
  ExpectScenarioError("bad_root_array.json", "",
                      {"the top level is an array", "expected a JSON object"});
}

TEST(ScenarioErrorTest, MissingRequiredKey) {
  ExpectScenarioError("bad_missing_seed.json", "seed",
                      {"missing required key `seed`", "at the top level"});
}

TEST(ScenarioErrorTest, MissingRequiredNestedKey) {
  ExpectScenarioError("bad_missing_model.json", "world.objects[0].model",
                      {"missing required key `model`", "in `world.objects[0]`"});
}

TEST(ScenarioErrorTest, MissingTask) {
  ExpectScenarioError("bad_missing_task.json", "task", {"missing required key `task`"});
}

TEST(ScenarioErrorTest, UnknownKeyWithSuggestion) {
  ExpectScenarioError("bad_unknown_key.json", "lmits",
                      {"unknown key `lmits` at the top level", "did you mean `limits`?", "`expect`"});
}

TEST(ScenarioErrorTest, UnknownNestedKeyWithSuggestion) {
  ExpectScenarioError("bad_unknown_key_nested.json", "world.objects[0].pose.yaw",
                      {"unknown key `yaw`", "did you mean `yaw_deg`?"});
}

TEST(ScenarioErrorTest, UnknownKeyFarFromAnyHasNoSuggestion) {
  const std::string text = R"({"schema_version": 1, "zzzzzzzz": 1})";
  try {
    ParseScenario(text, "far.json", DataDir());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "zzzzzzzz");
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("valid keys:"), std::string::npos) << e.what();
  }
}

TEST(ScenarioErrorTest, DuplicatedKey) {
  ExpectScenarioError("bad_duplicate_key.json", "world.objects[0].pose.x",
                      {"`x` is written twice"});
}

TEST(ScenarioErrorTest, WrongType) {
  ExpectScenarioError("bad_wrong_type.json", "seed",
                      {"expected an integer", "found a string \"7\""});
}

TEST(ScenarioErrorTest, WrongTypeForObject) {
  ExpectScenarioError("bad_wrong_type_object.json", "world",
                      {"expected an object", "found an array"});
}

TEST(ScenarioErrorTest, UnsupportedSchemaVersion) {
  ExpectScenarioError("bad_schema_version.json", "schema_version",
                      {"unsupported schema_version 3; this irlbench reads 1"});
}

}  // namespace
}  // namespace irl::runner
