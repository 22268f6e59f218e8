// `irlbench compare BASE NEW`: two result folders of the same kind (an episode of `irlbench
// run`, a suite of `irlbench suite` / `merge`, a protocol of `irlbench protocol`) set side by
// side, metric by metric, with a verdict per metric (docs/compare.md).
//
// Entries are matched by name (a suite's entries; an episode is one entry named after its
// scenario; a protocol is one entry "protocol" for its totals plus one per cell, named by its
// labels). Every number or boolean under an entry's "metrics" (nested objects flattened to key
// paths, arrays left out) is compared; its direction and kind come from
// reports/metric_definitions.h, its tolerance from the tolerance file (runner/compare/tolerance.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/metric_definitions.h"
#include "runner/compare/tolerance.h"

namespace irl::runner::compare {

inline constexpr int kCompareSchemaVersion = 1;

enum class Verdict {
  kBetter,
  kWorse,
  kSame,
  kWithinNoise,  // the values differ but the runs' 95 % intervals overlap
  kAdded,        // the metric applies (is present and not null) in NEW only
  kRemoved,      // ... in BASE only
};
const char* VerdictName(Verdict v);  // "better", "worse", "same", "within noise", "added", "removed"

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  std::string method;  // "wilson95" (n trials) or "seeds" (min..max over seeds)
};

struct MetricComparison {
  std::string metric;  // key path under the entry's metrics
  reports::MetricDirection direction = reports::MetricDirection::kExact;
  reports::MetricKind kind = reports::MetricKind::kValue;
  bool defined = true;             // false: DefaultMetricDefinition() was used
  nlohmann::ordered_json base;     // the value (number, bool, string outcome) or null
  nlohmann::ordered_json new_value;
  std::optional<double> delta;     // new - base when both are numbers or booleans (true = 1)
  std::optional<Interval> base_interval, new_interval;
  std::optional<double> base_n, new_n;  // rates: the trials behind them
  Verdict verdict = Verdict::kSame;
  bool regression = false;  // worse beyond tolerance (a failed JUnit case, exit 1)
  std::string rule;         // the rule applied: "exact", "noise", "ignore", "0.02"
  std::string rule_source;  // "default", "metrics.x", "entries.e.x"
  // How bad, for sorting worst first: regressions, then worse, ... (larger = worse).
  int Severity() const;
};

struct EntryComparison {
  std::string name;
  nlohmann::ordered_json labels;  // protocol cells: the cell's labels; else null
  std::string status;             // "changed", "unchanged", "added", "removed"
  std::vector<MetricComparison> metrics;  // in the entries' key order (BASE first)
  int regressions = 0;
};

struct IdentityReport {
  bool identical = true;
  int files_compared = 0;
  std::string first_file;      // relative path of the first differing file, "" if identical
  std::string first_key_path;  // JSON: the first differing key path ("entries[2].metrics.x")
  long long first_byte_offset = -1;  // recordings (and JSON equal in value): first differing byte
  std::string message;         // one line: what differs where
};

struct Comparison {
  std::string kind;  // "episode", "suite", "protocol"
  std::string name;  // scenario / suite / protocol name
  std::string base_dir, new_dir;
  std::string base_outcome, new_outcome;
  std::string tolerance_file;  // "" = none
  std::vector<EntryComparison> entries;  // BASE's order, then NEW's added ones
  std::vector<std::string> added, removed, changed;
  std::optional<IdentityReport> identity;
  int metrics_compared = 0, better = 0, worse = 0, same = 0, within_noise = 0, regressions = 0;
  bool regressed() const { return regressions > 0 || (identity && !identity->identical); }
};

struct CompareOptions {
  std::string base_dir, new_dir;
  Tolerances tolerances;
  bool expect_identical = false;
};

// Reads both folders and compares them. Throws InputError naming the file (and key) for bad
// input: a missing or unreadable result.json, an unknown kind, different kinds, different suite
// or protocol names, duplicate entry names.
Comparison Compare(const CompareOptions& options);

// The 95 % Wilson score interval of k = p * n successes in n trials (n > 0).
Interval WilsonInterval(double p, double n);

// Byte-identity of every result.json and *.rec under both folders (identity mode).
IdentityReport CheckIdentical(const std::string& base_dir, const std::string& new_dir);

// The first differing key path of two JSON values ("" if equal), e.g. "entries[2].metrics.x".
std::string FirstDifferingKeyPath(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b);

// Outputs (compare_output.cc, compare_html.cc): compare.json (2-space indent, newline at the
// end; no wall clock), junit.xml, compare.html and the terminal summary.
std::string CompareJson(const Comparison& c);
std::string CompareJunitXml(const Comparison& c);
std::string CompareHtml(const Comparison& c);
std::string CompareSummary(const Comparison& c, int max_lines = 15);

// Entries' metric comparisons sorted worst first (severity, then |delta|, then name): the
// order of the HTML table and of the summary.
std::vector<std::pair<const EntryComparison*, const MetricComparison*>> WorstFirst(const Comparison& c);

}  // namespace irl::runner::compare
