// Tests of operators/operator_crew.h: a person's replies to the robot's speech-repair
// questions (unclear_speech: the whole utterance again; unclear_word: the one word after the
// named one, or yes/no to a confirmation), with clean speech, on the settled screwdriver cell.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "operators/operator_crew.h"
#include "runner/input/object_library.h"
#include "tests/operators/settled_cell.h"
#include "tests/support/build_paths.h"

namespace irl::operators {
namespace {

struct CrewCell : test_support::SettledCell {
  CrewCell()
      : SettledCell(runner::ObjectLibrary(irl::test_support::AssetsDir() + "/objects").Load("screwdriver"), 0.0) {}
};

InteractionSpec OnePerson() {
  InteractionSpec spec;
  OperatorSpec h1;
  h1.id = "h1";
  h1.tag_id = 1;
  h1.name = "Alice";
  h1.dominant_hand = "right";
  h1.reaction_s = 1.0;
  spec.operators.push_back(h1);
  ScriptStep say;
  say.operator_id = "h1";
  say.kind = ScriptStep::Kind::kSay;
  say.text = "give the screwdriver";
  say.delay_s = 0.0;
  say.task = "give";
  say.objects = {"screwdriver"};
  spec.script.push_back(say);
  spec.object_words["screwdriver_1"] = "screwdriver";
  return spec;
}

io::Speech Ask(const std::string& question, const std::string& about, double t) {
  io::Speech s;
  s.speaker = "robot";
  s.act = "ask";
  s.question = question;
  s.about = about;
  s.time_s = t;
  return s;
}

// What the person says at `t` after the robot said `robot` at `t - 1` (reaction 1 s).
std::vector<std::string> ReplyTo(OperatorCrew& crew, CrewCell& cell, const io::Speech& robot, double t) {
  crew.Tick(t - 1.0, *cell.world, *cell.state, {robot});
  std::vector<std::string> said;
  for (const io::Speech& s : crew.Tick(t, *cell.world, *cell.state, {}).speech) said.push_back(s.text);
  return said;
}

TEST(OperatorCrew, RepliesToTargetedQuestionsWithTheWordOrYesNoAndRepeatsTheUtterance) {
  CrewCell cell;
  OperatorCrew crew(OnePerson(), 5);
  const io::Heard first = crew.Tick(0.0, *cell.world, *cell.state, {});
  ASSERT_EQ(first.speech.size(), 1u);
  EXPECT_EQ(first.speech[0].text, "give the screwdriver");
  EXPECT_EQ(ReplyTo(crew, cell, Ask("unclear_word", "after:the", 1.0), 2.0), std::vector<std::string>{"screwdriver"});
  EXPECT_EQ(ReplyTo(crew, cell, Ask("unclear_word", "after:", 3.0), 4.0), std::vector<std::string>{"give"});
  EXPECT_EQ(ReplyTo(crew, cell, Ask("unclear_word", "confirm:give the screwdriver", 5.0), 6.0),
            std::vector<std::string>{"yes"});
  EXPECT_EQ(ReplyTo(crew, cell, Ask("unclear_word", "confirm:give the wrench", 7.0), 8.0), std::vector<std::string>{"no"});
  // The one-word replies are not what a request to repeat repeats.
  EXPECT_EQ(ReplyTo(crew, cell, Ask("unclear_speech", "", 9.0), 10.0), std::vector<std::string>{"give the screwdriver"});
  // A word that is not in what they said, or the last word: nothing to say.
  EXPECT_TRUE(ReplyTo(crew, cell, Ask("unclear_word", "after:screwdriver", 11.0), 12.0).empty());
  EXPECT_TRUE(ReplyTo(crew, cell, Ask("unclear_word", "after:wrench", 13.0), 14.0).empty());
}

}  // namespace
}  // namespace irl::operators
