// What the leaves of the agent's behaviour trees act on: the agent itself (memories,
// perception, motors). A leaf is a class registered under its type (skill_leaves.h) that keeps
// its parameters, so trees round-trip through JSON; it asks the context the one question or
// runs the one operation its type names. Implemented by IrlAgent; tests use a fake.
#pragma once

#include <string>

#include "agent/bt/node.h"

namespace irl::agent::cognition {

class SkillContext {
 public:
  virtual ~SkillContext() = default;

  // Conditions (never running). Symbols are the leaf's parameters ("" if absent).
  virtual bool KnowsHuman() = 0;                                 // the person is characterised
  virtual bool KnowsGoal(const std::string& task) = 0;           // the task's goal is known
  virtual bool KnowsObject(const std::string& object) = 0;       // an appearance model exists
  virtual bool GoalHolds(const std::string& goal) = 0;           // "In(screwdriver, hand)" holds
  virtual bool IsHolding(const std::string& object) = 0;
  virtual bool IsHoldingSomething() = 0;
  virtual bool SeesObject(const std::string& object) = 0;        // in the scene model
  virtual bool IsHuman(const std::string& human) = 0;            // "human_1" is in front
  virtual bool HasAffordance(const std::string& human, const std::string& object) = 0;
  virtual bool Delivered(const std::string& location) = 0;       // the last release went there
  // The bin looked empty on the agent's own last heightmap of it (the skill binpick).
  virtual bool BinEmpty(const std::string& location) = 0;

  // Actions at simulated time now_s (s); `first` on the first tick of a run. Each returns
  // running, success or failure.
  virtual bt::Status TrustsGrasp(const std::string& human, const std::string& object, double now_s,
                                 bool first) = 0;
  virtual bt::Status Grasp(const std::string& human, const std::string& object, double now_s, bool first) = 0;
  virtual bt::Status MoveTo(const std::string& location, double now_s, bool first) = 0;
  virtual bt::Status OpenGripper(double now_s, bool first) = 0;
  virtual bt::Status Retreat(double now_s, bool first) = 0;
  // Clears the bin with the learned push-and-grasp policy (thesis 4.2): success once the agent
  // sees it empty, failure at its move budget or without a bin to clear.
  virtual bt::Status ClearBin(const std::string& location, double now_s, bool first) = 0;
  // The running action of this leaf type was interrupted.
  virtual void HaltAction(const std::string& type, double now_s) = 0;
};

}  // namespace irl::agent::cognition
