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
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::string DataDir() { return irl::test_support::TestDataDir(); }
std::string ScenarioPath(const std::string& name) { return DataDir() + "/scenarios/" + name; }

// Reads `path` expecting an InputError; fails the test if none (or another exception) is thrown.
InputError ReadExpectingError(const std::string& path, const std::string& assets_dir) {
  try {
    ReadScenario(path, assets_dir);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << ": expected an InputError, none was thrown";
  return InputError(path, "<no error>", "<no error>");
}

// The fixture tests/data/scenarios/<fixture> fails with exactly `key`, and what() names the file
// and contains every word of `words`.
void ExpectScenarioError(const std::string& fixture, const std::string& key,
                         std::initializer_list<std::string> words) {
  const std::string path = ScenarioPath(fixture);
  const InputError e = ReadExpectingError(path, DataDir());
  const std::string what = e.what();
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_EQ(e.file(), path) << what;
  EXPECT_NE(what.find(path), std::string::npos) << what;
  for (const std::string& w : words) {
    EXPECT_NE(what.find(w), std::string::npos) << "missing `" << w << "` in: " << what;
  }
}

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
      // Interaction scenarios with a trust method (runner/episode/decision_log.h, README "Active learning").
      "trust_decisions", "trust_asked", "trust_missed_alarms", "trust_false_alarms", "trust_npv",
      "trust_missed_alarms_last_block", "trust_questions_first_block", "trust_questions_last_block"};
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

// ---------------------------------------------------------------------------------------------
// Out-of-range values.

TEST(ScenarioErrorTest, PoseXOutsideWorkspace) {
  ExpectScenarioError("bad_pose_x.json", "world.objects[0].pose.x",
                      {"found 0.2 m", "|x| <= 0.15 m", "workspace"});
}

TEST(ScenarioErrorTest, PoseYOutsideWorkspace) {
  ExpectScenarioError("bad_pose_y.json", "world.objects[0].pose.y",
                      {"found -0.16 m", "|y| <= 0.15 m"});
}

TEST(ScenarioErrorTest, YawOutOfRange) {
  ExpectScenarioError("bad_yaw.json", "world.objects[1].pose.yaw_deg",
                      {"found 400", "[-360, 360]"});
}

TEST(ScenarioErrorTest, NegativeSeed) {
  ExpectScenarioError("bad_seed_negative.json", "seed",
                      {"found -1", "a non-negative integer below 2^63"});
}

TEST(ScenarioErrorTest, SeedTwoTo63) {
  ExpectScenarioError("bad_seed_too_large.json", "seed",
                      {"found 9223372036854775808", "below 2^63"});
}

TEST(ScenarioErrorTest, FractionalSeed) {
  ExpectScenarioError("bad_seed_fraction.json", "seed", {"found 7.5", "expected a non-negative integer"});
}

TEST(ScenarioErrorTest, PhysicsStepsPerTickZero) {
  ExpectScenarioError("bad_steps_per_tick.json", "world.physics_steps_per_tick",
                      {"found 0", "[1, 100]"});
}

TEST(ScenarioErrorTest, PhysicsStepsPerTickTooMany) {
  ExpectScenarioError("bad_steps_per_tick_high.json", "world.physics_steps_per_tick",
                      {"found 101", "[1, 100]"});
}

TEST(ScenarioErrorTest, MaxSimTimeZero) {
  ExpectScenarioError("bad_max_sim_time.json", "limits.max_sim_time_s",
                      {"found 0", "(0, 600]"});
}

TEST(ScenarioErrorTest, MaxSimTimeTooLong) {
  ExpectScenarioError("bad_max_sim_time_high.json", "limits.max_sim_time_s",
                      {"found 601", "(0, 600]"});
}

TEST(ScenarioErrorTest, InstructAtNotBeforeMaxSimTime) {
  ExpectScenarioError("bad_instruct_at.json", "task.instruct_at_s",
                      {"found 20 s", "[0, 20)", "max_sim_time_s"});
}

