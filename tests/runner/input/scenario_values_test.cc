// Tests of runner/input/scenario.cc, continued: out-of-range values, and objects and task
// references, each rejected with the exact key path and a message naming the file; and the
// helpers of runner/input/json_reader.h (positions, suggestions, duplicate keys, key order).
#include "runner/input/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"
#include "tests/runner/input/scenario_test_support.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;
using namespace scenario_test;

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

// world.cell: the bin cell on request, the table by default, anything else named.
TEST(ScenarioCellTest, TableByDefaultBinOnRequestOtherNamesRejected) {
  auto text = [](const std::string& cell) {
    return R"({"schema_version": 1, "name": "s", "seed": 1,
          "world": {)" + cell + R"("objects": [{"id": "c", "model": "cube", "pose": {"x": 0, "y": 0}}]},
          "task": {"type": "pick_by_part", "object": "c", "part": "body"}})";
  };
  EXPECT_EQ(ParseScenario(text(""), "s.json", DataDir()).world.cell, sim::CellKind::kTable);
  EXPECT_EQ(ParseScenario(text(R"("cell": "table", )"), "s.json", DataDir()).world.cell, sim::CellKind::kTable);
  EXPECT_EQ(ParseScenario(text(R"("cell": "bin", )"), "s.json", DataDir()).world.cell, sim::CellKind::kBin);
  try {
    ParseScenario(text(R"("cell": "tray", )"), "s.json", DataDir());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "world.cell");
    EXPECT_NE(std::string(e.what()).find("expected one of `table`, `bin`"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
  }
}

// world.heap: parts dropped and settled in the bin cell; "objects" may then be empty.
TEST(ScenarioCellTest, AHeapNeedsTheBinCellAndLibraryModels) {
  auto text = [](const std::string& cell, const std::string& parts) {
    return R"({"schema_version": 1, "name": "s", "seed": 1,
          "world": {)" + cell + R"("objects": [], "heap": {"parts": )" + parts + R"(, "seed": 7}},
          "task": {"type": "pick_by_part", "object": "cube_0", "part": "body"}})";
  };
  try {  // a pick task needs one of world.objects: the heap's parts are not among them
    ParseScenario(text(R"("cell": "bin", )", R"(["cube", "cube"])"), "s.json", DataDir());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "task.object");
  }
  try {
    ParseScenario(text("", R"(["cube"])"), "s.json", DataDir());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "world.heap");
    EXPECT_NE(std::string(e.what()).find("bin cell"), std::string::npos) << e.what();
  }
  try {
    ParseScenario(text(R"("cell": "bin", )", R"(["cubee"])"), "s.json", DataDir());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "world.heap.parts[0]");
    EXPECT_NE(std::string(e.what()).find("unknown object model `cubee`"), std::string::npos) << e.what();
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
