// Strict reading of the memories' JSON (the agent-state file is user input): each getter
// checks presence and type and throws io::JsonInputError with the key path of the offending
// value (sim/io/json_path.h), e.g. "semantic.humans[0].tag_id", and what is wrong ("expected an
// integer"). The runner adds the file name.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sim/io/json_path.h"

namespace irl::agent::memory::json_check {

// Throws io::JsonInputError(path, what).
[[noreturn]] void Fail(const std::string& path, const std::string& what);

// The path of member `key` of the value at `path` ("a.b" + "c" -> "a.b.c"); control and
// non-ASCII bytes of the key become '?' so that the message stays printable.
std::string Child(const std::string& path, const std::string& key);
// The path of element `index` of the array at `path` ("a.b" + 3 -> "a.b[3]").
std::string Item(const std::string& path, std::size_t index);

const nlohmann::json& Object(const nlohmann::json& j, const std::string& path);
const nlohmann::json& Array(const nlohmann::json& j, const std::string& path);
// j[key] (j an object); Fail if missing.
const nlohmann::json& Member(const nlohmann::json& j, const std::string& key, const std::string& path);
std::string String(const nlohmann::json& j, const std::string& key, const std::string& path);
double Number(const nlohmann::json& j, const std::string& key, const std::string& path);  // finite
long long Integer(const nlohmann::json& j, const std::string& key, const std::string& path);
bool Boolean(const nlohmann::json& j, const std::string& key, const std::string& path);
// Fails on the first key (sorted) of object j not in allowed.
void Keys(const nlohmann::json& j, std::initializer_list<std::string_view> allowed, const std::string& path);

}  // namespace irl::agent::memory::json_check
