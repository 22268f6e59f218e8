// The region-level grasp metric (DESIGN.md §6), defined once.
//
// A grasp is "in the authorised area" when, after closing and lifting 5 cm, the object is
// held and every finger-pad contact with it (from the start of the grasp to its end) lies on
// an authorised part. "Prohibited contact": any finger-pad contact on a prohibited part.
// Parts neither authorised nor prohibited (no information) break the first, not the second.
// These make the strict rule (in the authorised area, no prohibited contact), on which the
// targets are set. The thesis's rule (4.3.3: "caught by the authorised area") judges the end
// only: the object is held and the pads touch it, at the end, on authorised parts only; a pad
// that brushed another part on the way does not count.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace irl::reports {

struct GraspObservation {
  bool held = false;                     // ground truth: lifted and between the pads
  std::set<std::string> parts_touched;   // parts any pad touched during the grasp
  std::set<std::string> final_parts;     // parts a pad touches at the end (held or not)
  std::set<std::string> authorised;
  std::set<std::string> prohibited;
};

struct GraspOutcome {
  bool held = false;
  bool authorised_only = false;  // every pad contact on an authorised part (and some contact)
  bool prohibited_contact = false;
  bool in_authorised_area = false;  // held && authorised_only
  bool caught_by_authorised = false;  // the thesis's rule: held && final_parts, all authorised
};

GraspOutcome EvaluateGrasp(const GraspObservation& g);

// Rates over grasp attempts; nullopt when there were none (reported as JSON null).
struct GraspRates {
  int attempts = 0;
  std::optional<double> in_authorised_rate;
  std::optional<double> prohibited_contact_rate;
};

GraspRates Rates(const std::vector<GraspOutcome>& outcomes);

}  // namespace irl::reports
