#include "agent/cognition/perception_io.h"

#include "agent/perception/fingertip_detector.h"
#include "agent/perception/hand_detector.h"
#include "agent/perception/tag_detector.h"

namespace irl::agent::cognition {

std::vector<int> DetectTagIds(const io::RgbdFrame& wrist, const Eigen::Isometry3d& X_BC) {
  static const perception::TagDetector detector;
  std::vector<int> ids;
  for (const perception::TagDetection& t : detector.Detect(wrist, X_BC)) ids.push_back(t.id);
  return ids;
}

FingertipPositions LocateFingertips(const io::RgbdFrame& wrist, const Eigen::Isometry3d& X_BC) {
  const perception::Fingertips f = perception::DetectFingertips(wrist, X_BC);
  FingertipPositions out;
  if (f.thumb.visible) out.thumb_B = f.thumb.p_B;
  if (f.index.visible) out.index_B = f.index.p_B;
  return out;
}

HandPositions LocateHands(const io::RgbdFrame& scene, const Eigen::Isometry3d& X_BS, double table_z_B) {
  perception::HandDetectorOptions options;
  options.table_z_B = table_z_B;
  const perception::Hands h = perception::DetectHands(scene, X_BS, options);
  return {h.left_B, h.right_B};
}

}  // namespace irl::agent::cognition
