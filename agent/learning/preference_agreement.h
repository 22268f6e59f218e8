// How well a known grasp preference agrees with a new person's demonstration (thesis 7.3.4:
// "a mechanism to search in its perceptual memory for similar preference"): a trained
// network's map G on the demonstration's shape I, against that demonstration's label map L.
//
// The rule. With A = {pixels with L = 1} (the authorised part the person's pinch grew to) and
// P = {pixels with L = -1} (the prohibited part):
//   score = (mean_A G - mean_P G) / 2   in [-1, 1]   (mean_A G alone when P is empty)
// 1 when the network says +1 on everything the person authorised and -1 on everything they
// prohibited, -1 for the opposite preference. The network agrees when score >= min_score and
// the pixel it would grasp (the argmax of G over the object pixels of I, the first in
// row-major order on a tie) is authorised by the new labels. Everything is in crop pixels of
// the demonstration's own shape I; G and L must be I's size.
#pragma once

#include "agent/learning/affordance_learner.h"

namespace irl::agent::learning {

// The threshold the agent reuses a network at, chosen on scenarios/thesis/give_three_operators.json
// (a person with Alice's screwdriver preference) and give_h1_h2.json (Bob's wrench preference,
// the opposite of Alice's): see docs/dialogue.md, "Preference reuse".
inline constexpr double kPreferenceAgreementMinScore = 0.25;

struct PreferenceAgreement {
  double score = -1.0;              // the rule above, in [-1, 1]
  double authorised_mean = 0.0;     // mean G over A (0 when A is empty)
  double prohibited_mean = 0.0;     // mean G over P (0 when P is empty)
  int authorised_px = 0, prohibited_px = 0;
  bool argmax_authorised = false;   // the argmax of G over the object lies in A
  bool agrees = false;              // score >= min_score and argmax_authorised (false when A is empty)
};

// Throws std::invalid_argument when the sizes of G, I and L differ.
PreferenceAgreement ComparePreference(const GraspMap& g, const ShapeImage& shape, const LabelMap& labels,
                                      double min_score = kPreferenceAgreementMinScore);

}  // namespace irl::agent::learning
