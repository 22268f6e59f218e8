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

// Every intermediate of one run, for the trust methods that score the decision (I, G, pixel).
struct PipelineGrasp {
  ShapeImage shape;                // I
  GraspMap map;                    // G = Predict(I)
  GraspPixel pixel;                // argmax of G over the object pixels, PCA angle
  std::optional<io::Grasp> grasp;  // g in B; none when the shape has no object pixel
};

PipelineGrasp RunGraspPipeline(const AffordanceModel& model, const io::RgbdFrame& frame,
                               const Eigen::Isometry3d& X_BC, const GraspPipelineOptions& options);

}  // namespace irl::agent::learning
