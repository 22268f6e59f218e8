#include "agent/cognition/trust_gate.h"

#include <cmath>

#include "sim/io/json_path.h"

namespace irl::agent::cognition {

const char* TrustConfig::MethodName() const { return method ? learning::TrustMethodName(*method) : "none"; }

bool IsAgentTrustMethod(learning::TrustMethod method) {
  switch (method) {
    case learning::TrustMethod::kMapValue:
    case learning::TrustMethod::kTrustNet:
    case learning::TrustMethod::kTrustNetWeightedEnsemble:
    case learning::TrustMethod::kContactCheck:
      return true;
    case learning::TrustMethod::kMcDropout:
    case learning::TrustMethod::kEnsemble:
    case learning::TrustMethod::kTrustNetPractice:  // needs a practice run: a protocol variant
      return false;
  }
  return false;
}

const std::vector<std::string>& AgentTrustMethodNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"none"};
    for (learning::TrustMethod m : learning::AllTrustMethods()) {
      if (IsAgentTrustMethod(m)) n.push_back(learning::TrustMethodName(m));
    }
    return n;
  }();
  return names;
}

std::string ValidateTrustConfig(const TrustConfig& c) {
  if (c.method && !IsAgentTrustMethod(*c.method)) {
    return "method: expected \"none\", \"map_value\", \"trustnet\", \"trustnet_weighted_ensemble\" or \"contact_check\"";
  }
  if (c.schedule.empty()) return "schedule: expected at least one step";
  for (std::size_t k = 0; k < c.schedule.size(); ++k) {
    const std::string at = io::JsonPathIndex("schedule", k);
    if (k == 0 && c.schedule[0].from_decision != 0) return at + ".from_decision: the first step must start at 0";
    if (k > 0 && c.schedule[k].from_decision <= c.schedule[k - 1].from_decision) {
      return at + ".from_decision: expected more than the previous step's";
    }
    if (!std::isfinite(c.schedule[k].threshold)) return at + ".threshold: expected a finite number";
  }
  if (c.calibration_views < 1) return "calibration_views: expected at least 1";
  if (c.trustnet_epochs < 1) return "trustnet_epochs: expected at least 1";
  if (c.retrain_tuples < 1) return "retrain_tuples: expected at least 1";
  if (c.retrain_epochs < 1) return "retrain_epochs: expected at least 1";
  if (!(c.failed_grasp_weight > 0) || !std::isfinite(c.failed_grasp_weight)) return "failed_grasp_weight: expected > 0";
  if (!(c.sensed_platt_prior >= 0) || !std::isfinite(c.sensed_platt_prior)) return "sensed_platt_prior: expected >= 0";
  if (!(c.height_tolerance_m >= 0) || !std::isfinite(c.height_tolerance_m)) return "height_tolerance_m: expected >= 0";
  return "";
}

double HeightRisk(double grasp_height_m, const std::vector<double>& shown_heights_m, double tolerance_m) {
  if (!(tolerance_m > 0.0) || shown_heights_m.empty()) return 0.0;
  for (double h : shown_heights_m) {
    if (std::abs(grasp_height_m - h) <= tolerance_m) return 0.0;
  }
  return 1.0;
}

TrustGate::TrustGate(TrustConfig config) : config_(std::move(config)) {}

double TrustGate::ThresholdAt(int index) const {
  double t = config_.schedule.empty() ? 0.5 : config_.schedule.front().threshold;
  for (const TrustScheduleStep& s : config_.schedule) {
    if (index >= s.from_decision) t = s.threshold;
  }
  return t;
}

GateDecision TrustGate::Decide(double tau) {
  GateDecision d;
  d.index = decisions_++;
  d.threshold = ThresholdAt(d.index);
  d.tau = tau;
  d.ask = tau >= d.threshold;
  return d;
}

}  // namespace irl::agent::cognition
