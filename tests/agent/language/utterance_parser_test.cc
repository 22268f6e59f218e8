#include <gtest/gtest.h>

#include "agent/language/utterance_parser.h"

namespace irl::agent::language {
namespace {

class Parser : public ::testing::Test {
 protected:
  UtteranceParser parser_{Lexicon::Workshop()};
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
                      CommandCase{"can you hand me the screwdriver", "give", "screwdriver", ""},
                      CommandCase{"bring me the wrench", "give", "wrench", ""},
                      CommandCase{"give wrench", "give", "wrench", ""},
                      CommandCase{"pickup screwdriver", "pickup", "screwdriver", ""},
                      CommandCase{"pick up the screwdriver", "pickup", "screwdriver", ""},
                      CommandCase{"grab the socket wrench", "pickup", "wrench", ""},
                      CommandCase{"putin hand", "putin", "", "hand"},
                      CommandCase{"put it in my hand", "putin", "", "hand"},
                      CommandCase{"place it in my hand", "putin", "", "hand"}));

TEST_F(Parser, GoalStatement) {
  for (const char* text : {"the goal is screwdriver in hand", "The goal is the screwdriver in my hand.",
                           "goal: screwdriver in hand"}) {
    const ParsedUtterance p = parser_.Parse(text);
    ASSERT_EQ(p.intent, Intent::kGoalStatement) << text << ": " << p.repeat_reason;
    ASSERT_EQ(p.objects.size(), 1u);
    EXPECT_EQ(p.objects[0], "screwdriver");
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
