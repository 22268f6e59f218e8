// JUnit XML for suites: one <testcase> per scenario x threshold, so that any CI server
// (Jenkins, GitLab, GitHub annotations) shows what failed with the measured value and the
// bound. Deterministic: no timestamps, no durations.
#pragma once

#include <string>
#include <vector>

namespace irl::reports {

struct JunitCase {
  enum class Status { kPassed, kFailure, kError };
  std::string classname;  // "<suite>.<entry>"
  std::string name;       // the metric, or "episode"
  Status status = Status::kPassed;
  std::string message;    // failure/error message: "grasp_in_authorised_rate = 0 < min 1"
  std::string type;       // failure/error type attribute, e.g. "threshold", "crash", "timeout"
  std::string detail;     // element text (optional), e.g. a stderr tail
};

struct JunitSuite {
  std::string name;
  std::vector<JunitCase> cases;
};

struct JunitTotals {
  int tests = 0;
  int failures = 0;
  int errors = 0;
};
JunitTotals CountJunit(const JunitSuite& suite);

// The XML text (UTF-8, with <?xml?> declaration, ending in a newline).
std::string WriteJunitXml(const JunitSuite& suite);

// Escapes &, <, >, " and ' for attribute values and text; drops characters XML 1.0 cannot
// hold (control characters other than tab, newline, carriage return; invalid UTF-8 bytes
// become U+FFFD).
std::string XmlEscape(const std::string& text);

}  // namespace irl::reports
