#include "agent/learning/preference_agreement.h"

#include <cstddef>
#include <stdexcept>

namespace irl::agent::learning {

PreferenceAgreement ComparePreference(const GraspMap& g, const ShapeImage& shape, const LabelMap& labels,
                                      double min_score) {
  const std::size_t n = static_cast<std::size_t>(shape.size) * static_cast<std::size_t>(shape.size);
  if (g.size != shape.size || labels.size != shape.size || g.values.size() != n || labels.labels.size() != n ||
      shape.pixels.size() != n) {
    throw std::invalid_argument("ComparePreference: the map, the shape and the labels differ in size");
  }
  PreferenceAgreement a;
  double sum_a = 0.0, sum_p = 0.0;
  std::size_t best = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (labels.labels[i] == 1) {
      sum_a += g.values[i];
      ++a.authorised_px;
    } else if (labels.labels[i] == -1) {
      sum_p += g.values[i];
      ++a.prohibited_px;
    }
    if (shape.pixels[i] != 0 && (best == n || g.values[i] > g.values[best])) best = i;
  }
  if (a.authorised_px == 0) return a;  // nothing authorised to agree with
  a.authorised_mean = sum_a / a.authorised_px;
  if (a.prohibited_px > 0) {
    a.prohibited_mean = sum_p / a.prohibited_px;
    a.score = 0.5 * (a.authorised_mean - a.prohibited_mean);
  } else {
    a.score = a.authorised_mean;
  }
  a.argmax_authorised = best < n && labels.labels[best] == 1;
  a.agrees = a.score >= min_score && a.argmax_authorised;
  return a;
}

}  // namespace irl::agent::learning
