// The decisions file of `irlbench metrics`: a CSV of grasp decisions, one per line, with their
// predicted risk tau and outcome wrong. Every problem is an InputError naming the file, the
// line ("line 7") and the column, e.g. `data.csv: line 7: wrong must be 0 or 1, got "2"`.
//
// Format (what is accepted, exactly):
// - UTF-8 text (a leading byte-order mark is skipped). Lines end with LF or CRLF; the last
//   line may or may not end with one. A carriage return not followed by a line feed is an
//   error (old Mac line endings).
// - Line 1 is the header: comma-separated column names, among them `tau` and `wrong`, each
//   exactly once, in any order (names are case-sensitive; spaces and tabs around a name are
//   ignored). Other columns are allowed and ignored.
// - Every following line is one decision with as many fields as the header. Fields may be
//   double-quoted (RFC 4180: `""` is a quote inside), but a quoted field cannot span lines.
//   Spaces and tabs around a field are ignored.
// - tau: a finite decimal number (e.g. 0.25, .5, 1e-3, -2, +0.7); nan, inf, hexadecimal and
//   numbers beyond the range of a double are rejected. Any finite value is accepted (ranking
//   metrics do not need a probability; calibration metrics are then null).
// - wrong: exactly 0 (the grasp succeeded) or 1 (it failed).
// - Blank lines (empty or only spaces) are rejected, except that the file may end with one
//   line break.
// - An empty file and a file with only a header are rejected: there is nothing to measure.
//
// Input bytes quoted in messages are escaped (invalid UTF-8 and control bytes as \xNN) and
// cut to a short prefix, so that messages can be printed and embedded in JSON.
#pragma once

#include <string>
#include <vector>

#include "reports/trust_metrics.h"
#include "runner/input/input_error.h"

namespace irl::runner {

// Parses CSV text; `file` names it in errors. Throws InputError.
std::vector<reports::TrustDecision> ParseMetricsCsv(const std::string& text, const std::string& file);

// Reads and parses a file. Throws InputError (also for a missing or unreadable file).
std::vector<reports::TrustDecision> ReadMetricsCsv(const std::string& path);

}  // namespace irl::runner
