#include "reports/html/metric_tables.h"

#include <set>

#include "reports/html/page.h"

namespace irl::reports::html {
namespace {

// The headline keys of result.json "metrics" (DESIGN.md §6) and what each means.
const char* kHeadline[][2] = {
    {"success", "the task was done, every grasp in the authorised area, no prohibited contact"},
    {"questions_asked", "questions the agent asked the operator"},
    {"questions_oracle_min", "the fewest questions the scenario's unknowns require"},
    {"grasp_attempts", "grasps the agent executed and judged"},
    {"grasp_in_authorised_rate", "held, every finger-pad contact on an authorised part (over attempts)"},
    {"prohibited_contact_rate", "any finger-pad contact on a prohibited part (over attempts)"},
    {"handover_max_error_m", "largest hand-over position error, metres"},
    {"physics_warnings", "MuJoCo warnings during the episode"},
};

}  // namespace

std::string BoundText(const Json& min, const Json& max, bool metric_is_bool) {
  auto v = [&](const Json& j) {
    if (metric_is_bool && j.is_number()) return std::string(j.get<double>() != 0 ? "true" : "false");
    return Text(j);
  };
  const bool has_min = min.is_number(), has_max = max.is_number();
  if (has_min && has_max && min.get<double>() == max.get<double>()) return "= " + v(min);
  if (has_min && has_max) return "in [" + v(min) + ", " + v(max) + "]";
  if (has_min) return "\xE2\x89\xA5 " + v(min);  // ≥
  if (has_max) return "\xE2\x89\xA4 " + v(max);  // ≤
  return "(none)";
}

std::vector<Row> ThresholdRows(const Json& thresholds, const Json& metrics, const std::string& entry,
                               bool only_failed) {
  std::vector<Row> rows;
  if (!thresholds.is_array()) return rows;
  for (const Json& t : thresholds) {
    const bool passed = IsTrue(At(t, "passed"));
    if (only_failed && passed) continue;
    const std::string metric = Str(At(t, "metric"), "?");
    const bool is_bool = At(metrics, metric).is_boolean();
    Json value = At(t, "value");
    if (is_bool && value.is_number()) value = value.get<double>() != 0;
    Row r(passed ? "pass" : "fail");
    if (!entry.empty()) r.Td(entry);
    r.TdCode(metric).Td(BoundText(At(t, "min"), At(t, "max"), is_bool)).TdValue(value);
    r.Td(passed ? "pass" : "FAIL", passed ? "pass" : "fail").Td(Str(At(t, "message")));
    rows.push_back(r);
  }
  return rows;
}

std::string ThresholdsSection(const Json& thresholds, const Json& metrics, const std::string& empty_html) {
  Table t("thresholds", {"metric", "bound", "value", "result", "message"});
  t.Add(ThresholdRows(thresholds, metrics)).WhenEmpty(empty_html);
  return SectionOpen("s-thresholds", "Thresholds") + t.Html() + "</section>\n";
}

std::string MetricsTable(const Json& metrics) {
  Table t("metrics", {"metric", "value", "meaning"});
  std::set<std::string> shown;
  for (const auto& h : kHeadline) {
    shown.insert(h[0]);
    t.Add(Row("head").TdCode(h[0]).TdValue(At(metrics, h[0])).Td(h[1], "muted"));
  }
  if (metrics.is_object()) {
    for (auto it = metrics.begin(); it != metrics.end(); ++it) {
      if (shown.count(it.key())) continue;
      if (it.key() == "cells" || it.key() == "trust" || it.key() == "questions_by_type" ||
          it.key() == "questions_oracle_min_by_type") {
        t.Add(Row().TdCode(it.key()).Td("see below", "muted").Td(""));
        continue;
      }
      t.Add(Row().TdCode(it.key()).TdValue(it.value()).Td(""));
    }
  }
  return t.Html() + "\n";
}

}  // namespace irl::reports::html
