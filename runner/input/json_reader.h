// Validated reading of JSON input files (scenarios, object files): every failure is an
// InputError naming the file, the key path (e.g. "world.objects[1].pose.yaw_deg") and what was
// found versus what was expected (DESIGN.md §7).
//
// Objects keep the order in which their keys were written (nlohmann::ordered_json), so that
// errors and lists such as "expect" follow the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/input/message_text.h"
#include "runner/input/input_error.h"

namespace irl::runner {

using Json = nlohmann::ordered_json;

// Reads a whole file. Throws InputError(path, "", ...) if it is missing, a directory or
// unreadable.
std::string ReadTextFile(const std::string& path);

// Parses JSON text. Throws InputError for empty text (key ""), syntax errors and truncation
// (key "line L, column C", 1-based), numbers too large for a double (same key) and a key
// written twice in one object (key = the duplicated key's path).
Json ParseJsonText(const std::string& text, const std::string& file);

// The 1-based line and column of the character at byte `offset` (0-based) of text.
// An offset at or past the end gives the position just after the last character.
struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};
TextPosition PositionOfOffset(const std::string& text, std::size_t offset);


// "a number", "a string", "an object", ... for messages.
std::string JsonTypeName(const Json& value);

// A short rendering of a value for messages: `"abc"`, `3.5`, `an object`.
std::string DescribeJson(const Json& value);

// A number interval for range checks; Describe() gives e.g. "[-360, 360]" or "(0, 600]".
struct NumberRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  // true: lo itself is excluded
  bool hi_open = false;  // true: hi itself is excluded
  bool Contains(double v) const;
  std::string Describe() const;
};

// Formats a number for messages without noise: 0.15, 30, 1e+20.
std::string FormatNumber(double v);

// One JSON value at a key path of a file, with typed, validated getters. Cheap to copy;
// refers to (does not own) the Json value, which must outlive it.
class JsonReader {
 public:
  JsonReader(const Json& value, std::string file, std::string path);

  const Json& json() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  // Throws InputError(file, path, message).
  [[noreturn]] void Fail(const std::string& message) const;

  // --- Objects ---------------------------------------------------------------------------
  // Throws unless the value is an object whose keys are all in allowed_keys (an unknown key
  // gets a did-you-mean and the list of valid keys).
  void ExpectObject(const std::vector<std::string>& allowed_keys) const;
  // The key path of a child, e.g. "world" + "objects" -> "world.objects".
  std::string ChildPath(const std::string& key) const;
  bool Has(const std::string& key) const;
  // A required key; throws "missing required key" (key path = the missing key's path).
  JsonReader At(const std::string& key) const;
  // An optional key.
  std::optional<JsonReader> Find(const std::string& key) const;
  // Keys of an object in file order.
  std::vector<std::string> Keys() const;

  // --- Arrays ----------------------------------------------------------------------------
  // The elements of an array with min_size..max_size entries.
  std::vector<JsonReader> Elements(std::size_t min_size, std::size_t max_size) const;
  // An array of exactly n finite numbers, each within range.
  std::vector<double> Numbers(std::size_t n, const NumberRange& range) const;

  // --- Scalars ---------------------------------------------------------------------------
  bool Bool() const;
  std::string String() const;
  // A string that is not empty.
  std::string NonEmptyString() const;
  // A name usable in generated MJCF and file names: [A-Za-z0-9_-]+ (max 64 bytes).
  std::string Identifier() const;
  // A finite number (integers included).
  double Number() const;
  double Number(const NumberRange& range) const;
  // An integer in [lo, hi]; a float with an integral value (7.0) is accepted. range_text,
  // if given, replaces "an integer in [lo, hi]" in messages.
  std::int64_t Integer(std::int64_t lo, std::int64_t hi,
                       const std::string& range_text = "") const;

  // --- Files -----------------------------------------------------------------------------
  // The top level of every irlbench input file: a JSON object (`what` names it in the
  // message: "a scenario") whose schema_version, checked first because a newer file's
  // unknown keys are better explained by it, equals `version`.
  void ExpectVersionedRoot(const std::string& what, std::int64_t version) const;

 private:
  const Json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace irl::runner
