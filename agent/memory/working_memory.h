// Working memory (thesis 3.2.2): the entities the agent currently knows about and the
// predicates that hold between them. Every entity and every predicate gets a unique integer
// id (one counter for both), so that episodic snapshots, explanations and the recording can
// cross-reference them. Positions are in the robot base frame B, metres.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace irl::agent::memory {

enum class EntityKind { kSelf, kHuman, kPhysicalObject, kLocation };
const char* EntityKindName(EntityKind kind);

struct Entity {
  int id = -1;
  EntityKind kind = EntityKind::kPhysicalObject;
  std::string name;                                  // e.g. "screwdriver", "alice", "self"
  std::map<std::string, std::string> attributes;     // e.g. dominant_hand = right
  std::optional<Eigen::Vector3d> location_B;         // last known position, m
};

// A predicate instance, e.g. In(screwdriver, hand) = Predicate{"In", {id_sd, id_hand}}.
struct Predicate {
  int id = -1;
  std::string name;
  std::vector<int> args;  // entity ids
  double since_s = 0.0;   // simulated time it was asserted
};

class WorkingMemory {
 public:
  int AddEntity(EntityKind kind, const std::string& name);
  // The entity with that name (and kind), or nullptr.
  const Entity* FindEntity(const std::string& name) const;
  const Entity* Get(int id) const;
  Entity* GetMutable(int id);
  void SetLocation(int entity_id, const Eigen::Vector3d& location_B);
  void SetAttribute(int entity_id, const std::string& key, const std::string& value);

  // Asserts name(args) at time t; returns the existing id if it already holds.
  int Assert(const std::string& name, const std::vector<int>& args, double t_s);
  // Removes the predicate name(args) if it holds; returns whether it did.
  bool Retract(const std::string& name, const std::vector<int>& args);
  bool Holds(const std::string& name, const std::vector<int>& args) const;
  // Predicates of that name whose first argument is arg0 (any if arg0 < 0).
  std::vector<Predicate> Query(const std::string& name, int arg0 = -1) const;

  const std::vector<Entity>& entities() const { return entities_; }
  const std::vector<Predicate>& predicates() const { return predicates_; }
  int next_id() const { return next_id_; }

  // "In(screwdriver#3, hand#5)": for logs and explanations.
  std::string Describe(const Predicate& p) const;

 private:
  std::vector<Entity> entities_;
  std::vector<Predicate> predicates_;
  int next_id_ = 1;
};

}  // namespace irl::agent::memory
