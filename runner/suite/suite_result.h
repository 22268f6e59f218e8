// The suite result (result.json of kind "suite" and junit.xml) built from episode output
// folders only. One function serves `irlbench suite` (whole or one shard) and `irlbench
// merge`, so that a merged result is byte-identical to the unsharded run's.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::runner {

inline constexpr int kSuiteResultSchemaVersion = 1;

// What the result needs to know of the suite (ReadSuite's, or a shard.json's copy).
struct SuiteListing {
  std::string name;
  std::string description;
  struct Entry {
    std::string name;
    std::string scenario;  // the path as written in the suite
  };
  std::vector<Entry> entries;  // in suite order (after includes); a shard lists its slice
};

struct SuiteResult {
  std::string result_json;  // DIR/result.json text (2-space indent, newline at the end)
  std::string junit_xml;    // DIR/junit.xml text
  int episodes = 0, passed = 0, failed = 0, errored = 0;
  int thresholds_total = 0, thresholds_failed = 0;
  std::vector<std::string> problems;  // one line per failed threshold / failed or errored episode
  bool all_passed() const { return failed == 0 && errored == 0 && episodes > 0; }
};

// Builds the result of `listing`'s entries from episodes_dir/<name>/: result.json (an
// episode that ran) or error.json (one that crashed, hung or was refused; written by the
// suite runner). An entry with neither is reported as an errored episode.
SuiteResult BuildSuiteResult(const SuiteListing& listing, const std::string& episodes_dir);

// The episode error record (episodes/<name>/error.json) the suite runner writes.
struct EpisodeError {
  std::string type;        // "crash", "timeout", "exit_status", "no_result"
  std::string reason;      // one line for people: "killed by signal SIGSEGV at tick 20"
  std::string signal;      // "SIGSEGV" or ""
  int exit_code = -1;      // -1: none
  long long tick = -1;     // the last control tick the episode reported, -1: none
  long long last_timeline_tick = -1;
  std::string last_timeline;  // JSON text of that tick's timeline entry, or ""
  std::string stderr_tail;    // the last lines of the child's stderr
};
std::string EpisodeErrorJson(const std::string& name, const EpisodeError& e);

// A readable summary: the problem lines, then the totals.
std::string SuiteSummaryText(const SuiteResult& r);

}  // namespace irl::runner
