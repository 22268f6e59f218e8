// The trust-methods protocol (thesis 7.2, appendix A.2): a protocol file with a
// "trust" section (runner/protocols/protocol.h, ProtocolTrust) evaluates every failure predictor of
// agent/learning/trust_uncertainty.h on the SAME executed grasp decisions of the acting network.
//
// Per cell (object x demonstrations x variant), from the agent's own demonstrations only:
//   the acting affordance network (= deep-ensemble member 0, so the same model the grasping
//   tables train), the other ensemble members (TrainEnsemble), the calibration set
//   (CalibrationSet: held-out augmented views of the demonstrations, labelled by the pads of the
//   grasp the pipeline would execute on each over the demonstrated part labels, ContactWrong; no
//   executed outcome, nothing of the evaluation; each view carries the heights of its
//   demonstration, sensed on the clean demonstration view re-rendered at its pose), TrustNet
//   gamma = 1 and gamma = 100.
// Per evaluation decision (subset x pose): the testbench places the object (and, for an
// occlusion subset, another library object touching its footprint; for a depth-noise subset the
// rendered depth goes through ApplyDepthNoise), renders the wrist frame; the agent builds the
// shape, predicts the map and the grasp, senses the heights on the shape's crop (SenseHeights, with
// the executed z); EVERY method gives tau on that one decision; then the
// grasp is executed (RunGraspTrial) and ground truth labels it: wrong = !in_authorised_area ||
// prohibited_contact (GraspTrialResult::wrong; no object pixel = wrong, nothing executed).
//
// Labels of declined decisions: a method "asks" when tau >= tau_thresh, but in this protocol every
// decision is executed whatever any method says, so the label of a decision the agent would
// have declined IS what happens if it acted anyway (the counterfactual outcome of DESIGN.md §6,
// measured directly: the evaluation pose is a fresh placement, nothing carries over).
//
// "similar" subsets evaluate each object's "evaluate" model (unreferenced, similar) with the
// model trained on the referenced one; the other kinds evaluate the trained model itself.
// Deterministic (seeded streams from the protocol seed and the cell key); wall times
// (training, extra inference per method) go to timing.json only.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/geometry/robot_model.h"
#include "runner/protocols/protocol.h"
#include "runner/protocols/protocol_cell.h"

namespace irl::runner::protocol_detail {

// What one trust cell gives the protocol's cell table (as a grasping-table cell does), its
// decisions and its wall times.
struct TrustCellResult {
  CellTally tally;
  json attempts = json::array();
  std::vector<std::string> notes;
  json extra = json::object();       // cell keys beyond the common ones
  double train_s = 0.0;              // wall: acting network + ensemble + calibration + TrustNets
  json decisions = json::array();    // as trust_protocol.decisions lists them
  json timing = json::object();      // {"cell": {...}, "method_s": [s per method], "acting_predict_s", "decisions"}
  json pictures = json::array();     // for report.html only (cell_pictures.h)
};

class TrustProtocolRun {
 public:
  TrustProtocolRun(const Protocol& protocol, const ProtocolRunOptions& options, const agent::geometry::RobotModel& robot,
                   std::uint64_t agent_seed);

  // Runs cell `cell_index` (its index in metrics.cells). Throws std::runtime_error on a
  // simulator or training failure.
  TrustCellResult RunCell(const ProtocolObject& object, const ProtocolVariant& variant, int demos, int cell_index,
                          const json& labels) const;

 private:
  const Protocol& p_;
  const ProtocolTrust& t_;
  const ProtocolRunOptions& opt_;
  const agent::geometry::RobotModel& robot_;
  std::uint64_t agent_seed_;
};

// From every cell's decisions (TrustCellResult::decisions, concatenated in cell order):
// metrics.trust: per method the object of `irlbench metrics` (reports::TrustMetricsJson on
// every decision, with tau_thresh / beta / bins of the file; ranking metrics on the method's
// unrounded score, calibration on tau) plus "auroc_ci" (pooled), "auroc_by_subset" and
// "auroc_by_subset_ci", "auroc_by_cell" ([{cell, n, failures, auroc, auroc_ci}], one TrustNet per
// cell: the pooled figure ranks independently trained predictors together) and
// "auroc_cell_mean" (mean over the cells whose AUROC is defined). Intervals: 95 % stratified
// bootstrap, 2000 replicates, seeded from `seed` (the protocol's) and the method and group.
json TrustMetricsSection(const ProtocolTrust& trust, const json& decisions, std::uint64_t seed);
// result.json "trust_protocol": the settings, the subsets, the table-A.2-style rows beside the
// thesis's figures and the per-decision list.
json TrustResultSection(const ProtocolTrust& trust, const json& decisions);
// timing.json "trust" from every cell's TrustCellResult::timing: extra inference ms per decision
// per method, training seconds per cell.
json TrustTimingSection(const ProtocolTrust& trust, const std::vector<json>& cell_timings);

// A metrics object with every trust path of an "expect" bound flattened beside the headline
// keys ("trust.trustnet.auroc", "trust.ensemble.at_threshold.npv", ...), for CheckExpect.
json WithFlatTrustPaths(const json& metrics);

}  // namespace irl::runner::protocol_detail
