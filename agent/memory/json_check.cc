#include "agent/memory/json_check.h"

#include <cmath>
#include <stdexcept>

namespace irl::agent::memory::json_check {
std::string PointerKey(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) out += '?';
    else out += c;
  }
  return out;
}

void Fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument((path.empty() ? std::string("(root)") : path) + ": " + what);
}

const nlohmann::json& Object(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) Fail(path, "expected an object");
  return j;
}

const nlohmann::json& Array(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array()) Fail(path, "expected an array");
  return j;
}

const nlohmann::json& Member(const nlohmann::json& j, const std::string& key, const std::string& path) {
  Object(j, path);
  const auto it = j.find(key);
  if (it == j.end()) Fail(path, "missing key \"" + PointerKey(key) + "\"");
  return *it;
}

std::string String(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_string()) Fail(path + "/" + PointerKey(key), "expected a string");
  return v.get<std::string>();
}

double Number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_number()) Fail(path + "/" + PointerKey(key), "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) Fail(path + "/" + PointerKey(key), "expected a finite number");
  return d;
}

long long Integer(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_number_integer()) Fail(path + "/" + PointerKey(key), "expected an integer");
  return v.get<long long>();
}

bool Boolean(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_boolean()) Fail(path + "/" + PointerKey(key), "expected true or false");
  return v.get<bool>();
}

void Keys(const nlohmann::json& j, std::initializer_list<std::string_view> allowed, const std::string& path) {
  Object(j, path);
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (auto a : allowed) ok = ok || it.key() == a;
    if (!ok) Fail(path + "/" + PointerKey(it.key()), "unknown key");
  }
}

}  // namespace irl::agent::memory::json_check