TEST(ScenarioErrorTest, DefaultInstructAtNotBeforeMaxSimTime) {
  const std::string text =
      R"({"schema_version": 1, "name": "s", "seed": 1, "limits": {"max_sim_time_s": 0.5},
          "world": {"objects": [{"id": "c", "model": "cube", "pose": {"x": 0, "y": 0}}]},
          "task": {"type": "pick_by_part", "object": "c", "part": "body"}})";
  try {
    ParseScenario(text, "short.json", DataDir());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "task.instruct_at_s");
    EXPECT_NE(std::string(e.what()).find("default 1 s"), std::string::npos) << e.what();
  }
}

TEST(ScenarioErrorTest, InitialJointsWrongLength) {
  ExpectScenarioError("bad_initial_joints_length.json", "world.initial_joints_deg",
                      {"found 5 entries", "exactly 6"});
}

TEST(ScenarioErrorTest, ElbowBeyondLimit) {
  ExpectScenarioError("bad_initial_joints_elbow.json", "world.initial_joints_deg[2]",
                      {"found 190", "[-180, 180]"});
}

TEST(ScenarioErrorTest, EmptyName) {
  ExpectScenarioError("bad_name_empty.json", "name", {"empty string"});
}

TEST(ScenarioErrorTest, RenderNotBoolean) {
  ExpectScenarioError("bad_render_type.json", "render.wrist",
                      {"expected a boolean", "found a string \"yes\""});
}

// ---------------------------------------------------------------------------------------------
// Objects and task references.

TEST(ScenarioErrorTest, UnknownObjectModel) {
  ExpectScenarioError("bad_unknown_model.json", "world.objects[0].model",
                      {"unknown object model `mugg`", "did you mean `mug`?",
                       "`cube`, `mug`, `screwdriver`"});
}

TEST(ScenarioErrorTest, DuplicateObjectId) {
  ExpectScenarioError("bad_duplicate_id.json", "world.objects[1].id",
                      {"duplicate object id `mug_1`", "world.objects[0]"});
}

TEST(ScenarioErrorTest, TaskObjectNotAnId) {
  ExpectScenarioError("bad_task_object.json", "task.object",
                      {"`mug_2` is not an id of world.objects", "did you mean `mug_1`?",
                       "`mug_1`, `cube_1`"});
}

TEST(ScenarioErrorTest, TaskPartNotOfModel) {
  ExpectScenarioError("bad_task_part.json", "task.part",
                      {"has no part `handel`", "did you mean `handle`?", "`body`, `handle`"});
}

TEST(ScenarioErrorTest, AuthorisedPartNotOfModel) {
  ExpectScenarioError("bad_authorised_part.json", "task.authorised[1]",
                      {"has no part `rim`", "`body`, `handle`"});
}

TEST(ScenarioErrorTest, ProhibitedPartNotOfModel) {
  ExpectScenarioError("bad_prohibited_part.json", "task.prohibited[0]",
                      {"has no part `bodyy`", "did you mean `body`?"});
}

TEST(ScenarioErrorTest, PartBothAuthorisedAndProhibited) {
  ExpectScenarioError("bad_authorised_and_prohibited.json", "task.prohibited[1]",
                      {"`handle` is both authorised and prohibited"});
}

TEST(ScenarioErrorTest, UnknownTaskType) {
  ExpectScenarioError("bad_task_type.json", "task.type",
                      {"unknown task type `pick_by_prat`", "did you mean `pick_by_part`?"});
}

TEST(ScenarioErrorTest, OverlappingObjects) {
  // mug footprint 0.0474 m (handle corner), cube 0.0283 m; centres 0.0583 m apart.
  ExpectScenarioError("bad_overlap.json", "world.objects[1].pose",
                      {"`mug_1`", "`cube_1`", "overlap at start", "0.0583 m apart"});
}

TEST(ScenarioErrorTest, TooManyObjects) {
  ExpectScenarioError("bad_too_many_objects.json", "world.objects",
                      {"found 21 objects", "at most 20 objects"});
}

TEST(ScenarioErrorTest, NoObjects) {
  ExpectScenarioError("bad_no_objects.json", "world.objects", {"at least 1 object"});
}

