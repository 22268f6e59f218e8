// Failure-prediction ("trust") metrics of grasp decisions (DESIGN.md §6), defined once, as
// /work/shared/reference/trust-metrics-definitions.md (the "proposed" rules) states them.
//
// Convention: each decision has a score tau (higher = riskier; any finite double, a
// probability of failure when it is in [0, 1]) and an outcome `wrong` (1 = the grasp fails).
// Positive = failure = ask: at a threshold t the agent asks iff tau >= t, else it acts.
// P = number of failures, N = number of successes, n = P + N.
//
// Every metric is exact (no sampling, no interpolation) and independent of the order of the
// decisions: equal tau values are always grouped (they enter a curve together). A metric that
// is undefined for the data (one class only, nothing acted on, n = 0, ...) is an empty
// std::optional, written as JSON null; never NaN. A non-finite tau is bad input: the caller
// validates it (runner/input/metrics_csv.h does); these functions throw std::invalid_argument.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::reports {

struct TrustDecision {
  double tau = 0.0;    // predicted risk of failure; higher = riskier
  bool wrong = false;  // outcome: true = the grasp failed (the positive class)
  // The ranking key when it differs from tau: a raw score increasing with tau (e.g. the logit
  // of a sigmoid tau, which a float32 sigmoid saturates to exactly 1 and so ties). The ranking
  // metrics (ROC, AUROC, FPR@95TPR, TPR@beta-FPR, AP, risk-coverage) order by Rank(); the
  // thresholded and calibration ones (AtThreshold, ECE, Brier, the histogram) use tau. The
  // thresholds of the ranking curves are then in score units.
  std::optional<double> score;
  double Rank() const { return score ? *score : tau; }
};

struct TrustMetricsOptions {
  double threshold = 0.5;  // t of the contingency table: ask iff tau >= t (finite)
  double beta = 0.15;      // FPR budget of TPR@beta-FPR and GS-beta, in [0, 1]
  int bins = 10;           // M equal-width calibration bins over [0, 1], >= 1
};

// One point of the ROC curve: ask iff tau >= threshold.
struct RocPoint {
  std::optional<double> threshold;  // a distinct tau value; empty = +inf (ask nobody)
  std::int64_t tp = 0;              // failures asked about
  std::int64_t fp = 0;              // successes asked about
};

// The full ROC curve (sklearn's roc_curve with drop_intermediate=False): (0, 0) at +inf,
// then one point per distinct tau in decreasing order, so tied decisions enter together.
// FPR = fp / N, TPR = tp / P (undefined when N = 0 or P = 0).
struct RocCurve {
  std::int64_t positives = 0;  // P
  std::int64_t negatives = 0;  // N
  std::vector<RocPoint> points;
  std::optional<double> Fpr(const RocPoint& p) const;
  std::optional<double> Tpr(const RocPoint& p) const;
};

RocCurve FullRocCurve(const std::vector<TrustDecision>& decisions);

// An operating point picked on the ROC curve.
struct OperatingPoint {
  std::optional<double> threshold;  // empty = +inf (ask nobody)
  double fpr = 0.0;
  double tpr = 0.0;
  // NPV there = TN / (TN + FN): the grasp success rate among the decisions acted on
  // (GS-beta); empty when every decision is asked about.
  std::optional<double> npv;
};

// AUROC: the trapezoidal area under the full curve, equal to Mann-Whitney
// (#{tau_fail > tau_succ} + 0.5 #{ties}) / (P N). Empty unless P > 0 and N > 0.
std::optional<double> Auroc(const RocCurve& roc);

// FPR@95TPR = min{FPR_k : TPR_k >= 0.95} over the full curve. Empty unless P > 0 and N > 0.
std::optional<double> FprAtTpr(const RocCurve& roc, double min_tpr);

// TPR@beta-FPR: among the points with FPR_k <= beta, the highest TPR, taken at the first
// such point (the lowest FPR); its NPV is GS-beta. Empty unless P > 0 and N > 0.
std::optional<OperatingPoint> AtFprAtMost(const RocCurve& roc, double beta);

