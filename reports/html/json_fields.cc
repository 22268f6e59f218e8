#include "reports/html/json_fields.h"

#include <cmath>

#include "reports/svg_plot.h"

namespace irl::reports::html {

const Json& Null() {
  static const Json kNull;
  return kNull;
}

const Json& At(const Json& j, const std::string& key) {
  if (!j.is_object()) return Null();
  const auto it = j.find(key);
  return it == j.end() ? Null() : *it;
}

std::string Str(const Json& j, const std::string& fallback) {
  return j.is_string() ? j.get<std::string>() : fallback;
}

std::optional<double> Number(const Json& j) {
  if (j.is_boolean()) return j.get<bool>() ? 1.0 : 0.0;
  if (j.is_number()) return j.get<double>();
  return std::nullopt;
}

std::vector<double> Numbers(const Json& a) {
  std::vector<double> v;
  if (a.is_array()) {
    for (const Json& x : a) v.push_back(x.is_number() ? x.get<double>() : NAN);
  }
  return v;
}

bool IsTrue(const Json& j) { return j.is_boolean() && j.get<bool>(); }

std::string Text(const Json& j) {
  if (j.is_null()) return "n/a";
  if (j.is_string()) return j.get<std::string>();
  if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
  if (j.is_number_integer()) return j.dump();
  if (j.is_number()) return svg::Num(j.get<double>(), 6);
  if (j.is_array()) {
    bool scalars = true;
    for (const auto& v : j) scalars = scalars && !v.is_structured();
    if (scalars) {
      std::string s;
      for (const auto& v : j) s += (s.empty() ? "" : ", ") + Text(v);
      return j.empty() ? "(none)" : s;
    }
  }
  return j.dump();
}

}  // namespace irl::reports::html
