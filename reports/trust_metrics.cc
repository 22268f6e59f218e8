#include "reports/trust_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace irl::reports {
namespace {

using nlohmann::json;

void CheckFinite(const std::vector<TrustDecision>& decisions) {
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    if (!std::isfinite(decisions[i].tau)) {
      throw std::invalid_argument("trust metrics: decision " + std::to_string(i) +
                                  " has a non-finite tau");
    }
    if (decisions[i].score && !std::isfinite(*decisions[i].score)) {
      throw std::invalid_argument("trust metrics: decision " + std::to_string(i) +
                                  " has a non-finite score");
    }
  }
}

bool AllInUnitInterval(const std::vector<TrustDecision>& decisions) {
  return std::all_of(decisions.begin(), decisions.end(),
                     [](const TrustDecision& d) { return d.tau >= 0.0 && d.tau <= 1.0; });
}

std::int64_t CountFailures(const std::vector<TrustDecision>& decisions) {
  return std::count_if(decisions.begin(), decisions.end(),
                       [](const TrustDecision& d) { return d.wrong; });
}

// The decisions sorted by their ranking key (TrustDecision::Rank), decreasing or increasing.
// Equal keys are adjacent; the order inside a tie never matters because every curve groups ties.
std::vector<TrustDecision> SortedByRank(std::vector<TrustDecision> d, bool descending) {
  std::sort(d.begin(), d.end(), [descending](const TrustDecision& a, const TrustDecision& b) {
    return descending ? a.Rank() > b.Rank() : a.Rank() < b.Rank();
  });
  return d;
}

std::optional<double> Ratio(std::int64_t num, std::int64_t den) {
  if (den <= 0) return std::nullopt;
  return static_cast<double>(num) / static_cast<double>(den);
}

json Opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

std::optional<double> RocCurve::Fpr(const RocPoint& p) const { return Ratio(p.fp, negatives); }
std::optional<double> RocCurve::Tpr(const RocPoint& p) const { return Ratio(p.tp, positives); }

RocCurve FullRocCurve(const std::vector<TrustDecision>& decisions) {
  CheckFinite(decisions);
  const std::vector<TrustDecision> d = SortedByRank(decisions, /*descending=*/true);
  RocCurve roc;
  roc.positives = CountFailures(d);
  roc.negatives = static_cast<std::int64_t>(d.size()) - roc.positives;
  roc.points.push_back({std::nullopt, 0, 0});
  std::int64_t tp = 0, fp = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    (d[i].wrong ? tp : fp) += 1;
    if (i + 1 == d.size() || d[i + 1].Rank() != d[i].Rank()) roc.points.push_back({d[i].Rank(), tp, fp});
  }
  return roc;
}

std::optional<double> Auroc(const RocCurve& roc) {
  if (roc.positives == 0 || roc.negatives == 0) return std::nullopt;
  // Twice the trapezoidal area in units of (1/N)(1/P), in integers: exact.
  std::int64_t twice_area = 0;
  for (std::size_t k = 1; k < roc.points.size(); ++k) {
    const RocPoint& a = roc.points[k - 1];
    const RocPoint& b = roc.points[k];
    twice_area += (b.fp - a.fp) * (b.tp + a.tp);
  }
  return static_cast<double>(twice_area) /
         (2.0 * static_cast<double>(roc.positives) * static_cast<double>(roc.negatives));
}

std::optional<double> FprAtTpr(const RocCurve& roc, double min_tpr) {
  if (roc.positives == 0 || roc.negatives == 0) return std::nullopt;
  std::optional<double> best;
  for (const RocPoint& p : roc.points) {
    if (*roc.Tpr(p) >= min_tpr) {
      const double fpr = *roc.Fpr(p);
      if (!best || fpr < *best) best = fpr;
    }
  }
  return best;  // the last point has TPR = 1, so some point always qualifies when min_tpr <= 1
}

std::optional<OperatingPoint> AtFprAtMost(const RocCurve& roc, double beta) {
  if (roc.positives == 0 || roc.negatives == 0) return std::nullopt;
  const RocPoint* best = nullptr;
  for (const RocPoint& p : roc.points) {
    // Strictly higher TPR only: among equal TPRs the first (lowest FPR) point is kept.
    if (*roc.Fpr(p) <= beta && (!best || *roc.Tpr(p) > *roc.Tpr(*best))) best = &p;
  }
  if (!best) return std::nullopt;  // only when beta < 0; (0, 0) qualifies otherwise
  OperatingPoint op;
  op.threshold = best->threshold;
  op.fpr = *roc.Fpr(*best);
  op.tpr = *roc.Tpr(*best);
  const std::int64_t tn = roc.negatives - best->fp;
  const std::int64_t fn = roc.positives - best->tp;
  op.npv = Ratio(tn, tn + fn);
  return op;
}

