// libFuzzer target: runner::ParseMetricsCsv (the decisions CSV of `irlbench metrics`) on
// arbitrary bytes, and the trust metrics of whatever it accepts. An InputError is the expected
// outcome for bad input; any other exception, a crash, a sanitizer report, an accepted
// non-finite tau, a metric outside its range or a NaN in the JSON is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "reports/trust_metrics.h"
#include "runner/input/input_error.h"
#include "runner/input/metrics_csv.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

// Every number in j is finite (nlohmann would print a NaN as null, hiding it).
void CheckFinite(const nlohmann::json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) irl::fuzz::Bug("non-finite number at " + where);
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) CheckFinite(it.value(), where + "." + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) CheckFinite(j[i], where + "[" + std::to_string(i) + "]");
  }
}

void CheckRate(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  if (v.is_null()) return;
  if (!v.is_number()) irl::fuzz::Bug(std::string(key) + " is neither a number nor null");
  const double x = v.get<double>();
  // 1e-12: the sums of ECE and AURC round.
  if (!(x >= -1e-12 && x <= 1.0 + 1e-12)) irl::fuzz::Bug(std::string(key) + " = " + std::to_string(x));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<irl::reports::TrustDecision> decisions;
  try {
    decisions = irl::runner::ParseMetricsCsv(text, "fuzz.csv");
  } catch (const irl::runner::InputError& e) {
    irl::fuzz::CheckMessage(e.what());
    return 0;
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
  if (decisions.empty()) irl::fuzz::Bug("accepted a file without decisions");
  for (const auto& d : decisions) {
    if (!std::isfinite(d.tau)) irl::fuzz::Bug("accepted a non-finite tau");
  }
  try {
    irl::reports::TrustMetricsOptions opt;
    opt.bins = 1 + static_cast<int>(size % 16);
    opt.threshold = decisions.front().tau;
    const nlohmann::json j = irl::reports::TrustMetricsJson(irl::reports::ComputeTrustMetrics(decisions, opt));
    CheckFinite(j, "metrics");
    if (j.at("n").get<std::size_t>() != decisions.size()) irl::fuzz::Bug("n differs from the decisions");
    for (const char* key : {"auroc", "fpr_at_95_tpr", "tpr_at_beta_fpr", "gs_at_beta_fpr", "aurc", "aurc_optimal",
                            "ece", "mce", "brier", "ap_errors", "ap_success", "cn_fpr_at_95_tpr"}) {
      CheckRate(j, key);
    }
    for (const char* key : {"npv", "ppv", "acc", "tpr", "fpr"}) CheckRate(j.at("at_threshold"), key);
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("trust metrics threw on accepted input: ") + e.what());
  }
  return 0;
}
