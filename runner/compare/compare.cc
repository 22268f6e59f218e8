#include "runner/compare/compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "runner/input/json_reader.h"

namespace irl::runner::compare {
namespace {

namespace fs = std::filesystem;
using reports::MetricDirection;
using reports::MetricKind;

// One side of an entry: its flattened metrics and what the interval rule needs.
struct EntryData {
  std::string name;
  std::string key;  // what matches it to the other run's entry: the name, or a cell's sorted labels
  Json labels;                                      // protocol cells, else null
  std::vector<std::pair<std::string, Json>> metrics;  // key path -> number / bool / null / outcome
  std::map<std::string, Interval> seed_intervals;   // from a "seeds" array, if any
  const Json* Find(const std::string& path) const {
    for (const auto& [k, v] : metrics) {
      if (k == path) return &v;
    }
    return nullptr;
  }
};

struct Side {
  std::string dir;
  std::string file;  // dir/result.json
  std::string kind, name, outcome;
  std::vector<EntryData> entries;
};

// Numbers, booleans and nulls under value, as key paths below prefix; arrays and strings are
// not metrics. `skip` keys are left out at the top level.
void Flatten(const Json& value, const std::string& prefix, const std::set<std::string>& skip,
             std::vector<std::pair<std::string, Json>>* out) {
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (prefix.empty() && skip.count(it.key())) continue;
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    const Json& v = it.value();
    if (v.is_object()) {
      Flatten(v, path, {}, out);
    } else if (v.is_number() || v.is_boolean() || v.is_null()) {
      out->emplace_back(path, v);
    }
  }
}

std::string StringAt(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// The text of a cell's labels, in their key order: "object=cup area=handle demos=1".
std::string LabelText(const Json& labels) {
  std::string s;
  for (auto it = labels.begin(); it != labels.end(); ++it) {
    if (!s.empty()) s += " ";
    s += it.key() + "=" + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
  }
  return s;
}

EntryData MakeEntry(std::string name, const Json& metrics, const std::string& outcome,
                    const std::set<std::string>& skip) {
  EntryData e;
  e.name = std::move(name);
  e.key = e.name;
  if (!outcome.empty()) e.metrics.emplace_back("outcome", Json(outcome));
  if (metrics.is_object()) {
    Flatten(metrics, "", skip, &e.metrics);
    // Several seeds: the metric's interval is the range of the seeds' values.
    const auto seeds = metrics.find("seeds");
    if (seeds != metrics.end() && seeds->is_array() && seeds->size() >= 2) {
      std::map<std::string, std::vector<double>> values;
      for (const Json& s : *seeds) {
        if (!s.is_object()) continue;
        std::vector<std::pair<std::string, Json>> flat;
        Flatten(s, "", {}, &flat);
        for (const auto& [k, v] : flat) {
          if (v.is_number()) values[k].push_back(v.get<double>());
        }
      }
      for (const auto& [k, v] : values) {
        if (v.size() < 2) continue;
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        e.seed_intervals[k] = Interval{*lo, *hi, "seeds"};
      }
    }
  }
  return e;
}

Side ReadSide(const std::string& dir) {
  Side s;
  s.dir = dir;
  s.file = (fs::path(dir) / "result.json").string();
  if (!fs::is_directory(dir)) {
    throw InputError(dir, "", "not a folder; expected a result folder of `irlbench run`, `suite`, `merge` or `protocol`");
  }
  if (!fs::exists(s.file)) {
    throw InputError(s.file, "", "missing; `" + dir + "` is not a complete irlbench result folder");
  }
  const Json root = ParseJsonText(ReadTextFile(s.file), s.file);
  const JsonReader r(root, s.file, "");
  if (!root.is_object()) r.Fail("the top level is " + JsonTypeName(root) + "; expected a result object");
  s.kind = r.At("kind").String();
  s.outcome = StringAt(root, "outcome");
  if (s.kind == "episode") {
    s.name = r.At("scenario").At("name").String();
    const JsonReader m = r.At("metrics");
    if (!m.json().is_object()) m.Fail("found " + DescribeJson(m.json()) + "; expected an object");
    s.entries.push_back(MakeEntry(s.name, m.json(), s.outcome, {}));
  } else if (s.kind == "suite") {
    s.name = r.At("name").String();
    std::set<std::string> seen;
    for (const JsonReader& e : r.At("entries").Elements(0, SIZE_MAX)) {
      const std::string name = e.At("name").NonEmptyString();
      if (!seen.insert(name).second) e.At("name").Fail("entry `" + name + "` appears twice");
      s.entries.push_back(MakeEntry(name, e.json().value("metrics", Json(nullptr)), StringAt(e.json(), "outcome"), {}));
    }
  } else if (s.kind == "protocol") {
    s.name = r.At("protocol").At("name").String();
    const JsonReader m = r.At("metrics");
    if (!m.json().is_object()) m.Fail("found " + DescribeJson(m.json()) + "; expected an object");
    s.entries.push_back(MakeEntry("protocol", m.json(), s.outcome, {"cells"}));
    std::set<std::string> seen;
    if (const auto cells = m.Find("cells")) {
      for (const JsonReader& c : cells->Elements(0, SIZE_MAX)) {
        const JsonReader labels = c.At("labels");
        if (!labels.json().is_object()) labels.Fail("found " + DescribeJson(labels.json()) + "; expected an object");
        const std::string name = LabelText(labels.json());
        // nlohmann::json (not ordered) sorts keys: labels match whatever their key order.
        const std::string key = nlohmann::json::parse(labels.json().dump()).dump();
        if (!seen.insert(key).second) labels.Fail("two cells have the labels `" + name + "`");
        EntryData e = MakeEntry(name, c.json(), "", {"labels"});
        e.key = "cell " + key;
        e.labels = labels.json();
        s.entries.push_back(std::move(e));
      }
    }
  } else {
    r.At("kind").Fail("found \"" + EscapeInvalidUtf8(s.kind) +
                      "\"; expected \"episode\", \"suite\" or \"protocol\" (a result.json of irlbench run, suite, "
                      "merge or protocol)");
  }
  return s;
}

double AsNumber(const Json& v) { return v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>(); }

int OutcomeRank(const std::string& s) {
  if (s == "passed") return 2;
  if (s == "failed") return 1;
  return 0;  // "error" or anything else
}

// The trials behind a rate: the first denominator key found beside the metric.
std::optional<double> TrialsOf(const EntryData& e, const std::string& metric, const reports::MetricDefinition& d) {
  const std::size_t dot = metric.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : metric.substr(0, dot + 1);
  for (const std::string& key : d.denominator) {
    const Json* n = e.Find(parent + key);
    if (n && n->is_number() && n->get<double>() > 0) return n->get<double>();
  }
  return std::nullopt;
}

MetricComparison CompareMetric(const std::string& entry, const std::string& metric, const EntryData* base,
                               const EntryData* next, const Tolerances& tolerances) {
  MetricComparison m;
  m.metric = metric;
  const Json* b = base ? base->Find(metric) : nullptr;
  const Json* n = next ? next->Find(metric) : nullptr;
  m.base = b ? *b : Json(nullptr);
  m.new_value = n ? *n : Json(nullptr);
  const Json& seen = m.base.is_null() ? m.new_value : m.base;
  reports::MetricDefinition def;
  if (const reports::MetricDefinition* d = reports::FindMetricDefinition(metric)) {
    def = *d;
  } else {
    m.defined = false;
    def = reports::DefaultMetricDefinition(metric, seen.is_boolean(), seen.is_number_integer(),
                                           seen.is_number() ? seen.get<double>() : 0.0);
  }
  m.direction = def.direction;
  m.kind = def.kind;
  ToleranceRule rule = FindTolerance(tolerances, entry, metric);
  m.rule_source = rule.source;
  if (rule.type == ToleranceRule::Type::kDefault) {
    rule.type = def.kind == MetricKind::kRate ? ToleranceRule::Type::kNoise : ToleranceRule::Type::kExact;
  }
  m.rule = DescribeRule(rule);

  if (m.base.is_null() && m.new_value.is_null()) {
    m.verdict = Verdict::kSame;
    return m;
  }
  if (m.base.is_null() || m.new_value.is_null()) {
    m.verdict = m.base.is_null() ? Verdict::kAdded : Verdict::kRemoved;
    return m;
  }
  // improvement > 0: better in the metric's direction; change != 0: the values differ.
  double change = 0.0, improvement = 0.0;
  if (m.base.is_string() || m.new_value.is_string()) {
    const int rb = OutcomeRank(m.base.is_string() ? m.base.get<std::string>() : "");
    const int rn = OutcomeRank(m.new_value.is_string() ? m.new_value.get<std::string>() : "");
    change = m.base == m.new_value ? 0.0 : (rn != rb ? rn - rb : 1.0);
    improvement = rn - rb;
    if (change != 0.0 && improvement == 0.0) improvement = -1.0;  // different, equally ranked: a change
  } else {
    const double vb = AsNumber(m.base), vn = AsNumber(m.new_value);
    m.delta = vn - vb;
    change = vn - vb;
    improvement = def.direction == MetricDirection::kLowerBetter ? vb - vn : vn - vb;
  }
  if (def.direction == MetricDirection::kExact) improvement = -std::fabs(change);
  if (change == 0.0) {
    m.verdict = Verdict::kSame;
    return m;
  }
  if (def.kind == MetricKind::kRate && !m.base.is_string()) {
    m.base_n = TrialsOf(*base, metric, def);
    m.new_n = TrialsOf(*next, metric, def);
    const auto sb = base->seed_intervals.find(metric), sn = next->seed_intervals.find(metric);
    if (sb != base->seed_intervals.end() && sn != next->seed_intervals.end()) {
      m.base_interval = sb->second;
      m.new_interval = sn->second;
    } else if (m.base_n && m.new_n) {
      m.base_interval = WilsonInterval(AsNumber(m.base), *m.base_n);
      m.new_interval = WilsonInterval(AsNumber(m.new_value), *m.new_n);
    }
  }
  const bool worse = improvement < 0.0;
  m.verdict = worse ? Verdict::kWorse : Verdict::kBetter;
  switch (rule.type) {
    case ToleranceRule::Type::kNoise:
      if (m.base_interval && m.new_interval && m.base_interval->lo <= m.new_interval->hi &&
          m.new_interval->lo <= m.base_interval->hi) {
        m.verdict = Verdict::kWithinNoise;
      }
      m.regression = m.verdict == Verdict::kWorse;
      break;
    case ToleranceRule::Type::kAbsolute:
      // A small slack keeps a tolerance of 0.02 from failing on 0.02000000001 of rounding.
      m.regression = worse && -improvement > rule.allowed + 1e-9;
      break;
    case ToleranceRule::Type::kIgnore:
      m.regression = false;
      break;
    default:
      m.regression = worse;
  }
  return m;
}

}  // namespace

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kBetter:
      return "better";
    case Verdict::kWorse:
      return "worse";
    case Verdict::kSame:
      return "same";
    case Verdict::kWithinNoise:
      return "within noise";
    case Verdict::kAdded:
      return "added";
    case Verdict::kRemoved:
      return "removed";
  }
  return "same";
}