std::optional<double> AveragePrecision(const std::vector<TrustDecision>& decisions,
                                       bool errors_positive) {
  CheckFinite(decisions);
  // Rank by the score of the positive class, highest first: the ranking key for errors, its
  // negation for successes (i.e. the key increasing).
  const std::vector<TrustDecision> d = SortedByRank(decisions, /*descending=*/errors_positive);
  std::int64_t positives = 0;
  for (const TrustDecision& x : d) positives += x.wrong == errors_positive ? 1 : 0;
  if (positives == 0) return std::nullopt;
  double ap = 0.0;
  std::int64_t tp = 0, seen = 0, tp_before = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    tp += d[i].wrong == errors_positive ? 1 : 0;
    ++seen;
    if (i + 1 == d.size() || d[i + 1].Rank() != d[i].Rank()) {
      // (R_k - R_{k-1}) Prec_k = ((tp - tp_before) / P) (tp / seen).
      ap += static_cast<double>(tp - tp_before) / static_cast<double>(positives) *
            (static_cast<double>(tp) / static_cast<double>(seen));
      tp_before = tp;
    }
  }
  // A sum of precision x recall steps: rounding can push a perfect ranking past 1 (1 + 2e-16).
  return std::clamp(ap, 0.0, 1.0);
}

Contingency AtThreshold(const std::vector<TrustDecision>& decisions, double threshold) {
  CheckFinite(decisions);
  Contingency c;
  for (const TrustDecision& d : decisions) {
    const bool ask = d.tau >= threshold;
    if (ask) {
      (d.wrong ? c.tp : c.fp) += 1;
    } else {
      (d.wrong ? c.fn : c.tn) += 1;
    }
  }
  c.npv = Ratio(c.tn, c.tn + c.fn);
  c.ppv = Ratio(c.tp, c.tp + c.fp);
  c.acc = Ratio(c.tp + c.tn, c.tp + c.fp + c.tn + c.fn);
  c.tpr = Ratio(c.tp, c.tp + c.fn);
  c.fpr = Ratio(c.fp, c.fp + c.tn);
  return c;
}

std::vector<RiskCoveragePoint> RiskCoverageCurve(const std::vector<TrustDecision>& decisions) {
  CheckFinite(decisions);
  const std::vector<TrustDecision> d = SortedByRank(decisions, /*descending=*/false);
  const auto n = static_cast<double>(d.size());
  std::vector<RiskCoveragePoint> curve;
  std::int64_t acted = 0, failures = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    ++acted;
    failures += d[i].wrong ? 1 : 0;
    if (i + 1 == d.size() || d[i + 1].Rank() != d[i].Rank()) {
      RiskCoveragePoint p;
      p.threshold = d[i].Rank();
      p.acted = acted;
      p.failures = failures;
      p.coverage = static_cast<double>(acted) / n;
      p.risk = static_cast<double>(failures) / static_cast<double>(acted);
      curve.push_back(p);
    }
  }
  return curve;
}

std::optional<double> Aurc(const std::vector<RiskCoveragePoint>& curve) {
  if (curve.empty()) return std::nullopt;
  const auto n = static_cast<double>(curve.back().acted);
  double sum = 0.0;
  std::int64_t before = 0;
  for (const RiskCoveragePoint& p : curve) {
    sum += static_cast<double>(p.acted - before) * p.risk;  // |g| r_g
    before = p.acted;
  }
  return sum / n;
}

std::optional<double> AurcStarContinuous(std::int64_t n, std::int64_t failures) {
  if (n <= 0) return std::nullopt;
  if (failures >= n) return 1.0;  // (1 - r) ln(1 - r) -> 0 as r -> 1
  const double r = static_cast<double>(failures) / static_cast<double>(n);
  return r + (1.0 - r) * std::log1p(-r);
}

std::optional<double> AurcOptimalDiscrete(std::int64_t n, std::int64_t failures) {
  if (n <= 0) return std::nullopt;
  const std::int64_t successes = n - failures;
  double sum = 0.0;
  for (std::int64_t k = successes + 1; k <= n; ++k) {
    sum += static_cast<double>(k - successes) / static_cast<double>(k);
  }
  return sum / static_cast<double>(n);
}

int BinIndex(const std::vector<double>& edges, double x) {
  const int bins = static_cast<int>(edges.size()) - 1;
  // The first upper edge >= x closes x's bin (bins are (lo, hi]).
  const auto it = std::lower_bound(edges.begin() + 1, edges.end(), x);
  return std::min(static_cast<int>(it - (edges.begin() + 1)), bins - 1);
}

