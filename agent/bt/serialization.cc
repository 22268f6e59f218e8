#include "agent/bt/serialization.h"

#include <utility>

#include "agent/bt/control_node.h"
#include "agent/bt/decorators.h"
#include "agent/bt/parallel.h"
#include "sim/io/json_path.h"

namespace irl::agent::bt {

namespace {

constexpr int kMaxDepth = 256;  // deeper JSON is rejected rather than risking the stack

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string JsonTypeName(const nlohmann::json& j) { return j.type_name(); }

std::unique_ptr<Node> Load(const nlohmann::json& j, const NodeRegistry& registry,
                           const std::string& path, int depth) {
  if (depth > kMaxDepth) {
    throw SerializationError(path, "tree deeper than " + std::to_string(kMaxDepth) + " levels");
  }
  if (!j.is_object()) {
    throw SerializationError(path, "expected a node object {\"type\", \"name\", \"parameters\", "
                                   "\"children\"}, got " + JsonTypeName(j));
  }
  for (const auto& item : j.items()) {
    const std::string& k = item.key();
    if (k != "type" && k != "name" && k != "parameters" && k != "children") {
      throw SerializationError(io::JsonPathKey(path, k),
                               "unknown key '" + k + "' (expected type, name, parameters, children)");
    }
  }
  if (!j.contains("type")) throw SerializationError(path, "missing \"type\" (a string)");
  if (!j.at("type").is_string()) {
    throw SerializationError(io::JsonPathKey(path, "type"), "expected a string, got " + JsonTypeName(j.at("type")));
  }
  const std::string type = j.at("type").get<std::string>();
  if (!j.contains("name")) throw SerializationError(path, "missing \"name\" (a string)");
  if (!j.at("name").is_string()) {
    throw SerializationError(io::JsonPathKey(path, "name"), "expected a string, got " + JsonTypeName(j.at("name")));
  }
  const std::string name = j.at("name").get<std::string>();
  if (name.empty() || name.find('/') != std::string::npos) {
    throw SerializationError(io::JsonPathKey(path, "name"), "node name '" + name +
                                                 "' must be non-empty and contain no '/'");
  }
  nlohmann::json parameters = nlohmann::json::object();
  if (j.contains("parameters")) {
    parameters = j.at("parameters");
    if (!parameters.is_object()) {
      throw SerializationError(io::JsonPathKey(path, "parameters"),
                               "expected an object, got " + JsonTypeName(parameters));
    }
  }
  if (!registry.Contains(type)) {
    throw SerializationError(io::JsonPathKey(path, "type"), "unknown node type '" + type + "' (registered: " +
                                                 Join(registry.types()) + ")");
  }

  std::unique_ptr<Node> node;
  try {
    node = registry.Create(type, name, parameters);
  } catch (const ParameterError& e) {
    throw SerializationError(io::JsonPathKey(io::JsonPathKey(path, "parameters"), e.key()),
                             type + " '" + name + "': " + e.what());
  } catch (const std::exception& e) {
    throw SerializationError(path, "cannot make " + type + " '" + name + "': " + e.what());
  }

  static const nlohmann::json kNoChildren = nlohmann::json::array();
  const nlohmann::json& children = j.contains("children") ? j.at("children") : kNoChildren;
  if (!children.is_array()) {
    throw SerializationError(io::JsonPathKey(path, "children"), "expected an array, got " + JsonTypeName(children));
  }
  const std::string children_path = io::JsonPathKey(path, "children");
  if (auto* control = dynamic_cast<ControlNode*>(node.get())) {
    for (std::size_t i = 0; i < children.size(); ++i) {
      const std::string child_path = io::JsonPathIndex(children_path, i);
      std::unique_ptr<Node> child = Load(children[i], registry, child_path, depth + 1);
      if (control->FindChild(child->name()) != nullptr) {
        throw SerializationError(io::JsonPathKey(child_path, "name"), "duplicate sibling name '" +
                                                           child->name() + "' under '" + name + "'");
      }
      control->AddChild(std::move(child));
    }
    if (const auto* parallel = dynamic_cast<const Parallel*>(control)) {
      try {
        parallel->CheckThresholds();
      } catch (const std::logic_error& e) {
        throw SerializationError(io::JsonPathKey(path, "parameters"), e.what());
      }
    }
  } else if (auto* decorator = dynamic_cast<Decorator*>(node.get())) {
    if (children.size() != 1) {
      throw SerializationError(children.size() > 1 ? io::JsonPathIndex(children_path, 1) : path,
                               "decorator " + type + " '" + name + "' needs exactly one child, has " +
                                   std::to_string(children.size()));
    }
    decorator->SetChild(Load(children[0], registry, io::JsonPathIndex(children_path, 0), depth + 1));
  } else if (node->kind() == NodeKind::kControl || node->kind() == NodeKind::kDecorator) {
    throw SerializationError(path, type + " '" + name + "' is a " + std::string(ToString(node->kind())) +
                                       " that does not derive from ControlNode or Decorator");
  } else if (!children.empty()) {
    throw SerializationError(io::JsonPathIndex(children_path, 0), std::string("a ") + std::string(ToString(node->kind())) +
                                                      " (" + type + " '" + name + "') has no children");
  }
  return node;
}

}  // namespace

SerializationError::SerializationError(std::string json_path, std::string message)
    : std::runtime_error("behaviour-tree JSON at " + (json_path.empty() ? std::string("(root)") : json_path) +
                         ": " + message),
      json_path_(std::move(json_path)),
      message_(std::move(message)) {}

nlohmann::json ToJson(const Node& node) {
  nlohmann::json j = nlohmann::json::object();
  j["type"] = node.type();
  j["name"] = node.name();
  j["parameters"] = node.parameters();
  if (node.kind() == NodeKind::kControl || node.kind() == NodeKind::kDecorator) {
    nlohmann::json children = nlohmann::json::array();
    for (std::size_t i = 0; i < node.child_count(); ++i) children.push_back(ToJson(node.child(i)));
    j["children"] = std::move(children);
  }
  return j;
}

nlohmann::json ToJson(const Tree& tree) { return ToJson(tree.root()); }

std::string ToJsonString(const Node& node, int indent) {
  std::string s = ToJson(node).dump(indent);
  if (indent >= 0) s += '\n';
  return s;
}

std::unique_ptr<Node> NodeFromJson(const nlohmann::json& json, const NodeRegistry& registry) {
  return Load(json, registry, "", 0);
}

Tree TreeFromJson(const nlohmann::json& json, const NodeRegistry& registry) {
  return Tree(NodeFromJson(json, registry));
}

std::unique_ptr<Node> NodeFromJsonString(std::string_view text, const NodeRegistry& registry) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw SerializationError("", "invalid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  }
  return NodeFromJson(j, registry);
}

}  // namespace irl::agent::bt
