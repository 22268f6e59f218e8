// Behaviour trees as JSON, so that learned skills can be inspected, stored, diffed and
// loaded back. A node is
//   {"type": "Retry", "name": "try_grasp", "parameters": {"num_attempts": 3},
//    "children": [ ...nodes... ]}
// "children" is written for control nodes and decorators (always, possibly empty) and
// never for leaves; "parameters" is always written ({} if none). Keys are sorted
// (nlohmann::json objects), so the text is deterministic and diff-friendly:
// ToJson(*NodeFromJson(ToJson(tree), registry)) == ToJson(tree), byte for byte once dumped.
//
// Loading is strict: unknown keys, a missing or non-string "type" or "name", an unknown
// type, bad parameters, a leaf with children, a decorator without exactly one child,
// duplicate sibling names or an impossible Parallel threshold throw a SerializationError
// naming the key path (sim/io/json_path.h, e.g. "children[1].children[0].type").
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "agent/bt/node.h"
#include "agent/bt/node_registry.h"
#include "agent/bt/tree.h"

namespace irl::agent::bt {

class SerializationError : public std::runtime_error {
 public:
  // what() = "behaviour-tree JSON at <json_path or (root)>: <message>".
  SerializationError(std::string json_path, std::string message);
  // The key path of the offending value (sim/io/json_path.h); "" is the document itself.
  const std::string& json_path() const { return json_path_; }
  const std::string& message() const { return message_; }

 private:
  std::string json_path_;
  std::string message_;
};

nlohmann::json ToJson(const Node& node);
nlohmann::json ToJson(const Tree& tree);  // ToJson(tree.root())
// ToJson(node).dump(indent) with a trailing newline (indent < 0: one line, no newline).
std::string ToJsonString(const Node& node, int indent = 2);

// Builds a node (and its subtree) from JSON with the registry's factories. Throws
// SerializationError.
std::unique_ptr<Node> NodeFromJson(const nlohmann::json& json, const NodeRegistry& registry);
Tree TreeFromJson(const nlohmann::json& json, const NodeRegistry& registry);
// Parses text first; a syntax error is a SerializationError at "" with the byte offset.
std::unique_ptr<Node> NodeFromJsonString(std::string_view text, const NodeRegistry& registry);


}  // namespace irl::agent::bt
