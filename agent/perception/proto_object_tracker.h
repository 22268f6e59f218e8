// Centroid tracking of proto-objects (thesis 6.2.2: "a very simple tracking algorithm ...
// based on centroid distance"): each detection is matched to the nearest track within a
// gate, greedily by increasing distance; unmatched detections start new tracks with fresh
// ids; tracks unseen for `max_missed` updates are dropped. Deterministic.
#pragma once

#include <vector>

#include "agent/perception/proto_object_detector.h"

namespace irl::agent::perception {

struct Track {
  int id = 0;
  ProtoObject last;
  int missed = 0;  // consecutive updates without a match
};

class ProtoObjectTracker {
 public:
  explicit ProtoObjectTracker(double gate_m = 0.03, int max_missed = 5)
      : gate_m_(gate_m), max_missed_(max_missed) {}
  // Returns the track id of each detection, in the detections' order.
  std::vector<int> Update(const std::vector<ProtoObject>& detections);
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  double gate_m_;
  int max_missed_;
  int next_id_ = 1;
  std::vector<Track> tracks_;
};

}  // namespace irl::agent::perception
