// What the motion executors share while they track their own joint command q_cmd: whether the
// arm has settled on it, and one IK step of the TCP along a Cartesian line. Joints in rad, rad/s;
// poses in B, metres.
#pragma once

#include <optional>
#include <string>

#include "agent/geometry/kinematics.h"
#include "agent/motion/trajectory.h"
#include "sim/io/types.h"

namespace irl::agent {

// True when every arm joint is within position_tol_rad of q_cmd and slower than velocity_tol_rad_s.
bool ArmSettled(const io::Observation& obs, const io::JointVector& q_cmd, double position_tol_rad,
                double velocity_tol_rad_s);

// IK of the TCP at line.Sample(t_s), seeded at *q. On success *q becomes the solution and the
// result is empty; otherwise *q is unchanged and the result says why: "IK did not converge on
// the line", or "IK jumped to another branch on the line" (a joint moved more than max_step_rad).
std::optional<std::string> StepAlongLine(const geometry::RobotModel& model, const CartesianLine& line, double t_s,
                                         const geometry::IkOptions& ik, double max_step_rad, io::JointVector* q);

}  // namespace irl::agent
