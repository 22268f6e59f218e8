// compare.json, junit.xml and the terminal summary of `irlbench compare`.
#include <cstdio>
#include <string>

#include "reports/junit.h"
#include "runner/compare/compare.h"
#include "runner/input/json_reader.h"

namespace irl::runner::compare {
namespace {

Json IntervalJson(const std::optional<Interval>& i) {
  if (!i) return nullptr;
  return Json{{"lo", i->lo}, {"hi", i->hi}, {"method", i->method}};
}

Json OptNumber(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json Strings(const std::vector<std::string>& v) {
  Json a = Json::array();
  for (const std::string& s : v) a.push_back(s);
  return a;
}

// A value for people: 0.625, true, "passed", null.
std::string Text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "n/a";
  if (v.is_number_float()) return FormatNumber(v.get<double>());
  return v.dump();
}

std::string Signed(double d) {
  char b[48];
  std::snprintf(b, sizeof b, "%+.6g", d);
  return b;
}

std::string CaseMessage(const EntryComparison& e, const MetricComparison& m) {
  std::string s = e.name + " " + m.metric + ": " + Text(m.base) + " -> " + Text(m.new_value);
  if (m.delta) s += " (" + Signed(*m.delta) + ")";
  s += std::string(", ") + VerdictName(m.verdict) + " (" + reports::DirectionName(m.direction) + ", rule " + m.rule + ")";
  return s;
}

}  // namespace

std::string CompareJson(const Comparison& c) {
  Json entries = Json::array();
  for (const EntryComparison& e : c.entries) {
    Json metrics = Json::array();
    for (const MetricComparison& m : e.metrics) {
      metrics.push_back({{"metric", m.metric},
                         {"direction", reports::DirectionName(m.direction)},
                         {"kind", reports::KindName(m.kind)},
                         {"defined", m.defined},
                         {"base", m.base},
                         {"new", m.new_value},
                         {"delta", OptNumber(m.delta)},
                         {"base_n", OptNumber(m.base_n)},
                         {"new_n", OptNumber(m.new_n)},
                         {"base_interval", IntervalJson(m.base_interval)},
                         {"new_interval", IntervalJson(m.new_interval)},
                         {"verdict", VerdictName(m.verdict)},
                         {"regression", m.regression},
                         {"rule", m.rule},
                         {"rule_source", m.rule_source}});
    }
    entries.push_back({{"name", e.name},
                       {"labels", e.labels},
                       {"status", e.status},
                       {"regressions", e.regressions},
                       {"metrics", metrics}});
  }
  Json identity = nullptr;
  if (c.identity) {
    const IdentityReport& r = *c.identity;
    identity = {{"identical", r.identical},
                {"files_compared", r.files_compared},
                {"first_file", r.first_file.empty() ? Json(nullptr) : Json(r.first_file)},
                {"first_key_path", r.first_key_path.empty() ? Json(nullptr) : Json(r.first_key_path)},
                {"first_byte_offset", r.first_byte_offset >= 0 ? Json(r.first_byte_offset) : Json(nullptr)},
                {"message", r.message}};
  }
  const Json j = {
      {"schema_version", kCompareSchemaVersion},
      {"kind", "compare"},
      {"compared_kind", c.kind},
      {"name", c.name},
      {"base", {{"dir", c.base_dir}, {"outcome", c.base_outcome}}},
      {"new", {{"dir", c.new_dir}, {"outcome", c.new_outcome}}},
      {"tolerance_file", c.tolerance_file.empty() ? Json(nullptr) : Json(c.tolerance_file)},
      {"outcome", c.regressed() ? "regressed" : "passed"},
      {"totals",
       {{"entries", c.entries.size()},
        {"added", c.added.size()},
        {"removed", c.removed.size()},
        {"changed", c.changed.size()},
        {"metrics", c.metrics_compared},
        {"better", c.better},
        {"worse", c.worse},
        {"same", c.same},
        {"within_noise", c.within_noise},
        {"regressions", c.regressions}}},
      {"added", Strings(c.added)},
      {"removed", Strings(c.removed)},
      {"changed", Strings(c.changed)},
      {"identity", identity},
      {"entries", entries},
  };
  return j.dump(2) + "\n";
}

std::string CompareJunitXml(const Comparison& c) {
  using reports::JunitCase;
  reports::JunitSuite suite;
  suite.name = "compare." + c.name;
  for (const EntryComparison& e : c.entries) {
    const std::string classname = c.name + "." + e.name;
    if (e.status == "added" || e.status == "removed") {
      JunitCase k;
      k.classname = classname;
      k.name = "entry";
      k.message = e.name + ": " + e.status;
      suite.cases.push_back(std::move(k));  // reported, not a failure (docs/compare.md)
      continue;
    }
    for (const MetricComparison& m : e.metrics) {
      JunitCase k;
      k.classname = classname;
      k.name = m.metric;
      if (m.regression) {
        k.status = JunitCase::Status::kFailure;
        k.type = "regression";
        k.message = CaseMessage(e, m);
      }
      suite.cases.push_back(std::move(k));
    }
  }
  if (c.identity) {
    JunitCase k;
    k.classname = c.name + ".identity";
    k.name = "byte_identical";
    if (!c.identity->identical) {
      k.status = JunitCase::Status::kFailure;
      k.type = "not_identical";
      k.message = c.identity->message;
    }
    suite.cases.push_back(std::move(k));
  }
  return reports::WriteJunitXml(suite);
}

std::string CompareSummary(const Comparison& c, int max_lines) {
  std::string s = "compare " + c.kind + " `" + c.name + "`: BASE " + c.base_dir + " (" + c.base_outcome + "), NEW " +
                  c.new_dir + " (" + c.new_outcome + ")\n";
  int shown = 0, hidden = 0;
  for (const auto& [e, m] : WorstFirst(c)) {
    if (m->verdict == Verdict::kSame) continue;
    if (shown >= max_lines) {
      ++hidden;
      continue;
    }
    ++shown;
    s += std::string("  ") + (m->regression ? "REGRESSED " : "          ") + CaseMessage(*e, *m) + "\n";
  }
  if (hidden > 0) s += "  ... and " + std::to_string(hidden) + " more difference(s) in compare.json\n";
  for (const std::string& a : c.added) s += "  added entry:   " + a + "\n";
  for (const std::string& r : c.removed) s += "  removed entry: " + r + "\n";
  if (c.identity) s += std::string("  identity: ") + (c.identity->identical ? "" : "NOT IDENTICAL: ") + c.identity->message + "\n";
  s += std::to_string(c.entries.size()) + " entries (" + std::to_string(c.changed.size()) + " changed, " +
       std::to_string(c.added.size()) + " added, " + std::to_string(c.removed.size()) + " removed); " +
       std::to_string(c.metrics_compared) + " metrics: " + std::to_string(c.better) + " better, " +
       std::to_string(c.worse) + " worse, " + std::to_string(c.within_noise) + " within noise, " +
       std::to_string(c.same) + " same; " + std::to_string(c.regressions) + " regression(s) beyond tolerance\n";
  return s;
}

}  // namespace irl::runner::compare
