// One-line descriptions of the recording's timeline entries (`irlbench replay --events`,
// `--frame`, and the replay page's events).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::reports {

// A timeline entry's JSON text parsed; text that is not JSON as {"unparsed": text}.
nlohmann::json ParseTimelineEntry(const std::string& entry_json_text);

// Short descriptions of one timeline entry (a JSON object written by the runner), one per
// thing that happened: phase change, speech heard/said, instruction, grasp outcome,
// failure, and any other key (questions, impasses, trust decisions) as "key: compact JSON".
// Empty for "{}".
std::vector<std::string> DescribeTimelineEntry(const nlohmann::json& entry);

// The descriptions joined with "; " (for one line per tick).
std::string DescribeTimelineEntryLine(const std::string& entry_json_text);

}  // namespace irl::reports
