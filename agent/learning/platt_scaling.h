// Platt scaling of a failure predictor's logit (Platt 1999): tau' = sigmoid(a z + b), (a, b) fitted
// on a few labelled decisions of the agent's own, e.g. grasps it executed and sensed. Used to refit
// a TrustNet's calibration to the outcomes of practice grasps (the trust protocol's practice
// variant). With a > 0 the map is increasing, so the order of decisions (and every ranking
// metric) is the logit's; what changes is tau itself: where tau_thresh cuts, NPV, ECE.
//
// The fit minimises, over the samples' logits z_i and labels y_i (1 = wrong),
//   sum_i [ -t_i log p_i - (1 - t_i) log(1 - p_i) ] + (prior / 2) ((a - 1)^2 + b^2),
//   p_i = sigmoid(a z_i + b),
// with Platt's targets t_i = (N+ + 1) / (N+ + 2) for a wrong sample and 1 / (N- + 2) for a good one
// (N+ / N- the wrong / good samples), so that a set with one class only gives a finite fit, and a
// Gaussian prior of weight `prior` pulling the map towards the identity (a = 1, b = 0): a handful of
// practice grasps moves the intercept more than the slope. Newton's method with backtracking, the
// slope kept >= min_slope. Deterministic, torch-free.
#pragma once

#include <vector>

namespace irl::agent::learning {

struct PlattOptions {
  double prior = 1.0;       // weight of the pull towards a = 1, b = 0 (> 0)
  double min_slope = 0.05;  // a is kept >= this (> 0), so the map stays increasing
  int max_iterations = 100;
};

struct PlattScaling {
  double a = 1.0, b = 0.0;  // the identity until fitted
  int samples = 0, wrong = 0;
  double Score(double logit) const { return a * logit + b; }
  double Tau(double logit) const;  // sigmoid(Score(logit)) in double
};

// Throws std::invalid_argument on mismatched sizes, a non-finite logit or bad options. No sample
// gives the identity.
PlattScaling FitPlatt(const std::vector<double>& logits, const std::vector<bool>& wrong, const PlattOptions& options = {});

}  // namespace irl::agent::learning
