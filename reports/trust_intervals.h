// Bootstrap confidence intervals of the AUROC of reports/trust_metrics.h, for the per-cell and
// per-subset figures of the trust protocols (a few failures per group: the point value alone
// says little).
//
// Stratified percentile bootstrap: each of `resamples` replicates draws P failures from the
// failures and N successes from the successes, with replacement (so every replicate keeps both
// classes and its AUROC is defined); the interval is the (1 - level) / 2 and (1 + level) / 2
// quantiles of the replicates' AUROCs (linear interpolation between order statistics, numpy's
// default). Decisions are ranked by TrustDecision::Rank() with ties counted 1/2, as Auroc.
// Deterministic: a local std::mt19937_64 seeded with `seed`, indices drawn by a 128-bit
// multiply-shift (no library distribution), so the same decisions and seed give the same
// interval on any platform. The order of the decisions matters only through that stream.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "reports/trust_metrics.h"

namespace irl::reports {

struct AurocInterval {
  std::optional<double> auroc;  // of the decisions themselves (Auroc(FullRocCurve(...)))
  std::optional<double> lo, hi; // empty with the AUROC (one class only) or resamples = 0
  int resamples = 0;
  double level = 0.95;
};

// Throws std::invalid_argument on resamples < 0, level outside (0, 1) or a non-finite score.
AurocInterval BootstrapAuroc(const std::vector<TrustDecision>& decisions, int resamples, std::uint64_t seed,
                             double level = 0.95);

// [lo, hi] as JSON, null when undefined.
nlohmann::json IntervalJson(const AurocInterval& interval);

}  // namespace irl::reports
