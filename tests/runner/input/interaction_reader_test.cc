// Tests of runner/input/interaction_reader.cc (task.type "interaction": the keys agent, operators and
// script): a good file parses to the expected spec; each bad fixture in
// tests/data/scenarios/bad_interaction_*.json throws InputError naming the file and the key
// path, through the library and through `irlbench validate` / `run` (exit 2, nothing written).
#include "runner/input/interaction_reader.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <vector>
#include <string>

#include "runner/input/input_error.h"
#include "runner/input/scenario.h"
#include "tests/runner/irlbench_process.h"
#include "tests/support/build_paths.h"

namespace irl::runner {
namespace {
namespace fs = std::filesystem;
using test_support::CmdResult;
using test_support::Irlbench;

const std::string kData = irl::test_support::TestDataDir();

// The fixtures' base: two operators (Alice known), a lesson, a return, a concurrent "why".
const char* kGood = R"JSON({
  "schema_version": 1,
  "name": "good_interaction",
  "seed": 3,
  "world": {
    "objects": [
      {
        "id": "screwdriver_1",
        "model": "screwdriver",
        "word": "screwdriver",
        "pose": {
          "x": 0.08,
          "y": -0.085
        }
      },
      {
        "id": "mug_1",
        "model": "mug",
        "word": "cup",
        "pose": {
          "x": -0.08,
          "y": 0.085
        }
      }
    ]
  },
  "render": {
    "wrist": false,
    "scene": false
  },
  "task": {
    "type": "interaction"
  },
  "agent": {
    "known_humans": [
      {
        "tag": 1,
        "name": "Alice",
        "dominant_hand": "right"
      }
    ]
  },
  "operators": [
    {
      "id": "h1",
      "tag": 1,
      "name": "Alice",
      "dominant_hand": "right",
      "preferences": {
        "screwdriver": {
          "authorised": [
            "handle"
          ],
          "prohibited": [
            "shaft"
          ]
        }
      },
      "teaching": {
        "give": {
          "goal": "the goal is {object} in hand",
          "steps": [
            "pickup {object}",
            "putin hand"
          ]
        }
      },
      "speech": {
        "substitution_prob": 0.1,
        "drop_prob": 0.1,
        "confidence": [
          0.85,
          0.98
        ]
      }
    },
    {
      "id": "h2",
      "tag": 2,
      "name": "Bob",
      "dominant_hand": "left",
      "preferences": {
        "mug": {
          "authorised": [
            "handle"
          ]
        }
      }
    }
  ],
  "script": [
    {
      "operator": "h1",
      "arrive": true
    },
    {
      "operator": "h1",
      "say": "give screwdriver"
    },
    {
      "operator": "h1",
      "return": "screwdriver"
    },
    {
      "operator": "h1",
      "say": "why",
      "concurrent": true
    },
    {
      "operator": "h2",
      "arrive": true
    }
  ],
  "limits": {
    "max_sim_time_s": 60
  }
})JSON";

TEST(InteractionReader, GoodFileParsesEveryKey) {
  const Scenario s = ParseScenario(kGood, "good_interaction.json", kData);
  ASSERT_TRUE(s.interaction.has_value());
  const operators::InteractionSpec& spec = *s.interaction;
  ASSERT_EQ(spec.known_humans.size(), 1u);
  EXPECT_EQ(spec.known_humans[0].tag_id, 1);
  EXPECT_EQ(spec.known_humans[0].dominant_hand, "right");
  ASSERT_EQ(spec.operators.size(), 2u);
  const operators::OperatorSpec& h1 = spec.operators[0];
  EXPECT_EQ(h1.id, "h1");
  EXPECT_EQ(h1.name, "Alice");
  EXPECT_EQ(h1.preferences.at("screwdriver").authorised, std::vector<std::string>{"handle"});
  EXPECT_EQ(h1.preferences.at("screwdriver").prohibited, std::vector<std::string>{"shaft"});
  EXPECT_EQ(h1.teaching.at("give").steps, (std::vector<std::string>{"pickup {object}", "putin hand"}));
  EXPECT_DOUBLE_EQ(h1.speech.substitution_prob, 0.1);
  EXPECT_DOUBLE_EQ(h1.speech.confidence_min, 0.85);
  EXPECT_DOUBLE_EQ(h1.speech.confidence_max, 0.98);
  EXPECT_TRUE(spec.operators[1].preferences.at("mug").prohibited.empty());
  EXPECT_EQ(spec.operators[1].dominant_hand, "left");
  ASSERT_EQ(spec.script.size(), 5u);
  EXPECT_EQ(spec.script[0].kind, operators::ScriptStep::Kind::kArrive);
  EXPECT_EQ(spec.script[1].text, "give screwdriver");
  EXPECT_EQ(spec.script[2].kind, operators::ScriptStep::Kind::kReturn);
  EXPECT_EQ(spec.script[2].text, "screwdriver");
  EXPECT_TRUE(spec.script[3].concurrent);
  EXPECT_DOUBLE_EQ(spec.script[3].delay_s, 1.0);
  EXPECT_EQ(spec.object_words.at("mug_1"), "cup");
  // The operators' tags are put into the world.
  ASSERT_EQ(s.world.tags.size(), 2u);
}

