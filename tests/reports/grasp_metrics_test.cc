// The region metric on crafted contacts.
#include <gtest/gtest.h>

#include "reports/grasp_metrics.h"

namespace irl::reports {
namespace {

GraspObservation Obs(bool held, std::set<std::string> touched) {
  GraspObservation g;
  g.held = held;
  g.parts_touched = std::move(touched);
  g.authorised = {"handle"};
  g.prohibited = {"shaft"};
  return g;
}

TEST(GraspMetrics, HeldOnAuthorisedPartOnly) {
  const GraspOutcome o = EvaluateGrasp(Obs(true, {"handle"}));
  EXPECT_TRUE(o.in_authorised_area);
  EXPECT_TRUE(o.authorised_only);
  EXPECT_FALSE(o.prohibited_contact);
}

TEST(GraspMetrics, TouchingAProhibitedPartFailsBoth) {
  const GraspOutcome o = EvaluateGrasp(Obs(true, {"handle", "shaft"}));
  EXPECT_FALSE(o.in_authorised_area);
  EXPECT_TRUE(o.prohibited_contact);
}

TEST(GraspMetrics, NotHeldIsNotInTheAuthorisedArea) {
  const GraspOutcome o = EvaluateGrasp(Obs(false, {"handle"}));
  EXPECT_FALSE(o.in_authorised_area);
  EXPECT_TRUE(o.authorised_only);
}

TEST(GraspMetrics, UnlabelledPartIsNeitherAuthorisedNorProhibited) {
  const GraspOutcome o = EvaluateGrasp(Obs(true, {"cap"}));
  EXPECT_FALSE(o.in_authorised_area);
  EXPECT_FALSE(o.prohibited_contact);
}

TEST(GraspMetrics, NoContactAtAllIsNotAuthorised) {
  const GraspOutcome o = EvaluateGrasp(Obs(true, {}));
  EXPECT_FALSE(o.authorised_only);
  EXPECT_FALSE(o.in_authorised_area);
}

// The thesis's rule judges the end: a prohibited part brushed on the way fails the strict rule
// only; the pads ending on an unlabelled or prohibited part, or no hold, fail both.
TEST(GraspMetrics, ThesisRuleJudgesTheFinalContactsOnly) {
  GraspObservation brushed = Obs(true, {"handle", "shaft"});
  brushed.final_parts = {"handle"};
  const GraspOutcome b = EvaluateGrasp(brushed);
  EXPECT_TRUE(b.caught_by_authorised);
  EXPECT_FALSE(b.in_authorised_area);
  EXPECT_TRUE(b.prohibited_contact);
  GraspObservation ends_on_shaft = Obs(true, {"handle", "shaft"});
  ends_on_shaft.final_parts = {"handle", "shaft"};
  EXPECT_FALSE(EvaluateGrasp(ends_on_shaft).caught_by_authorised);
  GraspObservation ends_unlabelled = Obs(true, {"handle", "cap"});
  ends_unlabelled.final_parts = {"cap"};
  EXPECT_FALSE(EvaluateGrasp(ends_unlabelled).caught_by_authorised);
  GraspObservation dropped = Obs(false, {"handle"});
  dropped.final_parts = {"handle"};
  EXPECT_FALSE(EvaluateGrasp(dropped).caught_by_authorised);
  GraspObservation no_final = Obs(true, {"handle"});
  EXPECT_FALSE(EvaluateGrasp(no_final).caught_by_authorised);
  GraspObservation clean = Obs(true, {"handle"});
  clean.final_parts = {"handle"};
  EXPECT_TRUE(EvaluateGrasp(clean).caught_by_authorised);
  EXPECT_TRUE(EvaluateGrasp(clean).in_authorised_area);
}

TEST(GraspMetrics, RatesOverAttempts) {
  const GraspRates r = Rates({EvaluateGrasp(Obs(true, {"handle"})), EvaluateGrasp(Obs(true, {"shaft"})),
                              EvaluateGrasp(Obs(false, {})), EvaluateGrasp(Obs(true, {"handle"}))});
  EXPECT_EQ(r.attempts, 4);
  EXPECT_DOUBLE_EQ(*r.in_authorised_rate, 0.5);
  EXPECT_DOUBLE_EQ(*r.prohibited_contact_rate, 0.25);
  const GraspRates none = Rates({});
  EXPECT_EQ(none.attempts, 0);
  EXPECT_FALSE(none.in_authorised_rate.has_value());
}

}  // namespace
}  // namespace irl::reports
