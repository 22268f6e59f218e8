#include <gtest/gtest.h>

#include <set>

#include "agent/memory/episodic_memory.h"
#include "agent/memory/working_memory.h"

namespace irl::agent::memory {
namespace {

TEST(WorkingMemory, IdsAreUniqueAcrossEntitiesAndPredicates) {
  WorkingMemory wm;
  const int self = wm.AddEntity(EntityKind::kSelf, "self");
  const int sd = wm.AddEntity(EntityKind::kPhysicalObject, "screwdriver");
  const int hand = wm.AddEntity(EntityKind::kLocation, "hand");
  const int in = wm.Assert("In", {sd, hand}, 1.0);
  const int holds = wm.Assert("Holds", {self, sd}, 2.0);
  std::set<int> ids = {self, sd, hand, in, holds};
  EXPECT_EQ(ids.size(), 5u);
  EXPECT_EQ(wm.Assert("In", {sd, hand}, 3.0), in) << "re-asserting returns the same predicate";
  EXPECT_TRUE(wm.Holds("In", {sd, hand}));
  EXPECT_EQ(wm.Describe(wm.Query("In", sd).at(0)), "In(screwdriver#2, hand#3)");
  EXPECT_TRUE(wm.Retract("In", {sd, hand}));
  EXPECT_FALSE(wm.Holds("In", {sd, hand}));
  EXPECT_FALSE(wm.Retract("In", {sd, hand}));
  // A new predicate after a retraction still gets a fresh id.
  EXPECT_GT(wm.Assert("In", {sd, hand}, 4.0), holds);
}

TEST(WorkingMemory, PredicatesCrossReferenceExistingEntities) {
  WorkingMemory wm;
  const int sd = wm.AddEntity(EntityKind::kPhysicalObject, "screwdriver");
  EXPECT_THROW(wm.Assert("In", {sd, 999}, 0.0), std::out_of_range);
  for (const Predicate& p : wm.predicates()) {
    for (int a : p.args) EXPECT_NE(wm.Get(a), nullptr);
  }
}

TEST(EpisodicMemory, WhereWasTheWrenchBeforeITookIt) {
  WorkingMemory wm;
  const int wrench = wm.AddEntity(EntityKind::kPhysicalObject, "wrench");
  wm.SetLocation(wrench, {0.70, 0.05, 0.0});
  EpisodicMemory em;
  em.RecordBeforeAction(wm, "look(workspace)", 1.0);
  wm.SetLocation(wrench, {0.72, 0.04, 0.0});  // seen again, slightly moved
  em.RecordBeforeAction(wm, "pickup(wrench)", 5.0);
  wm.SetLocation(wrench, {0.60, 0.30, 0.40});  // in the gripper, then handed over
  em.RecordBeforeAction(wm, "putin(hand)", 9.0);
  const auto before = em.LocationBefore("wrench", "pickup(wrench)");
  ASSERT_TRUE(before.has_value());
  EXPECT_DOUBLE_EQ(before->x(), 0.72);
  EXPECT_DOUBLE_EQ(before->y(), 0.04);
  EXPECT_FALSE(em.LocationBefore("wrench", "pickup(screwdriver)").has_value());
  const auto at = em.LocationAt("wrench", 0.5);  // during the first episode
  ASSERT_TRUE(at.has_value());
  EXPECT_DOUBLE_EQ(at->x(), 0.70);
  EXPECT_EQ(em.episodes().size(), 3u);
  EXPECT_EQ(em.episodes()[1].start_s, 1.0);
  EXPECT_EQ(em.episodes()[1].end_s, 5.0);
}

}  // namespace
}  // namespace irl::agent::memory