// What a say step means is data, never the robot's parser: a question, a request stated with
// "request", or a request in the canonical words "<task word> <object word>...".
TEST(InteractionReader, ASayStepsMeaningIsData) {
  const Scenario s = ParseScenario(kGood, "good_interaction.json", kData);
  const std::vector<operators::ScriptStep>& script = s.interaction->script;
  EXPECT_FALSE(script[1].asks_explanation);
  EXPECT_EQ(script[1].task, "give");
  EXPECT_EQ(script[1].objects, std::vector<std::string>{"screwdriver"});
  EXPECT_TRUE(script[3].asks_explanation);
  EXPECT_TRUE(script[3].task.empty());

  Json j = ParseJsonText(kGood, "good_interaction.json");
  j["script"][1]["say"] = "could you hand me the screw driver";  // a paraphrase the agent must understand
  j["script"][1]["request"] = {{"task", "give"}, {"objects", {"screwdriver"}}};
  j["script"][3]["say"] = "what are you doing";
  const Scenario e = ParseScenario(j.dump(), "explicit.json", kData);
  EXPECT_EQ(e.interaction->script[1].text, "could you hand me the screw driver");
  EXPECT_EQ(e.interaction->script[1].task, "give");
  EXPECT_EQ(e.interaction->script[1].objects, std::vector<std::string>{"screwdriver"});
  EXPECT_TRUE(e.interaction->script[3].asks_explanation);
  // A prior skill without objects, stated.
  j["script"][1]["say"] = "put it in my hand";
  j["script"][1]["request"] = {{"task", "putin"}};
  const Scenario p = ParseScenario(j.dump(), "explicit.json", kData);
  EXPECT_EQ(p.interaction->script[1].task, "putin");
  EXPECT_TRUE(p.interaction->script[1].objects.empty());
}

