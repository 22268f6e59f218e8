// The trust metrics of a result, per failure-prediction method (episode and protocol pages).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// The points (false-positive rate, true-positive rate) of a ROC given as [[fpr, tpr], ...],
// [{fpr, tpr}, ...] or {fpr: [...], tpr: [...]}; what is not a number is skipped.
std::vector<std::pair<double, double>> RocPoints(const Json& roc);

// section#s-trust: table#trust (every scalar of a method, and "key.sub" for an object of
// scalars such as at_threshold), svg#plot-roc (every method with a ROC),
// svg#plot-tau-<method> (tau_histogram: {edges, counts} or {edges, counts_<name>...}) and
// svg#plot-reliability-<method> (reliability: [{confidence, accuracy, count}] or arrays).
// trust: {method: {...}}, the keys of `irlbench metrics`. Empty when there is none.
std::string TrustSection(const Json& trust);

}  // namespace irl::reports::html
