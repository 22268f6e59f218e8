// The act-or-ask rule of the uncertainty-aware pickup (thesis 5.3, table 5.1, 5.4.3
// and 7.3.1): for the grasp its affordance network chose, the agent's trust method gives a risk
// tau in [0, 1] (higher = riskier) and the agent
//   acts  iff tau <  tau_thresh   (a negative: no alarm)
//   asks  iff tau >= tau_thresh   (a positive: the impasse uncertain_prediction),
// the same rule as `irlbench metrics --threshold` (reports/trust_metrics.h).
//
// tau_thresh follows a schedule over the decisions of the episode (7.3.1: "start with a high
// TPR, i.e. a low tau_thresh, then increase it progressively as the predictive and uncertainty
// models improve"): piecewise constant, step k applies from decision from_decision[k] on
// (decisions counted from 0). A schedule of one step is a fixed threshold.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agent/learning/trust_method.h"

namespace irl::agent::cognition {

struct TrustScheduleStep {
  int from_decision = 0;   // the first decision (0-based) this threshold applies to
  double threshold = 0.5;  // tau_thresh, finite
};

struct TrustConfig {
  // No method ("none": every grasp is trusted, no decision is recorded) or one the agent
  // runs (IsAgentTrustMethod: map_value, trustnet, trustnet_weighted_ensemble).
  std::optional<learning::TrustMethod> method;
  std::vector<TrustScheduleStep> schedule = {{0, 0.5}};  // from_decision strictly increasing, first 0
  int calibration_views = 300;     // held-out views per (re)calibration (learning::CalibrationSet)
  int trustnet_epochs = 40;
  // After an uncertain prediction: the new demonstration joins the dataset and the network is
  // trained on it from its current weights for retrain_epochs epochs of about retrain_tuples fresh
  // tuples each, shared by the examples so far (ceil(retrain_tuples / examples) per example; 7.3.1:
  // "training on few epochs from the current weights"), then the trust networks are trained again.
  int retrain_tuples = 800;
  int retrain_epochs = 1;
  double failed_grasp_weight = 5.0;  // weight of a sensed grasp (failed or held) in the calibration set
  // The refit on the agent's own sensed grasps (IrlAgent::SensedCalibration): the weight of the
  // Platt fit's pull towards the identity (learning::PlattOptions::prior); 0 turns it off (the
  // default: with Platt's smoothed targets one held grasp pulls a confident tau up towards 1/3,
  // which on active_learning_short turned three right wrench decisions into questions).
  double sensed_platt_prior = 0.0;
  // The height check beside the method (HeightRisk): a grasp farther than this from the height of
  // every grasp the person showed is a risk of 1, m; 0 turns the check off.
  double height_tolerance_m = 0.01;
  bool Enabled() const { return method.has_value(); }
  // "none" or TrustMethodName(*method): what result.json and the trace print.
  const char* MethodName() const;
};

// The trust methods the agent can run on its own grasps (the others need an ensemble or
// dropout passes of the acting network, which only protocols train).
bool IsAgentTrustMethod(learning::TrustMethod method);
// "none" then the names of the agent's trust methods, in enum order: what a file may name.
const std::vector<std::string>& AgentTrustMethodNames();

// Checks the configuration; returns "" or what is wrong ("schedule[1].from_decision: ...").
std::string ValidateTrustConfig(const TrustConfig& config);

// The height check: the risk 1 when the grasp's height above the table is farther than
// tolerance_m from every shown grasp height (the demonstrations' fingertip midpoints above the
// table, m), else 0; 0 with no shown height or tolerance_m <= 0. A grasp much higher than any
// the person showed closes on something else than the part (another object in the way, a
// neighbour merged with the object's shape), which the trust method, blind to height, cannot see.
double HeightRisk(double grasp_height_m, const std::vector<double>& shown_heights_m, double tolerance_m);

struct GateDecision {
  int index = 0;           // the decision's number in the episode (0-based)
  double threshold = 0.0;  // tau_thresh in force
  double tau = 0.0;
  bool ask = false;        // tau >= threshold
};

class TrustGate {
 public:
  explicit TrustGate(TrustConfig config = {});
  const TrustConfig& config() const { return config_; }
  // tau_thresh for decision number `index`.
  double ThresholdAt(int index) const;
  // The next decision on a risk tau (the decision count advances).
  GateDecision Decide(double tau);
  int decisions() const { return decisions_; }

 private:
  TrustConfig config_;
  int decisions_ = 0;
};

}  // namespace irl::agent::cognition
