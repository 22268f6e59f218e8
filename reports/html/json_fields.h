// Reading result.json and timing.json without throwing, and the display text of a value:
// every page reads its data through these, so a malformed result shows "n/a", never throws.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace irl::reports::html {

using Json = nlohmann::json;

// A null value that outlives every call (what At returns for a missing key).
const Json& Null();

// j[key] when j is an object holding key, else null (never throws, never inserts).
const Json& At(const Json& j, const std::string& key);

// The string, or `fallback` when j is not a string.
std::string Str(const Json& j, const std::string& fallback = "");

// A number (booleans as 1 / 0), or nullopt.
std::optional<double> Number(const Json& j);

// The elements of an array as numbers, NaN for a non-number; empty when not an array.
std::vector<double> Numbers(const Json& a);

// j is the boolean true.
bool IsTrue(const Json& j);

// A value as display text: null = "n/a", numbers with up to 6 significant digits, an array of
// scalars as "a, b" ("(none)" when empty), anything else as compact JSON. Not escaped.
std::string Text(const Json& j);

}  // namespace irl::reports::html