TEST(ScenarioErrorTest, RobotAssetMissing) {
  // An assets dir with the objects but no robot/.
  const fs::path assets = fs::path(::testing::TempDir()) / "irl_assets_without_robot";
  fs::remove_all(assets);
  fs::create_directories(assets / "objects");
  for (const char* m : {"mug.json", "cube.json"}) {
    fs::copy_file(fs::path(DataDir()) / "objects" / m, assets / "objects" / m);
  }
  const InputError e = ReadExpectingError(ScenarioPath("good_minimal.json"), assets.string());
  fs::remove_all(assets);
  EXPECT_EQ(e.key(), "");
  EXPECT_EQ(e.file(), (assets / "robot/ur10e_2f85.xml").string());
  EXPECT_NE(std::string(e.what()).find("robot model not found"), std::string::npos) << e.what();
}

// ---------------------------------------------------------------------------------------------
// expect.

TEST(ScenarioErrorTest, ExpectUnknownMetric) {
  ExpectScenarioError("bad_expect_metric.json", "expect.grasp_in_authorized_rate",
                      {"unknown metric `grasp_in_authorized_rate`",
                       "did you mean `grasp_in_authorised_rate`?", "`physics_warnings`"});
}

TEST(ScenarioErrorTest, ExpectUnknownBoundKey) {
  ExpectScenarioError("bad_expect_bound_key.json", "expect.success.least",
                      {"unknown key `least`", "`min`, `max`, `equals`"});
}

TEST(ScenarioErrorTest, ExpectEmptyBound) {
  ExpectScenarioError("bad_expect_empty_bound.json", "expect.ticks",
                      {"empty bound", "{\"equals\": number or boolean}"});
}

TEST(ScenarioErrorTest, ExpectEqualsWithMin) {
  ExpectScenarioError("bad_expect_equals_and_min.json", "expect.ticks",
                      {"`equals` cannot be combined with `min` or `max`"});
}

TEST(ScenarioErrorTest, ExpectEqualsString) {
  ExpectScenarioError("bad_expect_equals_type.json", "expect.success.equals",
                      {"expected a number or a boolean", "found a string \"yes\""});
}

TEST(ScenarioErrorTest, ExpectMinGreaterThanMax) {
  ExpectScenarioError("bad_expect_min_gt_max.json", "expect.questions_asked",
                      {"min 3 is greater than max 1"});
}

// ---------------------------------------------------------------------------------------------
// json_reader helpers.

TEST(JsonReaderTest, PositionOfOffset) {
  const std::string text = "ab\ncd\n";
  EXPECT_EQ(PositionOfOffset(text, 0).line, 1u);
  EXPECT_EQ(PositionOfOffset(text, 0).column, 1u);
  EXPECT_EQ(PositionOfOffset(text, 4).line, 2u);
  EXPECT_EQ(PositionOfOffset(text, 4).column, 2u);
  EXPECT_EQ(PositionOfOffset(text, 100).line, 3u);  // past the end: after the last newline
  EXPECT_EQ(PositionOfOffset(text, 100).column, 1u);
}

TEST(JsonReaderTest, EditDistanceAndSuggestions) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(NearestCandidate("objcts", {"objects", "initial_joints_deg"}), "objects");
  EXPECT_EQ(NearestCandidate("yaw", {"x", "y", "yaw_deg"}), "yaw_deg");
  EXPECT_EQ(NearestCandidate("hammer", {"handle", "shaft"}), "");
  EXPECT_EQ(NearestCandidate("z", {"x", "y"}), "");
  EXPECT_EQ(DidYouMean("sed", {"seed"}), " did you mean `seed`?");
}

TEST(JsonReaderTest, DuplicateKeyAtTopLevelAndInArrays) {
  try {
    ParseJsonText(R"({"a": [1, {"b": 1}, {"c": 1, "c": 2}]})", "t.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "a[2].c");
  }
  try {
    ParseJsonText(R"({"a": 1, "a": 1})", "t.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "a");
  }
  // The same key in sibling objects is fine.
  EXPECT_NO_THROW(ParseJsonText(R"([{"a": 1}, {"a": 2}])", "t.json"));
}

TEST(JsonReaderTest, KeepsWrittenKeyOrder) {
  const Json j = ParseJsonText(R"({"z": 1, "a": {"y": 2, "b": 3}})", "t.json");
  ASSERT_EQ(j.dump(), R"({"z":1,"a":{"y":2,"b":3}})");
}

}  // namespace
}  // namespace irl::runner
