// The practice variant of the trust protocol (method trustnet_practice): before the evaluation, the
// agent of a cell executes K grasps of its own on a clean table (only the trained object, no
// occluder, no depth noise), at poses from their own seeded stream that keep clear of every
// evaluation and demonstration pose; it labels each by what it senses (the gripper's grasp check,
// GraspTrialResult::sensed_success: wrong = no grasp, or the gripper closed on nothing after the
// lift; never the ground truth) and Platt-scales its gamma = 1 TrustNet's logit to those labels
// (agent/learning/platt_scaling.h). The ground-truth label of each practice grasp is kept for the
// reader of result.json only. Wall time goes to timing.json.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/learning/platt_scaling.h"
#include "agent/learning/trust_net.h"
#include "runner/protocols/protocol_cell.h"

namespace irl::runner::protocol_detail {

// Poses are at least this far (m, on the table) from every excluded pose.
inline constexpr double kPracticeClearanceM = 0.02;

// `count` poses from the stream io::MakeStream(seed): x, y uniform in the bounding box of
// `excluded` (its positions; the workspace square when it is empty), yaw uniform in [0, 360); a draw
// within clearance_m of an excluded position is redrawn. Throws std::runtime_error when 1000 draws
// in a row find no room.
std::vector<ProtocolPose> PracticePoses(std::uint64_t seed, int count, const std::vector<ProtocolPose>& excluded,
                                        double clearance_m = kPracticeClearanceM);

// The poses practice keeps clear of: the protocol's demonstration poses and every trust subset's
// evaluation poses.
std::vector<ProtocolPose> PracticeExcludedPoses(const Protocol& p);

// The seed of a cell's practice poses: io::StreamSeed(protocol seed, "protocol.trust.practice.<key>"),
// key = the cell's training key (disjoint from the evaluation streams "protocol.trust.<subset>...").
std::uint64_t PracticeSeed(const Protocol& p, const std::string& key);

struct PracticeResult {
  agent::learning::PlattScaling platt;
  std::vector<double> logits;       // the TrustNet's logit of each practice decision
  std::vector<bool> sensed_wrong;   // the agent's label
  int truly_wrong = 0;              // ground truth, for the reader only
  // result.json: {grasps, sensed_wrong, truly_wrong, labels_agree (sensed = true label), platt {a, b},
  // decisions [{pose, logit, sensed_wrong, wrong (ground truth)}]}
  json j = json::object();
  double seconds = 0.0;             // wall: the K trials and the fit
};

// Runs the practice of a cell: object 0 of `cell` at each of `poses` (every other object parked),
// the grasp pipeline (`grasp`), the net's logit with the sensed heights, the grasp executed and
// sensed; then the Platt fit. `prefs` judges the ground truth only.
PracticeResult RunPractice(Cell& cell, const std::vector<ProtocolPose>& poses, int objects,
                           const agent::learning::AffordanceModel& model, const agent::learning::TrustNet& net,
                           const agent::learning::GraspPipelineOptions& grasp,
                           const std::map<std::string, PartPreference>& prefs, double prior);

}  // namespace irl::runner::protocol_detail
