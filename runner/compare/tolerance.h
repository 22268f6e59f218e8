// Tolerances of `irlbench compare`: how much a metric may worsen before it counts as a
// regression. File format (docs/compare.md):
//
//   {
//     "schema_version": 1,                       // optional, must be 1
//     "metrics": {"questions_asked": "exact", "grasp_in_authorised_rate": -0.02,
//                 "trust.*.auroc": 0.05, "sim_time_s": "ignore"},
//     "entries": {"pick_cup_by_body": {"grasp_attempts": 1}}
//   }
//
// A rule is "exact" (any worsening regresses), "noise" (a rate regresses only when the 95 %
// intervals of both runs do not overlap), "ignore" (shown, never a regression) or a number t
// (a worsening of at most |t| in the metric's unit is tolerated; the sign is for people, the
// metric's direction says what worse is). Metric names are key paths, "*" = one segment.
#pragma once

#include <map>
#include <string>

namespace irl::runner::compare {

struct ToleranceRule {
  enum class Type { kDefault, kExact, kNoise, kIgnore, kAbsolute };
  Type type = Type::kDefault;
  double allowed = 0.0;  // kAbsolute: the largest tolerated worsening (>= 0), metric's unit
  std::string source;    // where it came from: "default", "metrics.x", "entries.e.x"
};

struct Tolerances {
  std::string file;  // "" = no file (defaults only)
  std::map<std::string, ToleranceRule> metrics;                         // name or pattern -> rule
  std::map<std::string, std::map<std::string, ToleranceRule>> entries;  // entry -> metric -> rule
};

// Reads a tolerance file. Throws InputError(file, key path, what was expected) on anything
// but the format above (unknown keys, wrong types, a non-finite number).
Tolerances ReadTolerances(const std::string& file);

// The rule for one metric of one entry: entries[entry][exact name], entries[entry][first
// matching pattern], metrics[exact name], metrics[first matching pattern], else kDefault.
ToleranceRule FindTolerance(const Tolerances& t, const std::string& entry, const std::string& metric);

// "exact", "noise", "ignore", "0.02", "default" for compare.json and messages.
std::string DescribeRule(const ToleranceRule& r);

}  // namespace irl::runner::compare
