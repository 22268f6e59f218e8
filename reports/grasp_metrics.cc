#include "reports/grasp_metrics.h"

namespace irl::reports {

GraspOutcome EvaluateGrasp(const GraspObservation& g) {
  GraspOutcome o;
  o.held = g.held;
  bool all_authorised = !g.parts_touched.empty();
  for (const std::string& part : g.parts_touched) {
    if (!g.authorised.count(part)) all_authorised = false;
    if (g.prohibited.count(part)) o.prohibited_contact = true;
  }
  o.authorised_only = all_authorised;
  o.in_authorised_area = o.held && o.authorised_only;
  bool final_authorised = !g.final_parts.empty();
  for (const std::string& part : g.final_parts) final_authorised = final_authorised && g.authorised.count(part) > 0;
  o.caught_by_authorised = o.held && final_authorised;
  return o;
}

GraspRates Rates(const std::vector<GraspOutcome>& outcomes) {
  GraspRates r;
  r.attempts = static_cast<int>(outcomes.size());
  if (outcomes.empty()) return r;
  int in_area = 0, prohibited = 0;
  for (const GraspOutcome& o : outcomes) {
    in_area += o.in_authorised_area ? 1 : 0;
    prohibited += o.prohibited_contact ? 1 : 0;
  }
  r.in_authorised_rate = static_cast<double>(in_area) / r.attempts;
  r.prohibited_contact_rate = static_cast<double>(prohibited) / r.attempts;
  return r;
}

}  // namespace irl::reports
