#include "agent/memory/json_check.h"

#include <cmath>

namespace irl::agent::memory::json_check {
namespace {

std::string Printable(const std::string& key) {
  std::string out;
  for (char c : key) {
    const bool control = static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f;
    out += control ? '?' : c;
  }
  return out;
}

}  // namespace

std::string Child(const std::string& path, const std::string& key) { return io::JsonPathKey(path, Printable(key)); }

std::string Item(const std::string& path, std::size_t index) { return io::JsonPathIndex(path, index); }

void Fail(const std::string& path, const std::string& what) { throw io::JsonInputError(path, what); }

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
  if (it == j.end()) Fail(path, "missing key \"" + Printable(key) + "\"");
  return *it;
}

std::string String(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_string()) Fail(Child(path, key), "expected a string");
  return v.get<std::string>();
}

double Number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_number()) Fail(Child(path, key), "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) Fail(Child(path, key), "expected a finite number");
  return d;
}

long long Integer(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_number_integer()) Fail(Child(path, key), "expected an integer");
  return v.get<long long>();
}

bool Boolean(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const auto& v = Member(j, key, path);
  if (!v.is_boolean()) Fail(Child(path, key), "expected true or false");
  return v.get<bool>();
}

void Keys(const nlohmann::json& j, std::initializer_list<std::string_view> allowed, const std::string& path) {
  Object(j, path);
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (auto a : allowed) ok = ok || it.key() == a;
    if (!ok) Fail(Child(path, it.key()), "unknown key");
  }
}

}  // namespace irl::agent::memory::json_check
