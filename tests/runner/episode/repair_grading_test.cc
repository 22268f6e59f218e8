// Tests of the task-lesson part of wrong_knowledge_at_end (runner/episode/repair_grading.h):
// what a person taught about a task shows in the last request of that task, graded from the
// people's records and the graded requests only.
#include "runner/episode/repair_grading.h"

#include <gtest/gtest.h>

namespace irl::runner {
namespace {
using nlohmann::json;

operators::RequestRecord Request(const std::string& task) {
  operators::RequestRecord r;
  r.operator_id = "h1";
  r.task = task;
  r.text = task + " screwdriver";
  return r;
}

json Graded(std::initializer_list<bool> achieved) {
  json g = json::array();
  for (bool a : achieved) g.push_back({{"achieved", a}});
  return g;
}

const std::vector<operators::TaskLessonRecord> kGiveTaught = {
    {"h1", "give", "goal", "a task, the goal is screwdriver in hand", 3.1},
    {"h1", "give", "step", "pickup screwdriver", 8.1},
    {"h1", "give", "step", "putin hand", 22.6},
};

TEST(TaskLessons, ATaskWhoseLastRequestIsAchievedLeavesNoWrongKnowledge) {
  RepairGrades g;
  GradeTaskLessons(kGiveTaught, {Request("give"), Request("give")}, Graded({false, true}), &g);
  EXPECT_EQ(g.wrong_knowledge, 0);
  ASSERT_EQ(g.task_lessons.size(), 1u);
  EXPECT_EQ(g.task_lessons[0]["task"], "give");
  EXPECT_EQ(g.task_lessons[0]["lessons"].size(), 3u);
  EXPECT_EQ(g.task_lessons[0]["last_request"], 1);
  EXPECT_EQ(g.task_lessons[0]["wrong_knowledge_at_end"], false);
}

TEST(TaskLessons, AGoalLearnedWrongShowsInTheLastRequest) {
  // "the goal is screwdriver in hand" heard as In(french, hand): no give request ends achieved.
  RepairGrades g;
  g.wrong_knowledge = 1;  // a mistake's, counted before
  GradeTaskLessons(kGiveTaught, {Request("give"), Request("give")}, Graded({true, false}), &g);
  EXPECT_EQ(g.wrong_knowledge, 2);
  EXPECT_EQ(g.task_lessons[0]["last_request_achieved"], false);
  EXPECT_EQ(g.task_lessons[0]["wrong_knowledge_at_end"], true);
}

TEST(TaskLessons, EachTaughtTaskIsGradedByItsOwnRequestsAndAnUntaughtOneNotAtAll) {
  std::vector<operators::TaskLessonRecord> taught = kGiveTaught;
  taught.push_back({"h1", "deliver", "synonym", "yes", 30.2});
  RepairGrades g;
  // give's last request achieved, deliver's not; nobody taught "fetch" (its request given up).
  GradeTaskLessons(taught, {Request("give"), Request("deliver"), Request("fetch")}, Graded({true, false, false}), &g);
  EXPECT_EQ(g.wrong_knowledge, 1);
  ASSERT_EQ(g.task_lessons.size(), 2u);
  EXPECT_EQ(g.task_lessons[1]["task"], "deliver");
  EXPECT_EQ(g.task_lessons[1]["wrong_knowledge_at_end"], true);
  // A task taught but never requested after all is unverified: wrong.
  RepairGrades none;
  GradeTaskLessons(kGiveTaught, {}, json::array(), &none);
  EXPECT_EQ(none.wrong_knowledge, 1);
  EXPECT_TRUE(none.task_lessons[0]["last_request"].is_null());
  // Nothing taught: nothing graded.
  RepairGrades nothing;
  GradeTaskLessons({}, {Request("give")}, Graded({false}), &nothing);
  EXPECT_EQ(nothing.wrong_knowledge, 0);
  EXPECT_TRUE(nothing.task_lessons.empty());
}

}  // namespace
}  // namespace irl::runner