// A scripted pointing mistake (ScriptStep::points_at): only on a request, at another object of
// the scene than the request's.
TEST(InteractionReader, APointingMistakeIsAnObjectWordOfTheSceneOnARequest) {
  Json j = ParseJsonText(kGood, "good_interaction.json");
  j["script"][1]["points_at"] = "cup";
  EXPECT_EQ(ParseScenario(j.dump(), "mistake.json", kData).interaction->script[1].points_at, "cup");
  const auto fails_at = [&](const Json& bad, const std::string& key, const std::string& word) {
    try {
      ParseScenario(bad.dump(), "mistake.json", kData);
      ADD_FAILURE() << bad["script"].dump() << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  j["script"][1]["points_at"] = "wrench";
  fails_at(j, "script[1].points_at", "no object is called `wrench`");
  j["script"][1]["points_at"] = "screwdriver";
  fails_at(j, "script[1].points_at", "no mistake");
  Json why = ParseJsonText(kGood, "good_interaction.json");
  why["script"][3]["points_at"] = "cup";
  fails_at(why, "script[3].points_at", "request");
}

TEST(InteractionReader, TheThesisScenariosParse) {
  for (const char* name : {"thesis/give_h1_h2.json", "thesis/give_h1_h2_shuffled.json", "thesis/give_three_operators.json",
                           "dialogue/contradiction.json"}) {
    const std::string path = std::string(irl::test_support::SourceDir()) + "/scenarios/" + name;
    EXPECT_NO_THROW(ReadScenario(path, std::string(irl::test_support::SourceDir()) + "/assets")) << path;
  }
}

struct BadCase {
  const char* file;
  const char* key;
  std::vector<std::string> words;
};

class BadInteraction : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInteraction, LibraryNamesTheKeyPath) {
  const BadCase& c = GetParam();
  const std::string path = kData + "/scenarios/" + c.file;
  try {
    ReadScenario(path, kData);
    ADD_FAILURE() << path << ": accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), c.key) << what;
    for (const std::string& w : c.words) EXPECT_NE(what.find(w), std::string::npos) << "missing `" << w << "` in: " << what;
  }
}

TEST(InteractionReader, ActiveLearningScenarioReadsTrustStockAndTheNewSteps) {
  const Scenario sc = ReadScenario(std::string(irl::test_support::SourceDir()) + "/scenarios/active_learning/active_learning_short.json",
                                   std::string(irl::test_support::SourceDir()) + "/assets");
  EXPECT_EQ(sc.agent_trust.method, irl::agent::learning::TrustMethod::kTrustNet);
  ASSERT_EQ(sc.agent_trust.schedule.size(), 2u);
  EXPECT_EQ(sc.agent_trust.schedule[1].from_decision, 3);
  EXPECT_DOUBLE_EQ(sc.agent_trust.schedule[1].threshold, 0.3);
  EXPECT_EQ(sc.trust_report.block, 3);
  EXPECT_TRUE(sc.trust_report.counterfactual);
  const operators::InteractionSpec& spec = *sc.interaction;
  EXPECT_EQ(spec.stock, std::vector<std::string>{"screwdriver_1"});
  int places = 0, sensors = 0, labelled = 0;
  for (const operators::ScriptStep& st : spec.script) {
    if (st.kind == operators::ScriptStep::Kind::kPlace) {
      ++places;
      ASSERT_TRUE(st.pose.has_value());
      EXPECT_LE(std::abs(st.pose->x), 0.15);
    }
    if (st.kind == operators::ScriptStep::Kind::kSensor) ++sensors;
    if (!st.label.empty()) ++labelled;
  }
  EXPECT_EQ(places, 7);   // six wrench poses and the screwdriver beside one of them
  EXPECT_EQ(sensors, 2);  // depth noise on, then off
  EXPECT_EQ(labelled, 7); // every request names its case
}

TEST(InteractionReader, DevelopmentScenarioStowsObjectsBetweenTheLastRequests) {
  const Scenario sc = ReadScenario(std::string(irl::test_support::SourceDir()) + "/scenarios/active_learning/dev_active_learning.json",
                                   std::string(irl::test_support::SourceDir()) + "/assets");
  int stows = 0;
  for (const operators::ScriptStep& st : sc.interaction->script) {
    if (st.kind != operators::ScriptStep::Kind::kStow) continue;
    ++stows;
    EXPECT_FALSE(st.object_id.empty());
    EXPECT_FALSE(st.pose.has_value());
  }
  EXPECT_EQ(stows, 7 * 6);  // every object before the first reset request and after each of the six
}

TEST_P(BadInteraction, BinaryExitsTwoNamingFileAndKeyAndWritesNothing) {
  const BadCase& c = GetParam();
  const std::string path = kData + "/scenarios/" + c.file;
  const fs::path out = fs::temp_directory_path() / ("irlbench_interaction_reader_" + std::to_string(getpid()) + "_" + c.file);
  fs::remove_all(out);
  for (const std::string verb : {"validate", "run"}) {
    const CmdResult r = Irlbench("--assets " + kData + " " + verb + " " + path + (verb == "run" ? " --out " + out.string() : ""));
    EXPECT_EQ(r.exit_code, 2) << verb << ": " << r.output;
    EXPECT_NE(r.output.find(path + ": " + c.key + ": "), std::string::npos) << verb << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    ErrorClasses, BadInteraction,
    ::testing::Values(
        BadCase{"bad_interaction_unknown_operator.json", "script[1].operator", {"unknown operator `h3`", "`h1`"}},
        BadCase{"bad_interaction_two_kinds.json", "script[1]", {"exactly one of"}},
        BadCase{"bad_interaction_duplicate_tag.json", "operators[1].tag", {"tag 1 is used by two operators"}},
        BadCase{"bad_interaction_bad_hand.json", "operators[1].dominant_hand", {"`both`", "\"left\" or \"right\""}},
        BadCase{"bad_interaction_unknown_part.json", "operators[0].preferences.screwdriver.authorised[0]",
                {"no part `blade`", "`handle`, `shaft`, `tip`"}},
        BadCase{"bad_interaction_authorised_prohibited.json", "operators[0].preferences.screwdriver.prohibited",
                {"`handle` is both authorised and prohibited"}},
        BadCase{"bad_interaction_preference_model.json", "operators[1].preferences.cube",
                {"no object of model `cube`", "`screwdriver`, `mug`"}},
        BadCase{"bad_interaction_concurrent_first.json", "script[0].concurrent", {"concurrent"}},
        BadCase{"bad_interaction_return_unknown_word.json", "script[2].return", {"no object is called `wrench`", "`cup`"}},
        BadCase{"bad_interaction_operators_in_pick_by_part.json", "operators", {"task.type is `interaction`"}},
        BadCase{"bad_interaction_speech_noise_sum.json", "operators[0].speech", {"at most 1"}},
        // The agent's act-or-ask configuration, the active-learning script steps.
        BadCase{"bad_interaction_trust_method.json", "agent.trust.method", {"`trustnett`", "did you mean `trustnet`"}},
        BadCase{"bad_interaction_trust_schedule_order.json", "agent.trust.schedule[1].from_decision",
                {"more than the previous step's 0"}},
        BadCase{"bad_interaction_trust_schedule_start.json", "agent.trust.schedule[0].from_decision", {"start at decision 0"}},
        BadCase{"bad_interaction_trust_threshold_range.json", "agent.trust.schedule[0].threshold", {"1.5", "[0, 1]"}},
        BadCase{"bad_interaction_place_unknown_id.json", "script[2].place", {"no object has id `wrench_9`", "`mug_1`"}},
        BadCase{"bad_interaction_place_without_pose.json", "script[2]", {"needs a `pose`"}},
        BadCase{"bad_interaction_pose_on_say.json", "script[1].pose", {"only a `return` or `place` step"}},
        BadCase{"bad_interaction_case_on_arrive.json", "script[0].case", {"only a `say` step"}},
        BadCase{"bad_interaction_sensor_noise_range.json", "script[2].sensor.sigma_m", {"0.5", "[0, 0.05]"}},
        BadCase{"bad_interaction_trust_report_block.json", "trust_report.block", {"[1, 1000]"}},
        BadCase{"bad_interaction_stock_in_pick_by_part.json", "world.objects[1].stock", {"only an interaction scenario"}},
        BadCase{"bad_interaction_say_not_canonical.json", "script[1].say",
                {"`please give me the screwdriver`", "`give`", "`cup`", "\"request\""}},
        BadCase{"bad_interaction_request_unknown_key.json", "script[1].request.object", {"did you mean `objects`"}},
        BadCase{"bad_interaction_request_wrong_type.json", "script[1].request.objects", {"array"}},
        BadCase{"bad_interaction_request_unknown_task.json", "script[1].request.task",
                {"no task is called `gve`", "did you mean `give`"}},
        BadCase{"bad_interaction_request_unknown_object.json", "script[1].request.objects[0]",
                {"no object is called `wrench`", "`screwdriver`"}},
        BadCase{"bad_interaction_request_on_why.json", "script[3].request", {"asks for an explanation"}},
        BadCase{"bad_interaction_request_on_arrive.json", "script[0].request", {"only a `say` step"}},
        BadCase{"bad_interaction_teaching_step_task.json", "operators[0].teaching.give.steps[0]",
                {"no task is called `pick`", "did you mean `pickup`"}}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      n = n.substr(std::string("bad_interaction_").size());
      return n.substr(0, n.find('.'));
    });

}  // namespace
}  // namespace irl::runner
