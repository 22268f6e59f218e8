// The tau histograms of a trust protocol's decisions, good against wrong, every method on the same
// axes (thesis figure 7.2): each method's decisions binned on one set of edges over [0, 1], each
// class as the fraction of its own decisions (the wrong ones are few: counts would hide them), one
// small plot per method with the same x and y ranges, so that methods compare at a glance.
#pragma once

#include <string>
#include <vector>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// tau of good and wrong decisions over `bins` equal bins of [0, 1]: bin i is [i/M, (i+1)/M), the
// last one closed; a tau below 0 counts in the first bin, above 1 in the last; a non-finite tau is
// skipped. fraction_* = count / that class's counted decisions (0 when it has none).
struct ClassHistogram {
  std::vector<double> edges;  // bins + 1, from 0 to 1
  std::vector<int> good, wrong;
  int n_good = 0, n_wrong = 0;
  std::vector<double> fraction_good, fraction_wrong;
};
// Throws std::invalid_argument when bins < 1 or the two vectors differ in size.
ClassHistogram TauClassHistogram(const std::vector<double>& tau, const std::vector<bool>& wrong, int bins);

// div#tau-histograms: per method of trust_protocol.methods, svg#plot-tau-shared-<method> from
// trust_protocol.decisions (tau.<method>, wrong), all with x in [0, 1] and y from 0 to the largest
// fraction of any method's bin. "" when no decision has a tau.
std::string SharedTauHistograms(const Json& trust_protocol, int bins = 20);

}  // namespace irl::reports::html
