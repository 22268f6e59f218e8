#include "reports/expectation.h"

#include <cstdio>

namespace irl::reports {
namespace {

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

}  // namespace

std::vector<ThresholdResult> CheckThresholds(const nlohmann::json& metrics,
                                             const std::vector<Threshold>& thresholds) {
  std::vector<ThresholdResult> out;
  for (const Threshold& t : thresholds) {
    ThresholdResult r;
    r.threshold = t;
    const auto it = metrics.find(t.metric);
    if (it != metrics.end() && it->is_boolean()) r.value = it->get<bool>() ? 1.0 : 0.0;
    else if (it != metrics.end() && it->is_number()) r.value = it->get<double>();
    if (!r.value) {
      r.passed = false;
      r.message = t.metric + " has no value in this run";
    } else {
      const double v = *r.value;
      r.passed = true;
      r.message = t.metric + " = " + Num(v);
      if (t.min && v < *t.min) {
        r.passed = false;
        r.message += " < min " + Num(*t.min);
      }
      if (t.max && v > *t.max) {
        r.passed = false;
        r.message += " > max " + Num(*t.max);
      }
      if (r.passed) r.message += " (within bounds)";
    }
    out.push_back(r);
  }
  return out;
}

nlohmann::json ToJson(const ThresholdResult& r) {
  nlohmann::json j;
  j["metric"] = r.threshold.metric;
  j["min"] = r.threshold.min ? nlohmann::json(*r.threshold.min) : nlohmann::json(nullptr);
  j["max"] = r.threshold.max ? nlohmann::json(*r.threshold.max) : nlohmann::json(nullptr);
  j["value"] = r.value ? nlohmann::json(*r.value) : nlohmann::json(nullptr);
  j["passed"] = r.passed;
  j["message"] = r.message;
  return j;
}

}  // namespace irl::reports
