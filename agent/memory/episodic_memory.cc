#include "agent/memory/episodic_memory.h"

namespace irl::agent::memory {

void EpisodicMemory::RecordBeforeAction(const WorkingMemory& wm, const std::string& action, double now_s) {
  Episode e;
  e.index = static_cast<int>(episodes_.size());
  e.start_s = last_end_s_;
  e.end_s = now_s;
  e.next_action = action;
  e.snapshot = wm;
  episodes_.push_back(std::move(e));
  last_end_s_ = now_s;
}

std::optional<Eigen::Vector3d> EpisodicMemory::LocationBefore(const std::string& name,
                                                              const std::string& action_substring) const {
  for (auto it = episodes_.rbegin(); it != episodes_.rend(); ++it) {
    if (it->next_action.find(action_substring) == std::string::npos) continue;
    const Entity* e = it->snapshot.FindEntity(name);
    if (e && e->location_B) return e->location_B;
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> EpisodicMemory::LocationAt(const std::string& name, double t_s) const {
  std::optional<Eigen::Vector3d> found;
  for (const Episode& ep : episodes_) {
    if (ep.start_s > t_s) break;
    const Entity* e = ep.snapshot.FindEntity(name);
    if (e && e->location_B) found = e->location_B;
  }
  return found;
}

}  // namespace irl::agent::memory
