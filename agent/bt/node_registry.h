// The NodeRegistry maps node type names to factories, so that a tree written as JSON
// (serialization.h) can be built back: a learned skill is stored as data and reloaded with
// the leaves bound to the agent's memories by the factories the agent registers.
//
// A fresh registry knows the built-in types (Sequence, ReactiveSequence, Fallback,
// ReactiveFallback, Parallel, Inverter, Retry). Register each leaf type ("IsInHand",
// "OpenGripper", ...) and each user-defined decorator type. A factory receives the node's
// name and its "parameters" object and returns a node without children; the loader adds
// the children (to a ControlNode or, exactly one, to a Decorator).
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "agent/bt/node.h"

namespace irl::agent::bt {

// Thrown by a factory (or the Get* helpers below) for a bad parameter; the loader reports
// it at the JSON path <node>/parameters/<key>.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string key, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Parameter helpers for factories: the value of parameters[key], or ParameterError if it
// is missing or of the wrong type.
std::string GetString(const nlohmann::json& parameters, const std::string& key);
std::int64_t GetInt(const nlohmann::json& parameters, const std::string& key);
double GetDouble(const nlohmann::json& parameters, const std::string& key);  // any number
bool GetBool(const nlohmann::json& parameters, const std::string& key);
// ParameterError for the first key (in sorted order) not among allowed.
void CheckParameterKeys(const nlohmann::json& parameters,
                        std::initializer_list<std::string_view> allowed);

class NodeRegistry {
 public:
  using Factory =
      std::function<std::unique_ptr<Node>(const std::string& name, const nlohmann::json& parameters)>;

  // With the built-in types registered.
  NodeRegistry();

  // Throws std::invalid_argument if type is empty, already registered (built-ins
  // included) or factory is empty.
  void Register(const std::string& type, Factory factory);
  bool Contains(std::string_view type) const;
  // All registered types, sorted.
  std::vector<std::string> types() const;

  // Calls the factory of type. Throws std::out_of_range for an unknown type; the factory's
  // exceptions propagate; std::logic_error if the factory returned null or a node whose
  // type(), name() or parameters() differ from the requested ones (a JSON round trip
  // would not be identical).
  std::unique_ptr<Node> Create(const std::string& type, const std::string& name,
                               const nlohmann::json& parameters) const;

 private:
  std::map<std::string, Factory, std::less<>> factories_;
};

}  // namespace irl::agent::bt