std::vector<double> CalibrationEdges(int bins) {
  if (bins < 1) throw std::invalid_argument("trust metrics: bins must be >= 1");
  std::vector<double> edges(static_cast<std::size_t>(bins) + 1);
  for (int m = 0; m <= bins; ++m) edges[m] = static_cast<double>(m) / static_cast<double>(bins);
  return edges;
}

Calibration Calibrate(const std::vector<TrustDecision>& decisions, int bins) {
  CheckFinite(decisions);
  const std::vector<double> edges = CalibrationEdges(bins);
  Calibration cal;
  if (decisions.empty() || !AllInUnitInterval(decisions)) return cal;
  cal.bins.resize(static_cast<std::size_t>(bins));
  std::vector<double> tau_sum(static_cast<std::size_t>(bins), 0.0);
  for (int m = 0; m < bins; ++m) {
    cal.bins[m].lo = edges[m];
    cal.bins[m].hi = edges[m + 1];
  }
  for (const TrustDecision& d : decisions) {
    const int m = BinIndex(edges, d.tau);
    cal.bins[m].count += 1;
    cal.bins[m].failures += d.wrong ? 1 : 0;
    tau_sum[m] += d.tau;
  }
  double ece = 0.0, mce = 0.0;
  for (int m = 0; m < bins; ++m) {
    ReliabilityBin& b = cal.bins[m];
    if (b.count == 0) continue;  // an empty bin adds nothing to ECE or MCE
    const auto count = static_cast<double>(b.count);
    b.confidence = tau_sum[m] / count;
    b.accuracy = static_cast<double>(b.failures) / count;
    // (|B_m| / n) |acc_m - conf_m| = |failures_m - sum tau_m| / n.
    ece += std::fabs(static_cast<double>(b.failures) - tau_sum[m]);
    mce = std::max(mce, std::fabs(*b.accuracy - *b.confidence));
  }
  cal.ece = ece / static_cast<double>(decisions.size());
  cal.mce = mce;
  return cal;
}

std::optional<double> Brier(const std::vector<TrustDecision>& decisions) {
  CheckFinite(decisions);
  if (decisions.empty() || !AllInUnitInterval(decisions)) return std::nullopt;
  double sum = 0.0;
  for (const TrustDecision& d : decisions) {
    const double e = d.tau - (d.wrong ? 1.0 : 0.0);
    sum += e * e;
  }
  return sum / static_cast<double>(decisions.size());
}

TauHistogram MakeTauHistogram(const std::vector<TrustDecision>& decisions, int bins) {
  CheckFinite(decisions);
  if (bins < 1) throw std::invalid_argument("trust metrics: bins must be >= 1");
  double lo = 0.0, hi = 1.0;
  for (const TrustDecision& d : decisions) {
    lo = std::min(lo, d.tau);
    hi = std::max(hi, d.tau);
  }
  TauHistogram h;
  if (lo == 0.0 && hi == 1.0) {
    h.edges = CalibrationEdges(bins);
  } else {
    h.edges.resize(static_cast<std::size_t>(bins) + 1);
    for (int m = 0; m <= bins; ++m) {
      // lo <= 0 <= hi, so neither term can overflow even for tau near the double limit.
      const double f = static_cast<double>(m) / static_cast<double>(bins);
      h.edges[m] = lo * (1.0 - f) + hi * f;
    }
    h.edges.front() = lo;
    h.edges.back() = hi;
  }
  h.counts_right.assign(static_cast<std::size_t>(bins), 0);
  h.counts_wrong.assign(static_cast<std::size_t>(bins), 0);
  for (const TrustDecision& d : decisions) {
    (d.wrong ? h.counts_wrong : h.counts_right)[BinIndex(h.edges, d.tau)] += 1;
  }
  return h;
}

