// The one grasp pipeline (thesis 4.3.3) that the agent and every protocol run:
//
//   RGB-D frame --ShapeFromDepth--> I --AffordanceModel::Predict--> G --rule--> grasp pixel + closing
//   angle --ToBaseGrasp--> g = (x, y, z, theta) in B
//
// The rule (grasp_rule.h) takes the grasp from G on I:
// - kGripperAware ("gripper", the default): GripperAwareGrasp (gripper_grasp.h), the robot's own
//   2F-85 pads closed on I, the tool centred on the chord, scored by G under both pads. When the
//   gripper can close on no candidate, the thesis's pixel is executed and `pads` holds its closing
//   (if any).
// - kThesisArgmaxPca ("thesis_argmax_pca"): GraspFromMap, the argmax of G with the jaws across the
//   local PCA axis, as in the thesis; `pads` is the closing of both pads at that pixel (ClosePads)
//   when they touch the object there.
// Frames: B = robot base, C = camera optical frame, X_BC = camera pose in B; metres, radians;
// pixels as in affordance_learner.h.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/gripper_grasp.h"
#include "agent/learning/grasp_rule.h"
#include "sim/io/types.h"

namespace irl::agent::learning {

struct GraspPipelineOptions {
  ShapeOptions shape;
  GraspRule rule = GraspRule::kGripperAware;
  GraspFromMapOptions pixel;    // the thesis's rule (and the gripper rule's fallback)
  GripperGraspOptions gripper;  // the gripper-aware rule
  GraspHeightOptions height;
  // Crop centre in full-image pixels (u, v), e.g. a proto-object's centroid; none: the centroid
  // of every object pixel of the frame.
  std::optional<Eigen::Vector2d> centre_px;
};

// The defaults with the table-top height (in B, m) set for the shape and for the grasp height.
GraspPipelineOptions PipelineOnTable(double table_z_B);

// Every intermediate of one run, for the trust methods that score the decision (I, G, pixel).
struct PipelineGrasp {
  ShapeImage shape;  // I
  GraspMap map;      // G = Predict(I)
  // The executed grasp pixel and closing angle of the rule (GraspPixel::value: G at the argmax
  // for the thesis's rule, the pads' score for the gripper rule).
  GraspPixel pixel;
  std::optional<io::Grasp> grasp;  // g in B; none when the shape has no object pixel
  // The two pads' first-contact patches of the executed grasp, when they touch the object.
  std::optional<std::array<PadPatch, 2>> pads;
  // Gripper rule: whether a candidate was accepted (no pad on a pixel below min_pad_value) and
  // whether the thesis's pixel was executed because the gripper closes on no candidate.
  bool accepted = false;
  bool fell_back = false;
};

// The rule's part alone, on a shape and its map (no frame): the executed pixel, closing angle
// and pads as RunGraspPipeline chooses them (rule, pixel and gripper options of `options`), for
// the views the trust methods are calibrated on and for judging a decision.
struct GraspDecision {
  GraspPixel pixel;
  std::optional<std::array<PadPatch, 2>> pads;
  bool accepted = false;
  bool fell_back = false;
};
GraspDecision DecideGrasp(const ShapeImage& shape, const GraspMap& map, const GraspPipelineOptions& options = {});

PipelineGrasp RunGraspPipeline(const AffordanceModel& model, const io::RgbdFrame& frame,
                               const Eigen::Isometry3d& X_BC, const GraspPipelineOptions& options);

}  // namespace irl::agent::learning
