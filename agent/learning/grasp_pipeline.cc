#include "agent/learning/grasp_pipeline.h"

namespace irl::agent::learning {

GraspPipelineOptions PipelineOnTable(double table_z_B) {
  GraspPipelineOptions o;
  o.shape.table_z_B = table_z_B;
  o.height.table_z_B = table_z_B;
  return o;
}

PipelineGrasp RunGraspPipeline(const AffordanceModel& model, const io::RgbdFrame& frame,
                               const Eigen::Isometry3d& X_BC, const GraspPipelineOptions& options) {
  PipelineGrasp out;
  out.shape = ShapeFromDepth(frame, X_BC, options.shape, options.centre_px);
  out.map = model.Predict(out.shape);
  out.pixel = GraspFromMap(out.shape, out.map, options.pixel);
  if (!out.pixel.valid) return out;
  out.grasp = ToBaseGrasp(out.pixel, frame, X_BC, options.height);
  if (options.closing_theta_B) out.grasp->theta = *options.closing_theta_B;
  return out;
}

}  // namespace irl::agent::learning
