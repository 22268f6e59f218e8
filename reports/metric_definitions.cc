#include "reports/metric_definitions.h"

#include <cstddef>

namespace irl::reports {
namespace {

using D = MetricDirection;
using K = MetricKind;

// Grasp rates are over grasp attempts: a protocol cell's "n", an episode's "grasp_attempts".
const std::vector<std::string> kGraspTrials = {"n", "grasp_attempts"};

std::vector<MetricDefinition> BuildTable() {
  std::vector<MetricDefinition> t = {
      // --- headline keys (DESIGN.md §6), episodes, suite entries, protocols --------------
      {"outcome", D::kHigherBetter, K::kOutcome, {}, "passed > failed > error"},
      {"success", D::kHigherBetter, K::kBool, {}, "the task succeeded and every threshold that defines success held"},
      {"questions_asked", D::kLowerBetter, K::kCount, {}, "questions the agent asked (all types)"},
      {"questions_oracle_min", D::kExact, K::kCount, {}, "fewest questions the scenario's unknowns require"},
      {"grasp_attempts", D::kLowerBetter, K::kCount, {}, "grasps closed and lifted"},
      {"grasp_in_authorised_rate", D::kHigherBetter, K::kRate, kGraspTrials,
       "held with every finger-pad contact on an authorised part, per grasp attempt"},
      {"prohibited_contact_rate", D::kLowerBetter, K::kRate, kGraspTrials,
       "any finger-pad contact on a prohibited part, per grasp attempt"},
      {"caught_by_authorised_rate", D::kHigherBetter, K::kRate, kGraspTrials,
       "the thesis's rule: held, the pads touching it at the end on authorised parts only, per grasp attempt"},
      {"handover_max_error_m", D::kLowerBetter, K::kValue, {}, "largest hand-over position error, m"},
      {"physics_warnings", D::kLowerBetter, K::kCount, {}, "MuJoCo warnings (contact buffer, instability)"},
      {"sim_time_s", D::kLowerBetter, K::kValue, {}, "simulated time until the episode ended, s"},
      {"ticks", D::kLowerBetter, K::kCount, {}, "control ticks until the episode ended"},
      {"questions_by_type.*", D::kLowerBetter, K::kCount, {}, "questions asked of one impasse type"},
      {"questions_oracle_min_by_type.*", D::kExact, K::kCount, {}, "fewest questions of one type"},
      {"requests", D::kExact, K::kCount, {}, "operator requests in the script"},
      {"requests_achieved", D::kHigherBetter, K::kCount, {}, "operator requests the agent achieved"},
      {"trainings", D::kLowerBetter, K::kCount, {}, "grasp lessons the agent trained an affordance network on"},
      {"trainings_saved", D::kHigherBetter, K::kCount, {}, "grasp lessons that reused a known person's network"},
      // --- the people's scripted mistakes and their repair (runner/episode/repair_grading.h) -------
      {"mistakes_injected", D::kExact, K::kCount, {}, "mistakes the script makes the people make (wrong part, wrong word, stop)"},
      {"mistakes_repaired", D::kHigherBetter, K::kCount, {},
       "mistakes repaired, judged from the world and the robot's behaviour (grasps, hand-overs, the arm at rest)"},
      {"wrong_knowledge_at_end", D::kLowerBetter, K::kCount, {},
       "mistakes whose wrong lesson still shows at the end (or is never checked by a later grasp or request)"},
      {"stop_halt_max_s", D::kLowerBetter, K::kValue, {}, "longest time from a spoken \"stop\" to the arm at rest, simulated s"},
      // --- act-or-ask decisions of an interaction episode (runner/episode/decision_log.h) ---------
      {"trust_decisions", D::kExact, K::kCount, {}, "act-or-ask decisions taken"},
      {"trust_asked", D::kExact, K::kCount, {}, "decisions that asked"},
      {"trust_missed_alarms", D::kLowerBetter, K::kCount, {}, "acted and the grasp was wrong (FN)"},
      {"trust_false_alarms", D::kLowerBetter, K::kCount, {}, "asked though the grasp was right (FP)"},
      {"trust_npv", D::kHigherBetter, K::kScore, {}, "TN / (TN + FN) of the decisions as taken"},
      {"trust_missed_alarms_last_block", D::kLowerBetter, K::kCount, {}, "FN in the last block of decisions"},
      {"trust_questions_first_block", D::kExact, K::kCount, {}, "questions in the first block"},
      {"trust_questions_last_block", D::kLowerBetter, K::kCount, {}, "questions in the last block"},
      // --- protocol cells (runner/protocols/protocol.cc) --------------------------------------------
      {"n", D::kExact, K::kCount, {}, "grasps evaluated in the cell"},
      {"grasps_in_authorised", D::kHigherBetter, K::kCount, {}, "grasps in the authorised area"},
      {"prohibited_contacts", D::kLowerBetter, K::kCount, {}, "grasps touching a prohibited part"},
      {"caught_by_authorised", D::kHigherBetter, K::kCount, {}, "grasps caught by the authorised area (the thesis's rule)"},
      {"seed_rate_mean", D::kHigherBetter, K::kScore, {}, "mean over training seeds of the seeds' grasp_in_authorised_rate"},
      {"seed_rate_min", D::kHigherBetter, K::kScore, {}, "lowest training seed's grasp_in_authorised_rate"},
      {"seed_rate_max", D::kHigherBetter, K::kScore, {}, "highest training seed's grasp_in_authorised_rate"},
      {"calibration_views", D::kExact, K::kCount, {}, "calibration views of a trust cell"},
      {"calibration_wrong", D::kExact, K::kCount, {}, "wrong grasps among the calibration views"},
      {"gestures_shown", D::kExact, K::kCount, {}, "pointing gestures the operator showed"},
      {"gestures_detected", D::kHigherBetter, K::kCount, {}, "pointing gestures the agent detected"},
      {"training_loss_first_epoch", D::kLowerBetter, K::kValue, {}, "mean training loss, first epoch"},
      {"training_loss_last_epoch", D::kLowerBetter, K::kValue, {}, "mean training loss, last epoch"},
      {"subsets.*.decisions", D::kExact, K::kCount, {}, "decisions of one evaluation subset"},
      {"subsets.*.wrong", D::kExact, K::kCount, {}, "wrong grasps of one evaluation subset"},
  };
  // --- failure-prediction metrics per trust method (reports/trust_metrics.h) ------------
  const std::vector<MetricDefinition> trust = {
      {"n", D::kExact, K::kCount, {}, "decisions"},
      {"failures", D::kExact, K::kCount, {}, "decisions whose grasp was wrong"},
      {"successes", D::kExact, K::kCount, {}, "decisions whose grasp was right"},
      {"threshold", D::kExact, K::kValue, {}, "tau threshold of the contingency table"},
      {"beta", D::kExact, K::kValue, {}, "false-positive-rate budget"},
      {"bins", D::kExact, K::kCount, {}, "calibration bins"},
      {"auroc", D::kHigherBetter, K::kScore, {}, "area under the ROC curve"},
      {"auroc_by_subset.*", D::kHigherBetter, K::kScore, {}, "AUROC on one evaluation subset"},
      {"fpr_at_95_tpr", D::kLowerBetter, K::kScore, {}, "false-positive rate at 95 % TPR"},
      {"tpr_at_beta_fpr", D::kHigherBetter, K::kScore, {}, "true-positive rate at beta FPR"},
      {"gs_at_beta_fpr", D::kHigherBetter, K::kScore, {}, "guaranteed success (NPV) at beta FPR"},
      {"threshold_at_beta_fpr", D::kExact, K::kValue, {}, "tau threshold reaching beta FPR"},
      {"cn_fpr_at_95_tpr", D::kLowerBetter, K::kScore, {}, "class-normalised FPR at 95 % TPR"},
      {"ap_errors", D::kHigherBetter, K::kScore, {}, "average precision, wrong = positive"},
      {"ap_success", D::kHigherBetter, K::kScore, {}, "average precision, right = positive"},
      {"aurc", D::kLowerBetter, K::kScore, {}, "area under the risk-coverage curve"},
      {"e_aurc", D::kLowerBetter, K::kScore, {}, "excess AURC over the optimal ranking"},
      {"aurc_optimal", D::kExact, K::kScore, {}, "AURC of the optimal ranking"},
      {"e_aurc_optimal", D::kExact, K::kScore, {}, "excess AURC of the optimal ranking"},
      {"ece", D::kLowerBetter, K::kScore, {}, "expected calibration error"},
      {"mce", D::kLowerBetter, K::kScore, {}, "maximum calibration error"},
      {"brier", D::kLowerBetter, K::kScore, {}, "Brier score"},
      {"at_threshold.tp", D::kHigherBetter, K::kCount, {}, "asked and the grasp was wrong"},
      {"at_threshold.fp", D::kLowerBetter, K::kCount, {}, "asked though the grasp was right"},
      {"at_threshold.tn", D::kHigherBetter, K::kCount, {}, "acted and the grasp was right"},
      {"at_threshold.fn", D::kLowerBetter, K::kCount, {}, "acted and the grasp was wrong"},
      {"at_threshold.npv", D::kHigherBetter, K::kScore, {}, "TN / (TN + FN)"},
      {"at_threshold.ppv", D::kHigherBetter, K::kScore, {}, "TP / (TP + FP)"},
      {"at_threshold.acc", D::kHigherBetter, K::kScore, {}, "(TP + TN) / n"},
      {"at_threshold.tpr", D::kHigherBetter, K::kScore, {}, "TP / (TP + FN)"},
      {"at_threshold.fpr", D::kLowerBetter, K::kScore, {}, "FP / (FP + TN)"},
  };
  for (MetricDefinition d : trust) {
    d.name = "trust.*." + d.name;
    t.push_back(std::move(d));
  }
  return t;
}

std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

const std::vector<MetricDefinition>& MetricDefinitions() {
  static const std::vector<MetricDefinition> table = BuildTable();
  return table;
}

bool MetricPathMatches(const std::string& pattern, const std::string& path) {
  if (pattern == path) return true;
  if (pattern.find('*') == std::string::npos) return false;
  const std::vector<std::string> p = Split(pattern), s = Split(path);
  if (p.size() != s.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != "*" && p[i] != s[i]) return false;
  }
  return true;
}

const MetricDefinition* FindMetricDefinition(const std::string& path) {
  for (const MetricDefinition& d : MetricDefinitions()) {
    if (d.name == path) return &d;
  }
  for (const MetricDefinition& d : MetricDefinitions()) {
    if (MetricPathMatches(d.name, path)) return &d;
  }
  return nullptr;
}

MetricDefinition DefaultMetricDefinition(const std::string& path, bool is_bool, bool is_integer, double value) {
  MetricDefinition d;
  d.name = path;
  d.direction = MetricDirection::kExact;
  const std::string last = Split(path).back();
  if (is_bool) {
    d.kind = MetricKind::kBool;
  } else if (is_integer) {
    d.kind = MetricKind::kCount;
  } else if (EndsWith(last, "_rate") && value >= 0.0 && value <= 1.0) {
    d.kind = MetricKind::kRate;
    d.denominator = kGraspTrials;
  } else {
    d.kind = MetricKind::kValue;
  }
  d.meaning = "(no definition: exact)";
  return d;
}

const char* DirectionName(MetricDirection d) {
  switch (d) {
    case MetricDirection::kHigherBetter:
      return "higher_better";
    case MetricDirection::kLowerBetter:
      return "lower_better";
    case MetricDirection::kExact:
      return "exact";
  }
  return "exact";
}

const char* KindName(MetricKind k) {
  switch (k) {
    case MetricKind::kCount:
      return "count";
    case MetricKind::kRate:
      return "rate";
    case MetricKind::kBool:
      return "bool";
    case MetricKind::kValue:
      return "value";
    case MetricKind::kScore:
      return "score";
    case MetricKind::kOutcome:
      return "outcome";
  }
  return "value";
}

}  // namespace irl::reports
