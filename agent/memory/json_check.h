// Strict reading of the memories' JSON (the agent-state file is user input): each getter
// checks presence and type and throws std::invalid_argument("<path>: <what>") with the
// RFC 6901 pointer of the offending value, e.g. "/semantic/humans/0/tag_id: expected an
// integer". The runner adds the file name.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace irl::agent::memory::json_check {

[[noreturn]] void Fail(const std::string& path, const std::string& what);

// An object key as a JSON pointer component: '~' -> "~0", '/' -> "~1" (RFC 6901); control
// and non-ASCII bytes become '?' so that the message stays printable.
std::string PointerKey(const std::string& key);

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
