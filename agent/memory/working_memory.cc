#include "agent/memory/working_memory.h"

#include <algorithm>
#include <stdexcept>

namespace irl::agent::memory {

const char* EntityKindName(EntityKind kind) {
  switch (kind) {
    case EntityKind::kSelf: return "Self";
    case EntityKind::kHuman: return "Human";
    case EntityKind::kPhysicalObject: return "PhysicalObject";
    case EntityKind::kLocation: return "Location";
  }
  return "PhysicalObject";
}

int WorkingMemory::AddEntity(EntityKind kind, const std::string& name) {
  Entity e;
  e.id = next_id_++;
  e.kind = kind;
  e.name = name;
  entities_.push_back(e);
  return e.id;
}

const Entity* WorkingMemory::FindEntity(const std::string& name) const {
  for (const Entity& e : entities_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const Entity* WorkingMemory::Get(int id) const {
  for (const Entity& e : entities_) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

Entity* WorkingMemory::GetMutable(int id) {
  for (Entity& e : entities_) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

void WorkingMemory::SetLocation(int entity_id, const Eigen::Vector3d& location_B) {
  Entity* e = GetMutable(entity_id);
  if (!e) throw std::out_of_range("WorkingMemory: no entity #" + std::to_string(entity_id));
  e->location_B = location_B;
}

void WorkingMemory::SetAttribute(int entity_id, const std::string& key, const std::string& value) {
  Entity* e = GetMutable(entity_id);
  if (!e) throw std::out_of_range("WorkingMemory: no entity #" + std::to_string(entity_id));
  e->attributes[key] = value;
}

int WorkingMemory::Assert(const std::string& name, const std::vector<int>& args, double t_s) {
  for (int a : args) {
    if (!Get(a)) throw std::out_of_range("WorkingMemory: predicate " + name + " names no entity #" + std::to_string(a));
  }
  for (const Predicate& p : predicates_) {
    if (p.name == name && p.args == args) return p.id;
  }
  Predicate p;
  p.id = next_id_++;
  p.name = name;
  p.args = args;
  p.since_s = t_s;
  predicates_.push_back(p);
  return p.id;
}

bool WorkingMemory::Retract(const std::string& name, const std::vector<int>& args) {
  const auto it = std::find_if(predicates_.begin(), predicates_.end(),
                               [&](const Predicate& p) { return p.name == name && p.args == args; });
  if (it == predicates_.end()) return false;
  predicates_.erase(it);
  return true;
}

bool WorkingMemory::Holds(const std::string& name, const std::vector<int>& args) const {
  return std::any_of(predicates_.begin(), predicates_.end(),
                     [&](const Predicate& p) { return p.name == name && p.args == args; });
}

std::vector<Predicate> WorkingMemory::Query(const std::string& name, int arg0) const {
  std::vector<Predicate> out;
  for (const Predicate& p : predicates_) {
    if (p.name == name && (arg0 < 0 || (!p.args.empty() && p.args[0] == arg0))) out.push_back(p);
  }
  return out;
}

std::string WorkingMemory::Describe(const Predicate& p) const {
  std::string s = p.name + "(";
  for (std::size_t i = 0; i < p.args.size(); ++i) {
    const Entity* e = Get(p.args[i]);
    if (i) s += ", ";
    s += (e ? e->name : std::string("?")) + "#" + std::to_string(p.args[i]);
  }
  return s + ")";
}

}  // namespace irl::agent::memory
