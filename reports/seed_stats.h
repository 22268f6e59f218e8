// A protocol cell is a random variable over its training seeds: the summary of its per-seed
// success rates (fractions in [0, 1]) that tables print beside the thesis's figure.
#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace irl::reports {

struct SeedSummary {
  int seeds = 0;
  double mean = 0.0, min = 0.0, max = 0.0;
  double sd = 0.0;  // sample standard deviation (k - 1); 0 for one seed
  // Student-t 95 % interval of the mean, mean -/+ t(0.975, k - 1) sd / sqrt(k), clipped to
  // [0, 1]; none for a single seed.
  std::optional<std::pair<double, double>> ci95;
};

// Throws std::invalid_argument on an empty vector or a rate outside [0, 1].
SeedSummary SummariseSeeds(const std::vector<double>& rates);

// t(0.975, dof) for dof >= 1 (the table up to 30, the normal quantile's 1.96 beyond).
double StudentT975(int dof);

}  // namespace irl::reports