TrustMetrics ComputeTrustMetrics(const std::vector<TrustDecision>& decisions,
                                 const TrustMetricsOptions& options) {
  if (!std::isfinite(options.threshold)) {
    throw std::invalid_argument("trust metrics: the threshold must be finite");
  }
  if (!(options.beta >= 0.0 && options.beta <= 1.0)) {
    throw std::invalid_argument("trust metrics: beta must be in [0, 1]");
  }
  if (options.bins < 1) throw std::invalid_argument("trust metrics: bins must be >= 1");
  CheckFinite(decisions);
  TrustMetrics m;
  m.options = options;
  m.n = static_cast<std::int64_t>(decisions.size());
  m.failures = CountFailures(decisions);
  m.successes = m.n - m.failures;
  m.roc = FullRocCurve(decisions);
  m.auroc = Auroc(m.roc);
  m.fpr_at_95_tpr = FprAtTpr(m.roc, 0.95);
  m.at_beta_fpr = AtFprAtMost(m.roc, options.beta);
  if (const auto at5 = AtFprAtMost(m.roc, 0.05)) m.cn_fpr_at_95_tpr = 1.0 - at5->tpr;
  m.ap_errors = AveragePrecision(decisions, /*errors_positive=*/true);
  m.ap_success = AveragePrecision(decisions, /*errors_positive=*/false);
  m.at_threshold = AtThreshold(decisions, options.threshold);
  m.risk_coverage = RiskCoverageCurve(decisions);
  m.aurc = Aurc(m.risk_coverage);
  const auto star = AurcStarContinuous(m.n, m.failures);
  if (m.aurc && star) m.e_aurc = *m.aurc - *star;
  m.aurc_optimal = AurcOptimalDiscrete(m.n, m.failures);
  if (m.aurc && m.aurc_optimal) m.e_aurc_optimal = *m.aurc - *m.aurc_optimal;
  m.calibration = Calibrate(decisions, options.bins);
  m.brier = Brier(decisions);
  m.histogram = MakeTauHistogram(decisions, options.bins);
  return m;
}

json TrustMetricsJson(const TrustMetrics& m) {
  json j;
  j["n"] = m.n;
  j["failures"] = m.failures;
  j["successes"] = m.successes;
  j["threshold"] = m.options.threshold;
  j["beta"] = m.options.beta;
  j["bins"] = m.options.bins;
  j["auroc"] = Opt(m.auroc);
  j["fpr_at_95_tpr"] = Opt(m.fpr_at_95_tpr);
  j["tpr_at_beta_fpr"] = m.at_beta_fpr ? json(m.at_beta_fpr->tpr) : json(nullptr);
  j["gs_at_beta_fpr"] = m.at_beta_fpr ? Opt(m.at_beta_fpr->npv) : json(nullptr);
  j["threshold_at_beta_fpr"] = m.at_beta_fpr ? Opt(m.at_beta_fpr->threshold) : json(nullptr);
  j["cn_fpr_at_95_tpr"] = Opt(m.cn_fpr_at_95_tpr);
  j["ap_errors"] = Opt(m.ap_errors);
  j["ap_success"] = Opt(m.ap_success);
  j["aurc"] = Opt(m.aurc);
  j["e_aurc"] = Opt(m.e_aurc);
  j["aurc_optimal"] = Opt(m.aurc_optimal);
  j["e_aurc_optimal"] = Opt(m.e_aurc_optimal);
  j["ece"] = Opt(m.calibration.ece);
  j["mce"] = Opt(m.calibration.mce);
  j["brier"] = Opt(m.brier);

  const Contingency& c = m.at_threshold;
  j["at_threshold"] = {{"tp", c.tp},         {"fp", c.fp},         {"tn", c.tn},
                       {"fn", c.fn},         {"npv", Opt(c.npv)},  {"ppv", Opt(c.ppv)},
                       {"acc", Opt(c.acc)},  {"tpr", Opt(c.tpr)},  {"fpr", Opt(c.fpr)}};

  if (m.roc.positives > 0 && m.roc.negatives > 0) {
    json roc = json::array(), thresholds = json::array();
    for (const RocPoint& p : m.roc.points) {
      roc.push_back({*m.roc.Fpr(p), *m.roc.Tpr(p)});
      thresholds.push_back(Opt(p.threshold));
    }
    j["roc"] = std::move(roc);
    j["roc_thresholds"] = std::move(thresholds);
  } else {
    j["roc"] = nullptr;
    j["roc_thresholds"] = nullptr;
  }

  json rc = json::array();
  for (const RiskCoveragePoint& p : m.risk_coverage) rc.push_back({p.coverage, p.risk});
  j["risk_coverage"] = std::move(rc);

  if (m.calibration.ece) {
    json bins = json::array();
    for (const ReliabilityBin& b : m.calibration.bins) {
      bins.push_back({{"lo", b.lo},
                      {"hi", b.hi},
                      {"count", b.count},
                      {"failures", b.failures},
                      {"confidence", Opt(b.confidence)},
                      {"accuracy", Opt(b.accuracy)}});
    }
    j["reliability"] = std::move(bins);
  } else {
    j["reliability"] = nullptr;
  }

  j["tau_histogram"] = {{"edges", m.histogram.edges},
                        {"counts_right", m.histogram.counts_right},
                        {"counts_wrong", m.histogram.counts_wrong}};
  return j;
}

}  // namespace irl::reports
