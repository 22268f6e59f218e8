// Tests of agent/cognition/explainer.h: what / why / how texts from the running branch of the tree
// and the memories (thesis 3.1, 7.1).
#include "agent/cognition/explainer.h"

#include <gtest/gtest.h>

namespace irl::agent::cognition {
namespace {

// Alice asked for the wrench; the robot is grasping it under Alice's branch of pickup.
ExplanationInput GraspingUnderAlicesBranch() {
  ExplanationInput in;
  in.request_text = "give wrench";
  in.task = "give";
  in.object = "wrench";
  in.running_path = {"request:give(wrench)", "give(wrench)", "procedure", "pickup(wrench)", "do",
                     "grasp_by_preference", "human_1", "grasp"};
  in.procedure = {"pickup(wrench)", "putin(hand)"};
  in.goal = "In(wrench, hand)";
  in.person_name = "Alice";
  in.dominant_hand = "right";
  in.preference_owner = "Alice";
  in.preference_part = "head";
  return in;
}

TEST(Explainer, RunningPickupUnderAPersonsBranch) {
  const ExplanationInput in = GraspingUnderAlicesBranch();
  EXPECT_EQ(ExplainWhat(in), "I am picking up the wrench. Then I will put it in your right hand.");
  EXPECT_EQ(ExplainWhy(in),
            "I am picking up the wrench because Alice asked me to give wrench: the goal is In(wrench, hand). "
            "I take it by the head because Alice showed me so, then I will put it in Alice's right hand.");
  EXPECT_EQ(ExplainHow(in), "To give the wrench I pick up the wrench, then I put it in your right hand.");
}

// Alice asked the robot to clear the bin; it is running its bin skill (binpick, thesis 4.2).
TEST(Explainer, ClearingTheBin) {
  ExplanationInput in;
  in.request_text = "clear the bin";
  in.task = "binpick";
  in.object = "bin";
  in.running_path = {"request:binpick(bin)", "binpick(bin)", "do", "clear_bin"};
  in.procedure = {"binpick(bin)"};
  in.goal = "Empty(bin)";
  in.person_name = "Alice";
  in.dominant_hand = "right";
  EXPECT_EQ(ExplainWhat(in), "I am clearing the bin.");
  EXPECT_EQ(ExplainWhy(in), "I am clearing the bin because Alice asked me to clear the bin: the goal is Empty(bin).");
  EXPECT_EQ(ExplainHow(in),
            "To clear the bin I look at the bin from above, push or grasp where my learned Q-network values a move "
            "most, put each part I pick up in the drop zone and look again, until I see the bin empty.");
}

TEST(Explainer, WithoutPartNamePersonOrHand) {
  ExplanationInput in = GraspingUnderAlicesBranch();
  in.preference_part.clear();
  in.person_name.clear();
  in.dominant_hand.clear();
  EXPECT_EQ(ExplainWhat(in), "I am picking up the wrench. Then I will put it in your hand.");
  EXPECT_EQ(ExplainWhy(in),
            "I am picking up the wrench because you asked me to give wrench: the goal is In(wrench, hand). "
            "I take it because Alice showed me so, then I will put it in the hand.");
  // No preference used (the default branch): nothing about how it is taken.
  in.preference_owner.clear();
  in.goal.clear();
  EXPECT_EQ(ExplainWhy(in), "I am picking up the wrench because you asked me to give wrench.");
}

TEST(Explainer, LaterLeavesOfTheProcedure) {
  ExplanationInput in = GraspingUnderAlicesBranch();
  in.running_path = {"request:give(wrench)", "give(wrench)", "procedure", "putin(hand)", "do", "move_to"};
  EXPECT_EQ(ExplainWhat(in), "I am bringing the wrench to your hand.");
  EXPECT_EQ(ExplainWhy(in),
            "I am bringing the wrench to your hand because Alice asked me to give wrench: the goal is "
            "In(wrench, hand).");
  in.running_path.back() = "release";
  EXPECT_EQ(ExplainWhat(in), "I am handing the wrench over.");
  in.running_path.back() = "retreat";
  EXPECT_EQ(ExplainWhat(in), "I am moving back to look at the table.");
  in.running_path = {"request:give(wrench)", "knows_human"};
  EXPECT_EQ(ExplainWhat(in), "I am working on \"give wrench\".");
  EXPECT_EQ(Gerund({}, "wrench"), "");
}

TEST(Explainer, PendingQuestion) {
  ExplanationInput in = GraspingUnderAlicesBranch();
  in.pending_question = ImpasseType::kMissingAffordance;
  in.pending_about = "wrench";
  EXPECT_EQ(ExplainWhat(in), "I am waiting for you to show me where to take the wrench.");
  EXPECT_EQ(ExplainWhy(in), "I am waiting for you to show me where to take the wrench. I need it to go on.");
  // How still describes the procedure.
  EXPECT_EQ(ExplainHow(in), "To give the wrench I pick up the wrench, then I put it in your right hand.");
  const std::pair<ImpasseType, const char*> cases[] = {
      {ImpasseType::kUnknownHuman, "I am waiting for your name and dominant hand."},
      {ImpasseType::kUnknownGoal, "I am waiting for you to tell me the goal of wrench."},
      {ImpasseType::kUnknownObject, "I am waiting for you to point at the wrench."},
      {ImpasseType::kUnknownProcedureStep, "I am waiting for the next step of wrench."},
      {ImpasseType::kUnclearSpeech, "I am waiting for your answer."},
      {ImpasseType::kUncertainPrediction, "I am not sure where to take the wrench: I am waiting for you to show me."},
  };
  for (const auto& [q, text] : cases) {
    in.pending_question = q;
    EXPECT_EQ(ExplainWhat(in), text) << ImpasseName(q);
  }
}

TEST(Explainer, NoRequest) {
  const ExplanationInput in;
  EXPECT_EQ(ExplainWhat(in), "I am waiting for a request.");
  EXPECT_EQ(ExplainWhy(in), "Nobody has asked me anything yet.");
  EXPECT_EQ(ExplainHow(in), "I have no task now.");
}

TEST(Explainer, HowOfAnUnlearnedOrLongerProcedure) {
  ExplanationInput in = GraspingUnderAlicesBranch();
  in.procedure.clear();
  EXPECT_EQ(ExplainHow(in), "I do not know yet how to give.");
  in.procedure = {"pickup(wrench)", "putin(table)", "putin(hand)"};
  in.object.clear();
  EXPECT_EQ(ExplainHow(in), "To give I pick up the wrench, put it in the table, then I put it in your right hand.");
}

}  // namespace
}  // namespace irl::agent::cognition
