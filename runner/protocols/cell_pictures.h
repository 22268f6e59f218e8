// The decision pictures of a protocol cell for report.html (runner/episode/decision_picture.h):
// its first success and its first failure, over every training seed (a trust cell: every
// subset; a clutter cell: every layout and round) in evaluation order, each showing the
// evaluated I, G, grasp and pads with the L of the cell's first demonstration.
// Only the report shows them: result.json and every verdict are computed without them.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "agent/learning/grasp_pipeline.h"
#include "runner/protocols/protocol_cell.h"

namespace irl::runner::protocol_detail {

class CellPictures {
 public:
  // demonstration: the example whose L the pictures show; may be null (an empty L panel).
  explicit CellPictures(const learning::TrainingExample* demonstration) : demonstration_(demonstration) {}

  // Renders the attempt if it is the cell's first success or first failure so far. a.j's
  // "subset", "pose" (or "layout" and "target") and "training_seed" name it in the caption.
  void Offer(const Attempt& a, const learning::PipelineGrasp& run);

  // [{"kind": "success"|"failure", "caption", "src": data URI}], the success first.
  json Pictures() const;

 private:
  const learning::TrainingExample* demonstration_;
  std::optional<json> success_, failure_;
};

}  // namespace irl::runner::protocol_detail