// Average precision, no interpolation: AP = sum_k (R_k - R_{k-1}) Prec_k over distinct
// thresholds (ties grouped). errors_positive: failures are the positive class, scored by tau;
// otherwise successes are, scored by -tau. Empty when the positive class is absent.
std::optional<double> AveragePrecision(const std::vector<TrustDecision>& decisions,
                                       bool errors_positive);

// The contingency table at a fixed threshold t (ask iff tau >= t).
struct Contingency {
  std::int64_t tp = 0;  // failures asked about
  std::int64_t fp = 0;  // successes asked about
  std::int64_t tn = 0;  // successes acted on
  std::int64_t fn = 0;  // failures acted on
  std::optional<double> npv;  // TN / (TN + FN); empty when nothing is acted on
  std::optional<double> ppv;  // TP / (TP + FP); empty when nothing is asked
  std::optional<double> acc;  // (TP + TN) / n; empty when n = 0
  std::optional<double> tpr;  // TP / P; empty when P = 0
  std::optional<double> fpr;  // FP / N; empty when N = 0
};

Contingency AtThreshold(const std::vector<TrustDecision>& decisions, double threshold);

// One point of the risk-coverage curve: act on the decisions with tau <= threshold (the
// lowest tau first), one point per distinct tau in increasing order.
struct RiskCoveragePoint {
  double threshold = 0.0;
  std::int64_t acted = 0;     // #(tau <= threshold)
  std::int64_t failures = 0;  // #failures among them
  double coverage = 0.0;      // acted / n
  double risk = 0.0;          // failures / acted (selective risk)
};

std::vector<RiskCoveragePoint> RiskCoverageCurve(const std::vector<TrustDecision>& decisions);

// AURC = sum over tau groups g of (|g| / n) r_g (with no ties: the mean selective risk over
// the n thresholds, Geifman et al. 2019). Empty when n = 0.
std::optional<double> Aurc(const std::vector<RiskCoveragePoint>& curve);

// AURC* = r + (1 - r) ln(1 - r), r = the failure rate, with (1 - r) ln(1 - r) = 0 at r = 1
// (the paper's continuous approximation of the best AURC; E-AURC = AURC - AURC*).
// Empty when n = 0.
std::optional<double> AurcStarContinuous(std::int64_t n, std::int64_t failures);

// The best AURC a ranking can reach (every success acted on before every failure):
// (sum_{k > n-P} (k - (n - P)) / k) / n; E-AURC against it is 0 for a perfect ranking.
// Empty when n = 0.
std::optional<double> AurcOptimalDiscrete(std::int64_t n, std::int64_t failures);

// One calibration bin B_m = ((m-1)/M, m/M], m = 1..M; tau = 0 is put in the first bin.
struct ReliabilityBin {
  double lo = 0.0;  // (m-1)/M, excluded (except 0 for m = 1)
  double hi = 0.0;  // m/M, included
  std::int64_t count = 0;
  std::int64_t failures = 0;
  std::optional<double> confidence;  // mean tau in the bin; empty if the bin is empty
  std::optional<double> accuracy;    // observed failure frequency in the bin; empty if empty
};

// Calibration of tau as a probability of failure: confidence = tau, "accuracy" = wrong
// (Guo et al. 2017 binning with tau = 0 in bin 1).
struct Calibration {
  std::vector<ReliabilityBin> bins;  // empty when undefined (see ece)
  // ECE = sum_m (|B_m| / n) |acc_m - conf_m|; MCE = max over non-empty bins of the same gap.
  // Empty when n = 0 or when some tau lies outside [0, 1] (tau is then not a probability).
  std::optional<double> ece;
  std::optional<double> mce;
};

// Throws std::invalid_argument if bins < 1.
Calibration Calibrate(const std::vector<TrustDecision>& decisions, int bins);

