// The decision pictures of a trust cell for report.html: per pictured decision, the gripper frame
// the failure predictor saw (runner/episode/decision_picture.h GripperFramePng) captioned with its
// label and every method's tau, and beside each wrong decision its I, L, G picture. Every wrong
// decision is pictured; of the good ones, the first good_per_subset of each subset (so the page
// stays a few hundred kB however many decisions there are). Only the report shows them.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "agent/learning/grasp_pipeline.h"
#include "agent/learning/gripper_frame.h"
#include "runner/protocols/protocol_cell.h"

namespace irl::runner::protocol_detail {

class TrustPictures {
 public:
  // demonstration: the example whose L the I, L, G pictures show; may be null.
  // height_scale_m: the frames' height scale (GripperFrameOptions::height_scale_m), for the captions.
  TrustPictures(const learning::TrainingExample* demonstration, int good_per_subset, double height_scale_m)
      : demonstration_(demonstration), good_per_subset_(good_per_subset), height_scale_m_(height_scale_m) {}

  // Whether the decision of `subset` with this label is pictured (call before making its frame).
  bool Wants(const std::string& subset, bool wrong) const;
  // Pictures the decision if Wants: a.j's "subset" and "pose" name it; tau: {method: tau}.
  void Offer(const Attempt& a, const learning::PipelineGrasp& run, const learning::GripperFrame& frame,
             const json& tau);

  // [{"kind": "success"|"failure", "frame": true|absent, "caption", "src"}] in decision order.
  const json& Pictures() const { return pictures_; }

 private:
  const learning::TrainingExample* demonstration_;
  int good_per_subset_;
  double height_scale_m_;
  std::map<std::string, int> good_;
  json pictures_ = json::array();
};

// The caption of a decision's gripper-frame picture: "wrong (KIND)" or "good", where, and the taus
// in the given order with 3 significant digits, e.g. "wrong (not held): subset pose, pose x 0.07,
// y -0.07, yaw 20; tau trustnet 0.812, map_value 0.31".
std::string TrustPictureCaption(const std::string& failure_kind, bool wrong, const json& attempt, const json& tau);

}  // namespace irl::runner::protocol_detail
