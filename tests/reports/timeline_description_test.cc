#include "reports/timeline_description.h"

#include <string>

#include <gtest/gtest.h>

namespace irl::reports {
namespace {

using nlohmann::json;

TEST(TimelineEvents, DescribesEachKindOfEntry) {
  EXPECT_TRUE(DescribeTimelineEntry(json::object()).empty());
  EXPECT_EQ(DescribeTimelineEntryLine("{}"), "");
  const json e = {{"phase", "grasp:lift"},
                  {"heard", {{{"speaker", "operator:op"}, {"text", "pick it"}, {"confidence", 0.9}}}},
                  {"said", {{{"speaker", "robot"}, {"text", "OK"}}}},
                  {"grasp", {{"object", "cup_1"}, {"target_part", "handle"}, {"held", true},
                             {"in_authorised_area", false}, {"prohibited_contact", true},
                             {"parts_touched", {"body", "handle"}}}},
                  {"failure", {{"reason", "physics_diverged"}, {"detail", "bad qvel"}}},
                  {"question", {{"type", "missing_affordance"}}}};
  const auto d = DescribeTimelineEntry(e);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[0], "FAILURE physics_diverged: bad qvel");
  EXPECT_EQ(d[1], "agent heard operator:op (confidence 0.9): \"pick it\"");
  EXPECT_EQ(d[2], "grasp of cup_1 (target handle): held, NOT in authorised area, PROHIBITED contact; touched [body, handle]");
  EXPECT_EQ(d[3], "robot said: \"OK\"");
  EXPECT_EQ(d[4], "phase -> grasp:lift");
  EXPECT_EQ(d[5], "question: {\"type\":\"missing_affordance\"}");
  EXPECT_EQ(DescribeTimelineEntryLine("not json"), "unparsed: \"not json\"");
}

}  // namespace
}  // namespace irl::reports
