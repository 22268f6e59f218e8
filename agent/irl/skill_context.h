// What the leaves of the agent's behaviour trees act on: the agent itself (memories,
// perception, motors). Leaves are data (type + parameters, so trees round-trip through
// JSON); the context evaluates them. Implemented by IrlAgent; tests use a fake.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "agent/bt/node.h"

namespace irl::agent::irl {

class SkillContext {
 public:
  virtual ~SkillContext() = default;
  // A condition leaf of this type and parameters, at simulated time now_s.
  virtual bool CheckCondition(const std::string& type, const nlohmann::json& params, double now_s) = 0;
  // An action leaf: `first` on the first tick of a run. Returns running, success or failure.
  virtual bt::Status RunAction(const std::string& type, const nlohmann::json& params, double now_s,
                               bool first) = 0;
  // The running action was interrupted.
  virtual void HaltAction(const std::string& type, double now_s) = 0;
};

}  // namespace irl::agent::irl
