// Checking a run's metrics against a scenario's "expect" thresholds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::reports {

struct Threshold {
  std::string metric;
  std::optional<double> min;
  std::optional<double> max;
};

struct ThresholdResult {
  Threshold threshold;
  std::optional<double> value;  // nullopt: the metric is absent or null (the check fails)
  bool passed = false;
  std::string message;          // "grasp_in_authorised_rate = 0 < min 1"
};

// metrics: the "metrics" object of result.json. Booleans count as 0 / 1.
std::vector<ThresholdResult> CheckThresholds(const nlohmann::json& metrics,
                                             const std::vector<Threshold>& thresholds);

nlohmann::json ToJson(const ThresholdResult& r);

}  // namespace irl::reports
