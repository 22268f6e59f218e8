#include "reports/trust_intervals.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace irl::reports {
namespace {

// Uniform index in [0, n) from one 64-bit draw (Lemire's multiply-shift, bias < n / 2^64).
std::size_t Index(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>((static_cast<unsigned __int128>(rng()) * n) >> 64);
}

double Quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t k = static_cast<std::size_t>(std::floor(at));
  if (k + 1 >= sorted.size()) return sorted.back();
  return sorted[k] + (at - static_cast<double>(k)) * (sorted[k + 1] - sorted[k]);
}

}  // namespace

AurocInterval BootstrapAuroc(const std::vector<TrustDecision>& decisions, int resamples, std::uint64_t seed,
                             double level) {
  if (resamples < 0) throw std::invalid_argument("BootstrapAuroc: resamples < 0");
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("BootstrapAuroc: level must be in (0, 1)");
  AurocInterval out;
  out.resamples = resamples;
  out.level = level;
  out.auroc = Auroc(FullRocCurve(decisions));  // validates the scores
  if (!out.auroc || resamples == 0) return out;
  std::vector<double> fail, succ;
  for (const TrustDecision& d : decisions) (d.wrong ? fail : succ).push_back(d.Rank());
  // Successes sorted by score; for failure i, [below_i, upto_i) is the range of successes
  // tied with it: a replicate's wins are the drawn successes below plus half of the tied ones.
  std::vector<std::size_t> order(succ.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return succ[a] < succ[b]; });
  std::vector<double> sorted(succ.size());
  std::vector<std::size_t> rank_of(succ.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = succ[order[k]], rank_of[order[k]] = k;
  std::vector<std::size_t> below(fail.size()), upto(fail.size());
  for (std::size_t i = 0; i < fail.size(); ++i) {
    below[i] = std::lower_bound(sorted.begin(), sorted.end(), fail[i]) - sorted.begin();
    upto[i] = std::upper_bound(sorted.begin(), sorted.end(), fail[i]) - sorted.begin();
  }
  const std::size_t P = fail.size(), N = succ.size();
  std::mt19937_64 rng(seed);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(resamples));
  std::vector<std::int64_t> prefix(N + 1);
  for (int b = 0; b < resamples; ++b) {
    std::fill(prefix.begin(), prefix.end(), 0);
    for (std::size_t k = 0; k < N; ++k) ++prefix[rank_of[Index(rng, N)] + 1];
    for (std::size_t k = 0; k < N; ++k) prefix[k + 1] += prefix[k];
    std::int64_t twice_wins = 0;
    for (std::size_t k = 0; k < P; ++k) {
      const std::size_t i = Index(rng, P);
      twice_wins += prefix[below[i]] + prefix[upto[i]];  // 2 below + tied = below + (below + tied)
    }
    values.push_back(static_cast<double>(twice_wins) / (2.0 * static_cast<double>(P) * static_cast<double>(N)));
  }
  std::sort(values.begin(), values.end());
  out.lo = Quantile(values, (1.0 - level) / 2.0);
  out.hi = Quantile(values, (1.0 + level) / 2.0);
  return out;
}

nlohmann::json IntervalJson(const AurocInterval& interval) {
  if (!interval.lo || !interval.hi) return nullptr;
  return nlohmann::json::array({*interval.lo, *interval.hi});
}

}  // namespace irl::reports
