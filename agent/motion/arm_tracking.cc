#include "agent/motion/arm_tracking.h"

#include <cmath>

namespace irl::agent {

bool ArmSettled(const io::Observation& obs, const io::JointVector& q_cmd, double position_tol_rad,
                double velocity_tol_rad_s) {
  for (int i = 0; i < io::kArmDof; ++i) {
    if (std::abs(obs.joints.position[i] - q_cmd[i]) >= position_tol_rad ||
        std::abs(obs.joints.velocity[i]) >= velocity_tol_rad_s) {
      return false;
    }
  }
  return true;
}

std::optional<std::string> StepAlongLine(const geometry::RobotModel& model, const CartesianLine& line, double t_s,
                                         const geometry::IkOptions& ik_options, double max_step_rad,
                                         io::JointVector* q) {
  const geometry::IkResult ik = geometry::SolveIk(model, line.Sample(t_s), geometry::Frame::kTcp, *q, ik_options);
  if (!ik.converged) return std::string("IK did not converge on the line");
  if (geometry::MaxJointDistance(ik.q, *q) > max_step_rad) return std::string("IK jumped to another branch on the line");
  *q = ik.q;
  return std::nullopt;
}

}  // namespace irl::agent
