// The direction and kind of every metric irlbench reports (DESIGN.md §6), declared once, so that
// a comparison of two runs (`irlbench compare`) knows what "better" means for each of them.
//
// A metric is named by its key path inside a result's "metrics" object (or a protocol cell):
// "questions_asked", "questions_by_type.unknown_object", "trust.trustnet.auroc". A definition's
// name may hold "*" for one whole path segment ("trust.*.auroc"). Metrics without a definition
// get DefaultMetricDefinition(): exact for integers, booleans and other numbers, a rate (compared
// within noise) for a number in [0, 1] whose last segment ends in "_rate".
#pragma once

#include <string>
#include <vector>

namespace irl::reports {

enum class MetricDirection {
  kHigherBetter,
  kLowerBetter,
  kExact,  // no better or worse: any change is a difference (e.g. a scenario's oracle minimum)
};

enum class MetricKind {
  kCount,    // a non-negative integer
  kRate,     // a proportion in [0, 1] of `denominator` trials
  kBool,     // true / false (true = 1)
  kValue,    // a real number with a unit (metres, seconds, a loss)
  kScore,    // a real-valued score in [0, 1] that is not a proportion of trials (AUROC, ECE)
  kOutcome,  // "passed" > "failed" > "error" (an episode's or suite entry's outcome)
};

struct MetricDefinition {
  std::string name;  // key path, "*" = any one segment
  MetricDirection direction = MetricDirection::kExact;
  MetricKind kind = MetricKind::kValue;
  // kRate: the keys of the number of trials n, looked up in the same object as the metric, first
  // found wins (e.g. {"n", "grasp_attempts"}). Empty: no interval can be computed.
  std::vector<std::string> denominator;
  std::string meaning;  // one line for people, with the unit
};

// Every definition, in a fixed order (headline keys first).
const std::vector<MetricDefinition>& MetricDefinitions();

// The definition of a metric path: an exact name first, then the first pattern that matches,
// else nullptr.
const MetricDefinition* FindMetricDefinition(const std::string& path);

// The definition used for a metric with no entry in the table; is_integer / is_bool / value
// describe the value seen (of either run).
MetricDefinition DefaultMetricDefinition(const std::string& path, bool is_bool, bool is_integer, double value);

// True when a pattern ("trust.*.auroc", "*" = one segment) matches a metric path.
bool MetricPathMatches(const std::string& pattern, const std::string& path);

const char* DirectionName(MetricDirection d);  // "higher_better", "lower_better", "exact"
const char* KindName(MetricKind k);            // "count", "rate", "bool", "value", "score", "outcome"

}  // namespace irl::reports
