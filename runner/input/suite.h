// A suite file, read and validated (see README "Suites, shards and CI"): a named list of
// scenarios, each with optional thresholds replacing the scenario's own "expect", and
// optional includes of other suite files.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "runner/input/json_reader.h"
#include "runner/input/scenario.h"

namespace irl::runner {

inline constexpr int kSuiteSchemaVersion = 1;
inline constexpr std::size_t kMaxSuiteEntries = 10000;  // after includes
inline constexpr std::size_t kMaxIncludeDepth = 32;

struct SuiteEntry {
  std::string name;           // unique in the suite, [A-Za-z0-9_-]
  std::string scenario;       // the path as written, relative to the top suite file's folder
                              // for entries of included suites (what result.json shows)
  std::string scenario_path;  // the path to open (relative to the working directory or absolute)
  std::string scenario_fnv1a64;       // hash of the scenario file's bytes (as result.json has it)
  std::optional<Json> expect;         // the entry's "expect" object, if given (replaces the scenario's)
  std::vector<Bound> bounds;          // the thresholds the episode is checked against (either)
  std::string defined_in;             // the suite file that lists it
  std::string key_path;               // e.g. "entries[2]" in defined_in
};

struct Suite {
  std::string file;            // the top suite file as given
  std::string name;
  std::string description;
  std::vector<SuiteEntry> entries;  // own entries first, then each include's, in order
  std::vector<std::string> files;   // every suite file read, top first
  std::string content_fnv1a64;      // hash of all files' bytes (top, then includes, in order)
};

// Reads a suite, its includes and every scenario it names (ReadScenario with assets_dir;
// the entry's expect is validated too). Throws InputError naming the file and key path.
Suite ReadSuite(const std::string& path, const std::string& assets_dir);

// Parses "K/N" (1 <= K <= N <= 10000). Throws InputError("--shard", "", ...).
struct ShardSpec {
  std::size_t index = 1;  // K, 1-based
  std::size_t count = 1;  // N
};
ShardSpec ParseShard(const std::string& text);

// The "shard": {"index": K, "count": N} object of a shard.json (suite or protocol), read with
// the file's reader (InputError naming the key on anything else).
ShardSpec ReadShardSlice(const JsonReader& shard);

// Entry i (0-based, suite order) belongs to shard K/N when i % N == K - 1.
inline bool InShard(std::size_t i, const ShardSpec& s) { return i % s.count == s.index - 1; }

}  // namespace irl::runner
