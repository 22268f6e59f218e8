#include "agent/bt/node_registry.h"

#include <utility>

#include "agent/bt/decorators.h"
#include "agent/bt/fallback.h"
#include "agent/bt/parallel.h"
#include "agent/bt/sequence.h"

namespace irl::agent::bt {

namespace {
const nlohmann::json& Require(const nlohmann::json& parameters, const std::string& key,
                              const char* expected) {
  if (!parameters.is_object() || !parameters.contains(key)) {
    throw ParameterError(key, std::string("missing parameter '") + key + "' (expected " +
                                  expected + ")");
  }
  return parameters.at(key);
}

[[noreturn]] void WrongType(const std::string& key, const nlohmann::json& value,
                            const char* expected) {
  throw ParameterError(key, "parameter '" + key + "' is " + value.dump() + ", expected " + expected);
}

int GetThreshold(const nlohmann::json& parameters, const std::string& key) {
  const std::int64_t v = GetInt(parameters, key);
  if (v == 0 || v < -1000000 || v > 1000000) {
    throw ParameterError(key, "parameter '" + key + "' is " + std::to_string(v) +
                                  ", expected a non-zero integer (negative: count from all "
                                  "children, -1 = all)");
  }
  return static_cast<int>(v);
}
}  // namespace

std::string GetString(const nlohmann::json& parameters, const std::string& key) {
  const auto& v = Require(parameters, key, "a string");
  if (!v.is_string()) WrongType(key, v, "a string");
  return v.get<std::string>();
}

std::int64_t GetInt(const nlohmann::json& parameters, const std::string& key) {
  const auto& v = Require(parameters, key, "an integer");
  if (!v.is_number_integer()) WrongType(key, v, "an integer");
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
    WrongType(key, v, "an integer of at most 2^63 - 1");
  }
  return v.get<std::int64_t>();
}

double GetDouble(const nlohmann::json& parameters, const std::string& key) {
  const auto& v = Require(parameters, key, "a number");
  if (!v.is_number()) WrongType(key, v, "a number");
  return v.get<double>();
}

bool GetBool(const nlohmann::json& parameters, const std::string& key) {
  const auto& v = Require(parameters, key, "true or false");
  if (!v.is_boolean()) WrongType(key, v, "true or false");
  return v.get<bool>();
}

void CheckParameterKeys(const nlohmann::json& parameters,
                        std::initializer_list<std::string_view> allowed) {
  if (!parameters.is_object()) return;
  for (const auto& item : parameters.items()) {
    bool ok = false;
    for (std::string_view a : allowed) ok = ok || a == item.key();
    if (!ok) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw ParameterError(item.key(), "unknown parameter '" + item.key() + "' (expected " +
                                           (list.empty() ? std::string("none") : list) + ")");
    }
  }
}

NodeRegistry::NodeRegistry() {
  auto no_parameters = [](auto make) {
    return [make](const std::string& name, const nlohmann::json& p) -> std::unique_ptr<Node> {
      CheckParameterKeys(p, {});
      return make(name);
    };
  };
  Register("Sequence", no_parameters([](const std::string& n) { return std::make_unique<Sequence>(n); }));
  Register("ReactiveSequence",
           no_parameters([](const std::string& n) { return std::make_unique<ReactiveSequence>(n); }));
  Register("Fallback", no_parameters([](const std::string& n) { return std::make_unique<Fallback>(n); }));
  Register("ReactiveFallback",
           no_parameters([](const std::string& n) { return std::make_unique<ReactiveFallback>(n); }));
  Register("Inverter", no_parameters([](const std::string& n) { return std::make_unique<Inverter>(n); }));
  Register("Parallel", [](const std::string& name, const nlohmann::json& p) -> std::unique_ptr<Node> {
    CheckParameterKeys(p, {"success_threshold", "failure_threshold"});
    return std::make_unique<Parallel>(name, GetThreshold(p, "success_threshold"),
                                      GetThreshold(p, "failure_threshold"));
  });
  Register("Retry", [](const std::string& name, const nlohmann::json& p) -> std::unique_ptr<Node> {
    CheckParameterKeys(p, {"num_attempts"});
    const std::int64_t n = GetInt(p, "num_attempts");
    if (n < 1 || n > 1000000) {
      throw ParameterError("num_attempts", "parameter 'num_attempts' is " + std::to_string(n) +
                                               ", expected an integer in 1..1000000");
    }
    return std::make_unique<Retry>(name, static_cast<int>(n));
  });
}

void NodeRegistry::Register(const std::string& type, Factory factory) {
  if (type.empty()) throw std::invalid_argument("NodeRegistry: empty type name");
  if (!factory) throw std::invalid_argument("NodeRegistry: empty factory for '" + type + "'");
  if (!factories_.emplace(type, std::move(factory)).second) {
    throw std::invalid_argument("NodeRegistry: type '" + type + "' is already registered");
  }
}

bool NodeRegistry::Contains(std::string_view type) const {
  return factories_.find(type) != factories_.end();
}

std::vector<std::string> NodeRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& [type, factory] : factories_) out.push_back(type);
  return out;
}

std::unique_ptr<Node> NodeRegistry::Create(const std::string& type, const std::string& name,
                                           const nlohmann::json& parameters) const {
  const auto it = factories_.find(type);
  if (it == factories_.end()) throw std::out_of_range("unknown node type '" + type + "'");
  std::unique_ptr<Node> node = it->second(name, parameters);
  if (node == nullptr) throw std::logic_error("the factory of '" + type + "' returned null");
  if (node->type() != type || node->name() != name) {
    throw std::logic_error("the factory of '" + type + "' made a node of type '" + node->type() +
                           "' named '" + node->name() + "', expected type '" + type +
                           "' named '" + name + "'");
  }
  if (node->parameters() != parameters) {
    throw std::logic_error("the factory of '" + type + "' made a node with parameters " +
                           node->parameters().dump() + " from " + parameters.dump() +
                           ": a JSON round trip would not be identical");
  }
  return node;
}

}  // namespace irl::agent::bt