// The 0-based bin of x among edges e_0 < ... < e_M: bin i = (e_i, e_{i+1}], with x <= e_0 in
// bin 0 and x > e_M in bin M-1. edges needs at least two values.
int BinIndex(const std::vector<double>& edges, double x);

// The M + 1 calibration edges m/M, m = 0..M (exactly 0 and 1 at the ends).
std::vector<double> CalibrationEdges(int bins);

// Brier = (1/n) sum (tau - wrong)^2. Empty when n = 0 or some tau is outside [0, 1] (as
// sklearn's brier_score_loss, which rejects such scores).
std::optional<double> Brier(const std::vector<TrustDecision>& decisions);

// A histogram of tau split by outcome, over M equal-width bins of [min(0, min tau),
// max(1, max tau)] (the calibration bins when every tau is in [0, 1]); bins are (lo, hi], the
// lowest edge included in the first bin.
struct TauHistogram {
  std::vector<double> edges;  // M + 1 increasing edges
  std::vector<std::int64_t> counts_right;  // successes per bin
  std::vector<std::int64_t> counts_wrong;  // failures per bin
};

TauHistogram MakeTauHistogram(const std::vector<TrustDecision>& decisions, int bins);

// Everything `irlbench metrics` reports for one set of decisions.
struct TrustMetrics {
  TrustMetricsOptions options;
  std::int64_t n = 0;
  std::int64_t failures = 0;   // P
  std::int64_t successes = 0;  // N
  RocCurve roc;
  std::optional<double> auroc;
  std::optional<double> fpr_at_95_tpr;
  std::optional<OperatingPoint> at_beta_fpr;  // TPR@beta-FPR, GS-beta = its npv
  // 1 - TPR@5%FPR: the fraction of failures acted on when >= 95 % of the successes are, i.e.
  // what ConfidNet / fd-shifts report as "FPR at 95% TPR" (success positive); not ours.
  std::optional<double> cn_fpr_at_95_tpr;
  std::optional<double> ap_errors;   // AveragePrecision(errors_positive = true)
  std::optional<double> ap_success;  // AveragePrecision(errors_positive = false)
  Contingency at_threshold;
  std::vector<RiskCoveragePoint> risk_coverage;
  std::optional<double> aurc;
  std::optional<double> e_aurc;          // AURC - AurcStarContinuous (the paper's E-AURC)
  std::optional<double> aurc_optimal;    // AurcOptimalDiscrete
  std::optional<double> e_aurc_optimal;  // AURC - aurc_optimal (0 for a perfect ranking)
  Calibration calibration;
  std::optional<double> brier;
  TauHistogram histogram;
};

// Throws std::invalid_argument for a non-finite tau or threshold, beta outside [0, 1] or
// bins < 1. n = 0 is allowed: every rate is then empty.
TrustMetrics ComputeTrustMetrics(const std::vector<TrustDecision>& decisions,
                                 const TrustMetricsOptions& options = {});

// The JSON object of `irlbench metrics` and of result.json "metrics.trust.<method>" (keys
// sorted; empty optionals are null):
//   n, failures, successes, threshold, beta, bins,
//   auroc, fpr_at_95_tpr, tpr_at_beta_fpr, gs_at_beta_fpr, threshold_at_beta_fpr (null = ask
//   nobody), cn_fpr_at_95_tpr, ap_errors, ap_success,
//   aurc, e_aurc, aurc_optimal, e_aurc_optimal, ece, mce, brier,
//   at_threshold {tp, fp, tn, fn, npv, ppv, acc, tpr, fpr},
//   roc [[fpr, tpr], ...] and roc_thresholds [null (= +inf), tau, ...] (null when P or N = 0),
//   risk_coverage [[coverage, risk], ...],
//   reliability [{lo, hi, count, failures, confidence, accuracy}, ...] (null when ECE is),
//   tau_histogram {edges, counts_right, counts_wrong}.
nlohmann::json TrustMetricsJson(const TrustMetrics& metrics);

}  // namespace irl::reports
