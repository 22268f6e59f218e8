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
  bool thesis = options.rule == GraspRule::kThesisArgmaxPca;
  if (!thesis) {
    const GripperGrasp g = GripperAwareGrasp(out.shape, out.map, options.gripper);
    if (g.pixel.valid) {
      out.pixel = g.pixel;
      out.pads = g.pads;
      out.accepted = g.accepted;
    } else {
      thesis = true;
      out.fell_back = out.shape.ObjectPixels() > 0;
    }
  }
  if (thesis) {
    out.pixel = GraspFromMap(out.shape, out.map, options.pixel);
    if (out.pixel.valid) {
      const PadClosing c = ClosePads(out.shape, Eigen::Vector2d(out.pixel.col, out.pixel.row),
                                     out.pixel.closing_angle_rad, options.gripper.gripper);
      if (c.feasible) out.pads = c.pads;
    }
  }
  if (!out.pixel.valid) return out;
  out.grasp = ToBaseGrasp(out.pixel, frame, X_BC, options.height);
  return out;
}

}  // namespace irl::agent::learning
