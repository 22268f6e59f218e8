// The threshold and metric tables of the episode, suite and protocol pages.
#pragma once

#include <string>
#include <vector>

#include "reports/html/json_fields.h"
#include "reports/html/table.h"

namespace irl::reports::html {

// "= 1", "≥ 0.9", "≤ 0", "in [a, b]", "(none)"; metric_is_bool prints 1 / 0 as true / false.
std::string BoundText(const Json& min, const Json& max, bool metric_is_bool);

// One row per threshold of result.json "thresholds" ({metric, min, max, value, passed,
// message}): metric, bound, value, pass / FAIL, message; class pass or fail. entry: a first
// column with the suite entry's name (empty = none). only_failed: the failed ones only.
// metrics: the result's metrics, to show a boolean metric's value as yes / no.
std::vector<Row> ThresholdRows(const Json& thresholds, const Json& metrics, const std::string& entry = "",
                               bool only_failed = false);

// section#s-thresholds with table#thresholds; empty_html: the row shown when there is none.
std::string ThresholdsSection(const Json& thresholds, const Json& metrics, const std::string& empty_html);

// table#metrics: the headline keys first (with their meaning), then every other key of
// metrics; the structured ones (cells, trust, questions by type) say "see below".
std::string MetricsTable(const Json& metrics);

}  // namespace irl::reports::html
