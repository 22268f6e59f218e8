#include <cmath>
#include <cstdint>
#include <string>

#include "reports/metric_definitions.h"
#include "runner/compare/tolerance.h"
#include "runner/input/json_reader.h"

namespace irl::runner::compare {
namespace {

// A metric name or pattern: key-path segments of [A-Za-z0-9_-] or "*", joined by dots.
bool ValidMetricName(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  bool previous_dot = false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '.') {
      if (previous_dot) return false;
      previous_dot = true;
      continue;
    }
    previous_dot = false;
    const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                      c == '-';
    if (c == '*') {
      // "*" must be a whole segment.
      const bool starts = i == 0 || name[i - 1] == '.';
      const bool ends = i + 1 == name.size() || name[i + 1] == '.';
      if (!starts || !ends) return false;
    } else if (!word) {
      return false;
    }
  }
  return true;
}

ToleranceRule ReadRule(const JsonReader& r) {
  ToleranceRule rule;
  rule.source = r.path();
  const Json& v = r.json();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "exact") {
      rule.type = ToleranceRule::Type::kExact;
    } else if (s == "noise" || s == "within noise") {
      rule.type = ToleranceRule::Type::kNoise;
    } else if (s == "ignore") {
      rule.type = ToleranceRule::Type::kIgnore;
    } else {
      r.Fail("found \"" + EscapeInvalidUtf8(s) + "\"; expected \"exact\", \"noise\", \"ignore\" or a number" +
             DidYouMean(s, {"exact", "noise", "ignore"}));
    }
    return rule;
  }
  if (v.is_number() && !v.is_boolean()) {
    const double t = v.get<double>();
    if (!std::isfinite(t)) r.Fail("found a non-finite number; expected a finite tolerance");
    rule.type = ToleranceRule::Type::kAbsolute;
    rule.allowed = std::fabs(t);
    return rule;
  }
  r.Fail("found " + DescribeJson(v) + "; expected \"exact\", \"noise\", \"ignore\" or a number (the largest " +
         "tolerated worsening, e.g. -0.02)");
}

std::map<std::string, ToleranceRule> ReadRules(const JsonReader& r) {
  if (!r.json().is_object()) r.Fail("found " + DescribeJson(r.json()) + "; expected an object of metric -> rule");
  std::map<std::string, ToleranceRule> rules;
  for (const std::string& name : r.Keys()) {
    const JsonReader child = r.At(name);
    if (!ValidMetricName(name)) {
      child.Fail("not a metric key path (segments of letters, digits, _ or -, or a whole-segment *, joined by .)");
    }
    rules[name] = ReadRule(child);
  }
  return rules;
}

}  // namespace

Tolerances ReadTolerances(const std::string& file) {
  const Json root = ParseJsonText(ReadTextFile(file), file);
  const JsonReader r(root, file, "");
  if (!root.is_object()) r.Fail("the top level is " + JsonTypeName(root) + "; expected a JSON object");
  r.ExpectObject({"schema_version", "description", "metrics", "entries"});
  if (const auto v = r.Find("schema_version")) {
    const std::int64_t version = v->Integer(1, 1, "1 (the only tolerance file version)");
    (void)version;
  }
  if (const auto d = r.Find("description")) d->String();
  Tolerances t;
  t.file = file;
  if (const auto m = r.Find("metrics")) t.metrics = ReadRules(*m);
  if (const auto e = r.Find("entries")) {
    if (!e->json().is_object()) e->Fail("found " + DescribeJson(e->json()) + "; expected an object of entry -> rules");
    for (const std::string& name : e->Keys()) {
      if (name.empty()) e->At(name).Fail("an entry name must not be empty");
      t.entries[name] = ReadRules(e->At(name));
    }
  }
  return t;
}

namespace {

// The rule of `metric` in rules: its exact name, else the first matching pattern (map order).
const ToleranceRule* Lookup(const std::map<std::string, ToleranceRule>& rules, const std::string& metric) {
  const auto it = rules.find(metric);
  if (it != rules.end()) return &it->second;
  for (const auto& [pattern, rule] : rules) {
    if (reports::MetricPathMatches(pattern, metric)) return &rule;
  }
  return nullptr;
}

}  // namespace

ToleranceRule FindTolerance(const Tolerances& t, const std::string& entry, const std::string& metric) {
  const auto e = t.entries.find(entry);
  if (e != t.entries.end()) {
    if (const ToleranceRule* r = Lookup(e->second, metric)) return *r;
  }
  if (const ToleranceRule* r = Lookup(t.metrics, metric)) return *r;
  ToleranceRule d;
  d.source = "default";
  return d;
}

std::string DescribeRule(const ToleranceRule& r) {
  switch (r.type) {
    case ToleranceRule::Type::kDefault:
      return "default";
    case ToleranceRule::Type::kExact:
      return "exact";
    case ToleranceRule::Type::kNoise:
      return "noise";
    case ToleranceRule::Type::kIgnore:
      return "ignore";
    case ToleranceRule::Type::kAbsolute:
      return FormatNumber(r.allowed);
  }
  return "default";
}

}  // namespace irl::runner::compare
