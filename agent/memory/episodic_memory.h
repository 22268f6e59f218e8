// Episodic memory (thesis 3.2.3): a snapshot of the working memory between two robot
// actions, so the agent can answer questions about the past such as "where was the wrench
// before I took it". Simulated time only.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/memory/working_memory.h"

namespace irl::agent::memory {

struct Episode {
  int index = 0;               // 0, 1, 2, ... in time order
  double start_s = 0.0;        // when the previous action ended (or the memory began)
  double end_s = 0.0;          // when the next action started
  std::string next_action;     // e.g. "pickup(wrench)"; empty for the still-open episode
  WorkingMemory snapshot;      // the working memory as it was during this episode
};

class EpisodicMemory {
 public:
  // Closes the current episode: the snapshot of `wm` taken just before `action` starts.
  void RecordBeforeAction(const WorkingMemory& wm, const std::string& action, double now_s);

  const std::vector<Episode>& episodes() const { return episodes_; }

  // Where entity `name` was in the last episode that ended with an action whose text
  // contains `action_substring` (e.g. "pickup(wrench)"): "where was it before I took it".
  std::optional<Eigen::Vector3d> LocationBefore(const std::string& name,
                                                const std::string& action_substring) const;
  // The last known location of `name` at or before time t_s.
  std::optional<Eigen::Vector3d> LocationAt(const std::string& name, double t_s) const;

 private:
  std::vector<Episode> episodes_;
  double last_end_s_ = 0.0;
};

}  // namespace irl::agent::memory
