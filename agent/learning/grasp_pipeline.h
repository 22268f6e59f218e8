// The one grasp pipeline (thesis 4.3.3) that the agent and every protocol run:
//
//   RGB-D frame --ShapeFromDepth--> I --AffordanceModel::Predict--> G --GraspFromMap--> pixel
//   --ToBaseGrasp--> g = (x, y, z, theta) in B
//
// and, when the caller knows how the person's fingers closed (the agent's demonstrated pinch),
// the jaw-closing direction theta taken from that instead of the map's local PCA. Frames: B =
// robot base, C = camera optical frame, X_BC = camera pose in B; metres, radians; pixels as in
// affordance_learner.h.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/learning/affordance_learner.h"
#include "sim/io/types.h"

namespace irl::agent::learning {

struct GraspPipelineOptions {
  ShapeOptions shape;
  GraspFromMapOptions pixel;
  GraspHeightOptions height;
  // Crop centre in full-image pixels (u, v), e.g. a proto-object's centroid; none: the centroid
  // of every object pixel of the frame.
  std::optional<Eigen::Vector2d> centre_px;
  // The jaw-closing direction in B (rad) to execute instead of the map's PCA direction; none:
  // the PCA direction. Not normalised: theta and theta + pi close the jaws alike.
  std::optional<double> closing_theta_B;
};

// The defaults with the table-top height (in B, m) set for the shape and for the grasp height.
GraspPipelineOptions PipelineOnTable(double table_z_B);

// One finger pad's footprint on the crop where it first touches the object while the jaws close
// (an oriented rectangle in crop pixels (col, row)): for the pictures of a decision and for the
// gripper-aware grasp's scores.
struct PadPatch {
  Eigen::Vector2d centre_crop{0, 0};       // crop px
  Eigen::Vector2d closing_dir_crop{1, 0};  // unit, the direction this pad moves while closing
  double half_thickness_px = 0.0;          // along closing_dir_crop, crop px
  double half_width_px = 0.0;              // across it, crop px
};

// Every intermediate of one run, for the trust methods that score the decision (I, G, pixel).
struct PipelineGrasp {
  ShapeImage shape;                // I
  GraspMap map;                    // G = Predict(I)
  GraspPixel pixel;                // argmax of G over the object pixels, PCA angle
  std::optional<io::Grasp> grasp;  // g in B; none when the shape has no object pixel
  // The two pads' first-contact patches of the executed grasp, when the rule computes them.
  std::optional<std::array<PadPatch, 2>> pads;
};

PipelineGrasp RunGraspPipeline(const AffordanceModel& model, const io::RgbdFrame& frame,
                               const Eigen::Isometry3d& X_BC, const GraspPipelineOptions& options);

}  // namespace irl::agent::learning
