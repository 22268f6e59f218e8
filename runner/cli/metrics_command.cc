#include "runner/cli/metrics_command.h"

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/trust_metrics.h"
#include "runner/exit_codes.h"
#include "runner/input/json_reader.h"
#include "runner/input/metrics_csv.h"

namespace irl::runner {

int CmdMetrics(const std::string& file, const irl::reports::TrustMetricsOptions& opt) {
  using irl::runner::InputError;
  if (!std::isfinite(opt.threshold)) {
    throw InputError("--threshold", "", "must be a finite number, got " + irl::runner::FormatNumber(opt.threshold));
  }
  if (!(opt.beta >= 0.0 && opt.beta <= 1.0)) {
    throw InputError("--beta", "", "must be a false-positive rate in [0, 1], got " + irl::runner::FormatNumber(opt.beta));
  }
  const std::vector<irl::reports::TrustDecision> decisions = irl::runner::ReadMetricsCsv(file);
  const nlohmann::json j = irl::reports::TrustMetricsJson(irl::reports::ComputeTrustMetrics(decisions, opt));
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace irl::runner
