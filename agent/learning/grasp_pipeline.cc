#include "agent/learning/grasp_pipeline.h"

namespace irl::agent::learning {

GraspPipelineOptions PipelineOnTable(double table_z_B) {
  GraspPipelineOptions o;
  o.shape.table_z_B = table_z_B;
  o.height.table_z_B = table_z_B;
  return o;
}

GraspDecision DecideGrasp(const ShapeImage& shape, const GraspMap& map, const GraspPipelineOptions& options) {
  GraspDecision out;
  bool thesis = options.rule == GraspRule::kThesisArgmaxPca;
  if (!thesis) {
    const GripperGrasp g = GripperAwareGrasp(shape, map, options.gripper);
    if (g.pixel.valid) {
      out.pixel = g.pixel;
      out.pads = g.pads;
      out.accepted = g.accepted;
    } else {
      thesis = true;
      out.fell_back = shape.ObjectPixels() > 0;
    }
  }
  if (thesis) {
    out.pixel = GraspFromMap(shape, map, options.pixel);
    if (out.pixel.valid) {
      const PadClosing c = ClosePads(shape, Eigen::Vector2d(out.pixel.col, out.pixel.row),
                                     out.pixel.closing_angle_rad, options.gripper.gripper);
      if (c.feasible) out.pads = c.pads;
    }
  }
  return out;
}

PipelineGrasp RunGraspPipeline(const AffordanceModel& model, const io::RgbdFrame& frame,
                               const Eigen::Isometry3d& X_BC, const GraspPipelineOptions& options) {
  PipelineGrasp out;
  out.shape = ShapeFromDepth(frame, X_BC, options.shape, options.centre_px);
  out.map = model.Predict(out.shape);
  GraspDecision d = DecideGrasp(out.shape, out.map, options);
  out.pixel = d.pixel;
  out.pads = d.pads;
  out.accepted = d.accepted;
  out.fell_back = d.fell_back;
  if (!out.pixel.valid) return out;
  out.grasp = ToBaseGrasp(out.pixel, frame, X_BC, options.height);
  return out;
}

}  // namespace irl::agent::learning
