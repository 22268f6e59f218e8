#pragma once

#include <string>

#include "reports/trust_metrics.h"

namespace irl::runner {

// `irlbench metrics FILE.csv`: failure-prediction metrics of decisions (tau, wrong), one JSON
// object on stdout. Options and the CSV are validated before anything is printed.
int CmdMetrics(const std::string& file, const irl::reports::TrustMetricsOptions& opt);

}  // namespace irl::runner