int MetricComparison::Severity() const {
  if (regression) return 6;
  switch (verdict) {
    case Verdict::kWorse:
      return 5;
    case Verdict::kRemoved:
      return 4;
    case Verdict::kWithinNoise:
      return 3;
    case Verdict::kBetter:
      return 2;
    case Verdict::kAdded:
      return 1;
    case Verdict::kSame:
      return 0;
  }
  return 0;
}

Interval WilsonInterval(double p, double n) {
  constexpr double kZ = 1.959963984540054;  // two-sided 95 % normal quantile
  const double z2 = kZ * kZ;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = kZ / denom * std::sqrt(std::max(0.0, p * (1.0 - p) / n + z2 / (4.0 * n * n)));
  return Interval{std::max(0.0, centre - half), std::min(1.0, centre + half), "wilson95"};
}

Comparison Compare(const CompareOptions& options) {
  const Side base = ReadSide(options.base_dir);
  const Side next = ReadSide(options.new_dir);
  if (base.kind != next.kind) {
    throw InputError(next.file, "kind",
                     "is \"" + next.kind + "\" but BASE `" + base.file + "` is \"" + base.kind +
                         "\"; compare two folders of the same kind (BASE `" + base.dir + "`, NEW `" + next.dir + "`)");
  }
  if (base.name != next.name) {
    const std::string key = base.kind == "suite" ? "name" : base.kind == "protocol" ? "protocol.name" : "scenario.name";
    throw InputError(next.file, key,
                     "the " + base.kind + " is `" + next.name + "` but BASE `" + base.file + "` is `" + base.name +
                         "`; compare runs of the same " + base.kind);
  }
  Comparison c;
  c.kind = base.kind;
  c.name = base.name;
  c.base_dir = base.dir;
  c.new_dir = next.dir;
  c.base_outcome = base.outcome;
  c.new_outcome = next.outcome;
  c.tolerance_file = options.tolerances.file;

  std::map<std::string, const EntryData*> base_by_key, new_by_key;
  for (const EntryData& e : base.entries) base_by_key[e.key] = &e;
  for (const EntryData& e : next.entries) new_by_key[e.key] = &e;
  std::vector<std::string> order;  // keys: BASE's entries, then NEW's added ones
  for (const EntryData& e : base.entries) order.push_back(e.key);
  for (const EntryData& e : next.entries) {
    if (!base_by_key.count(e.key)) order.push_back(e.key);
  }
  for (const std::string& key : order) {
    const auto bi = base_by_key.find(key);
    const auto ni = new_by_key.find(key);
    const EntryData* b = bi == base_by_key.end() ? nullptr : bi->second;
    const EntryData* n = ni == new_by_key.end() ? nullptr : ni->second;
    const std::string& name = b ? b->name : n->name;
    EntryComparison ec;
    ec.name = name;
    ec.labels = (b ? b->labels : n->labels);
    if (!b || !n) {
      ec.status = b ? "removed" : "added";
      (b ? c.removed : c.added).push_back(name);
      c.entries.push_back(std::move(ec));
      continue;
    }
    std::vector<std::string> keys;
    std::set<std::string> seen;
    for (const auto& [k, v] : b->metrics) {
      if (seen.insert(k).second) keys.push_back(k);
    }
    for (const auto& [k, v] : n->metrics) {
      if (seen.insert(k).second) keys.push_back(k);
    }
    bool changed = false;
    for (const std::string& k : keys) {
      MetricComparison m = CompareMetric(name, k, b, n, options.tolerances);
      ++c.metrics_compared;
      switch (m.verdict) {
        case Verdict::kBetter:
          ++c.better;
          break;
        case Verdict::kWorse:
          ++c.worse;
          break;
        case Verdict::kSame:
          ++c.same;
          break;
        case Verdict::kWithinNoise:
          ++c.within_noise;
          break;
        default:
          break;
      }
      if (m.regression) {
        ++ec.regressions;
        ++c.regressions;
      }
      changed = changed || m.verdict != Verdict::kSame;
      ec.metrics.push_back(std::move(m));
    }
    ec.status = changed ? "changed" : "unchanged";
    if (changed) c.changed.push_back(name);
    c.entries.push_back(std::move(ec));
  }
  if (options.expect_identical) c.identity = CheckIdentical(base.dir, next.dir);
  return c;
}

std::vector<std::pair<const EntryComparison*, const MetricComparison*>> WorstFirst(const Comparison& c) {
  std::vector<std::pair<const EntryComparison*, const MetricComparison*>> rows;
  for (const EntryComparison& e : c.entries) {
    for (const MetricComparison& m : e.metrics) rows.emplace_back(&e, &m);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
    if (x.second->Severity() != y.second->Severity()) return x.second->Severity() > y.second->Severity();
    const double dx = x.second->delta ? std::fabs(*x.second->delta) : 0.0;
    const double dy = y.second->delta ? std::fabs(*y.second->delta) : 0.0;
    if (dx != dy) return dx > dy;
    if (x.first->name != y.first->name) return x.first->name < y.first->name;
    return x.second->metric < y.second->metric;
  });
  return rows;
}

}  // namespace irl::runner::compare
