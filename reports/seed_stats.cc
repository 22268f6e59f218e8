#include "reports/seed_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace irl::reports {

double StudentT975(int dof) {
  static const double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                              2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                              2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) throw std::invalid_argument("StudentT975: dof must be >= 1, got " + std::to_string(dof));
  return dof <= 30 ? kT[dof - 1] : 1.96;
}

SeedSummary SummariseSeeds(const std::vector<double>& rates) {
  if (rates.empty()) throw std::invalid_argument("SummariseSeeds: no seed");
  SeedSummary s;
  s.seeds = static_cast<int>(rates.size());
  double sum = 0.0;
  for (double r : rates) {
    if (!(r >= 0.0 && r <= 1.0)) throw std::invalid_argument("SummariseSeeds: a rate outside [0, 1]");
    sum += r;
  }
  s.mean = sum / s.seeds;
  s.min = *std::min_element(rates.begin(), rates.end());
  s.max = *std::max_element(rates.begin(), rates.end());
  if (s.seeds == 1) return s;
  double ss = 0.0;
  for (double r : rates) ss += (r - s.mean) * (r - s.mean);
  s.sd = std::sqrt(ss / (s.seeds - 1));
  const double half = StudentT975(s.seeds - 1) * s.sd / std::sqrt(static_cast<double>(s.seeds));
  s.ci95 = std::make_pair(std::max(0.0, s.mean - half), std::min(1.0, s.mean + half));
  return s;
}

}  // namespace irl::reports
