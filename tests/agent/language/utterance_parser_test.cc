// The utterance parser (agent/language/utterance_parser.h) on the prior vocabulary
// (assets/agent/vocabulary.json) and on it plus the words give_h1_h2 teaches.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "agent/language/utterance_parser.h"
#include "sim/io/json_path.h"
#include "tests/agent/language/test_lexicon.h"

namespace irl::agent::language {
namespace {

class Parser : public ::testing::Test {
 protected:
  UtteranceParser parser_{TaughtLexicon()};
};

struct CommandCase {
  const char* text;
  const char* verb;
  const char* object;    // "" if none
  const char* location;  // "" if none
};

class ThesisCommands : public Parser, public ::testing::WithParamInterface<CommandCase> {};

TEST_P(ThesisCommands, MapToTheSameSymbols) {
  const CommandCase c = GetParam();
  const ParsedUtterance p = parser_.Parse(c.text);
  ASSERT_EQ(p.intent, Intent::kCommand) << c.text << ": " << p.repeat_reason;
  EXPECT_EQ(p.verb, c.verb) << c.text;
  if (*c.object) {
    ASSERT_EQ(p.objects.size(), 1u) << c.text;
    EXPECT_EQ(p.objects[0], c.object) << c.text;
  } else {
    EXPECT_TRUE(p.objects.empty()) << c.text;
  }
  EXPECT_EQ(p.location, c.location) << c.text;
}

INSTANTIATE_TEST_SUITE_P(
    UtterancesAndParaphrases, ThesisCommands,
    ::testing::Values(CommandCase{"give screwdriver", "give", "screwdriver", ""},
                      CommandCase{"Give me the screwdriver, please.", "give", "screwdriver", ""},
                      CommandCase{"can you give me the screwdriver", "give", "screwdriver", ""},
                      CommandCase{"give wrench", "give", "wrench", ""},
                      CommandCase{"pickup screwdriver", "pickup", "screwdriver", ""},
                      CommandCase{"pick up the screwdriver", "pickup", "screwdriver", ""},
                      CommandCase{"grab the wrench", "pickup", "wrench", ""},
                      CommandCase{"putin hand", "putin", "", "hand"},
                      CommandCase{"put it in my hand", "putin", "", "hand"},
                      CommandCase{"place it in my hand", "putin", "", "hand"},
                      CommandCase{"clear the bin", "binpick", "", "bin"},
                      CommandCase{"please empty the tray", "binpick", "", "bin"}));

TEST(PriorVocabulary, HoldsNoWorkshopTaskOrObjectWord) {
  const Lexicon l = PriorLexicon();
  for (const char* w : {"give", "hand me", "bring", "fetch", "deliver", "screwdriver", "wrench", "pliers", "bulb",
                        "cup", "screw"}) {
    EXPECT_FALSE(l.Find(w).has_value()) << w;
  }
  // The prior skills of table 6.2, the bin skill of thesis 4.2 (docs/bin_picking.md) and the
  // command obeyed at any time (agent/cognition/repair.cc).
  EXPECT_EQ(l.Lemmas(PartOfSpeech::kVerb), (std::vector<std::string>{"binpick", "pickup", "putin", "stop"}));
  EXPECT_EQ(l.Find("hand")->pos, PartOfSpeech::kNoun);
  EXPECT_EQ(l.Find("task")->pos, PartOfSpeech::kKind);
  EXPECT_EQ(l.Find("object")->lemma, "object");
  EXPECT_EQ(l.Find("the")->lemma, "the");  // a function word is its own lemma
  const UtteranceParser prior(l);
  const ParsedUtterance p = prior.Parse("give screwdriver");
  EXPECT_EQ(p.intent, Intent::kRepeat);
  EXPECT_EQ(p.unknown_words, (std::vector<std::string>{"give", "screwdriver"}));
}

TEST(PriorVocabulary, MalformedFilesNameTheKey) {
  const auto error_path = [](const nlohmann::json& doc) -> std::string {
    try {
      Lexicon::FromJson(doc, "v.json");
    } catch (const io::JsonInputError& e) {
      EXPECT_EQ(e.file(), "v.json");
      return e.path();
    }
    return "no error";
  };
  const nlohmann::json ok = {{"format", "irlbench-vocabulary"}, {"version", 1},
                             {"entries", {{{"pos", "verb"}, {"lemma", "pickup"}, {"words", {"pickup"}}}}}};
  EXPECT_EQ(Lexicon::FromJson(ok).Find("pickup")->lemma, "pickup");
  nlohmann::json bad = ok;
  bad["entries"][0]["pos"] = "adverb";
  EXPECT_EQ(error_path(bad), "entries[0].pos");
  bad = ok;
  bad["entries"][0]["words"] = {"pickup", "Pick Up"};
  EXPECT_EQ(error_path(bad), "entries[0].words[1]");
  bad = ok;
  bad["entries"][0]["colour"] = 1;
  EXPECT_EQ(error_path(bad), "entries[0].colour");
  bad = ok;
  bad["version"] = 2;
  EXPECT_EQ(error_path(bad), "version");
  bad = ok;
  bad["entries"].push_back(ok["entries"][0]);
  EXPECT_EQ(error_path(bad), "entries[1].words[0]");  // listed twice
  EXPECT_THROW(Lexicon::Load("/nonexistent/vocabulary.json"), io::JsonInputError);
}

TEST(OpenParse, KeepsNewWordsWhereTheyStand) {
  const UtteranceParser prior(PriorLexicon());
  // No known task word: every new word is a word whose kind the agent must ask.
  const ParsedUtterance both = prior.ParseOpen("deliver screwdriver");
  EXPECT_EQ(both.intent, Intent::kInformation);
  EXPECT_EQ(both.unknown_words, (std::vector<std::string>{"deliver", "screwdriver"}));
  EXPECT_TRUE(both.verb.empty());
  // After a known task word, a new word is its object.
  const UtteranceParser taught(TaughtLexicon());
  const ParsedUtterance obj = taught.ParseOpen("give the driver");
  EXPECT_EQ(obj.intent, Intent::kCommand);
  EXPECT_EQ(obj.verb, "give");
  EXPECT_EQ(obj.objects, (std::vector<std::string>{"driver"}));
  // The answers that teach a word.
  const ParsedUtterance task = prior.ParseOpen("a task, the goal is screwdriver in hand");
  EXPECT_EQ(task.intent, Intent::kGoalStatement);
  EXPECT_EQ(task.kind, "task");
  EXPECT_EQ(task.objects, (std::vector<std::string>{"screwdriver"}));
  EXPECT_EQ(task.location, "hand");
  const ParsedUtterance object = prior.ParseOpen("an object, this is the driver");
  EXPECT_EQ(object.intent, Intent::kInformation);
  EXPECT_EQ(object.kind, "object");
  EXPECT_EQ(object.objects, (std::vector<std::string>{"driver"}));
  // Low confidence still asks to repeat.
  EXPECT_EQ(prior.ParseOpen("deliver screwdriver", 0.3).intent, Intent::kRepeat);
}

TEST(OpenParse, TheGoalObjectIsTheWordBeforeTheRelation) {
  const UtteranceParser prior(PriorLexicon());
  // "is" misheard as "gift": two new words stand before the relation; the goal's object is the
  // one next to it, not the misheard word.
  const ParsedUtterance misheard = prior.ParseOpen("a task, the goal gift screwdriver in hand");
  ASSERT_EQ(misheard.intent, Intent::kGoalStatement);
  EXPECT_EQ(misheard.objects, (std::vector<std::string>{"gift", "screwdriver"}));
  EXPECT_EQ(misheard.goal_object, "screwdriver");
  EXPECT_EQ(prior.ParseOpen("the goal is screwdriver in hand").goal_object, "screwdriver");
  EXPECT_EQ(prior.ParseOpen("give screwdriver").goal_object, "");  // no relation, no goal object
}

TEST_F(Parser, GoalStatement) {
  for (const char* text : {"the goal is screwdriver in hand", "The goal is the screwdriver in my hand.",
                           "goal: screwdriver in hand"}) {
    const ParsedUtterance p = parser_.Parse(text);
    ASSERT_EQ(p.intent, Intent::kGoalStatement) << text << ": " << p.repeat_reason;
    ASSERT_EQ(p.objects.size(), 1u);
    EXPECT_EQ(p.objects[0], "screwdriver");
    EXPECT_EQ(p.goal_object, "screwdriver");
    EXPECT_EQ(p.relation, "in");
    EXPECT_EQ(p.location, "hand");
  }
  EXPECT_EQ(parser_.Parse("the goal is screwdriver").intent, Intent::kRepeat);
}

TEST_F(Parser, UnknownWordAsksToRepeat) {
  const ParsedUtterance p = parser_.Parse("give scrwdriver");
  EXPECT_EQ(p.intent, Intent::kRepeat);
  ASSERT_EQ(p.unknown_words.size(), 1u);
  EXPECT_EQ(p.unknown_words[0], "scrwdriver");
  EXPECT_NE(p.repeat_reason.find("'scrwdriver'"), std::string::npos);
}

TEST_F(Parser, LowConfidenceAsksToRepeat) {
  io::Speech s;
  s.text = "give screwdriver";
  s.confidence = 0.3;
  const ParsedUtterance p = parser_.Parse(s);
  EXPECT_EQ(p.intent, Intent::kRepeat);
  EXPECT_NE(p.repeat_reason.find("confidence"), std::string::npos);
  s.confidence = 0.9;
  EXPECT_EQ(parser_.Parse(s).intent, Intent::kCommand);
}

TEST_F(Parser, AnswersQuestionsAndInformation) {
  EXPECT_EQ(parser_.Parse("yes").intent, Intent::kYes);
  EXPECT_EQ(parser_.Parse("yeah, sure").intent, Intent::kYes);
  EXPECT_EQ(parser_.Parse("no").intent, Intent::kNo);
  EXPECT_EQ(parser_.Parse("why?").intent, Intent::kWhy);
  EXPECT_EQ(parser_.Parse("what are you doing").intent, Intent::kWhat);
  EXPECT_EQ(parser_.Parse("how").intent, Intent::kHow);
  const ParsedUtterance side = parser_.Parse("right");
  EXPECT_EQ(side.intent, Intent::kInformation);
  EXPECT_EQ(side.side, "right");
  const ParsedUtterance by = parser_.Parse("pick up the wrench by the head");
  EXPECT_EQ(by.intent, Intent::kCommand);
  EXPECT_EQ(by.part, "head");
  EXPECT_EQ(parser_.Parse("").intent, Intent::kRepeat);
  EXPECT_EQ(parser_.Parse("the").intent, Intent::kRepeat);
}

}  // namespace
}  // namespace irl::agent::language
