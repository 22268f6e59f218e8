#include "agent/perception/proto_object_tracker.h"

#include <algorithm>
#include <tuple>

namespace irl::agent::perception {

std::vector<int> ProtoObjectTracker::Update(const std::vector<ProtoObject>& detections) {
  // All (distance, track, detection) pairs within the gate, nearest first.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    for (std::size_t d = 0; d < detections.size(); ++d) {
      const double dist = (tracks_[t].last.centroid_B - detections[d].centroid_B).head<2>().norm();
      if (dist <= gate_m_) pairs.emplace_back(dist, t, d);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> ids(detections.size(), 0);
  std::vector<bool> track_used(tracks_.size(), false);
  for (const auto& [dist, t, d] : pairs) {
    if (track_used[t] || ids[d] != 0) continue;
    track_used[t] = true;
    ids[d] = tracks_[t].id;
    tracks_[t].last = detections[d];
    tracks_[t].missed = 0;
  }
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (!track_used[t]) ++tracks_[t].missed;
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [this](const Track& tr) { return tr.missed > max_missed_; }),
                tracks_.end());
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (ids[d] != 0) continue;
    Track tr;
    tr.id = next_id_++;
    tr.last = detections[d];
    tracks_.push_back(tr);
    ids[d] = tr.id;
  }
  return ids;
}

}  // namespace irl::agent::perception
