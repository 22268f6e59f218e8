// Pinhole camera geometry in the OpenCV optical frame C (+z forward along the optical axis,
// +x right, +y down). Pixel (u, v) = (column, row) in the convention of io::Intrinsics
// (cx, cy); no distortion. Depth = z in C, metres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "sim/io/types.h"

namespace irl::agent::geometry {

// Point in C seen at pixel (u, v) with depth `depth_m` along the optical axis.
Eigen::Vector3d PixelToCamera(double u, double v, double depth_m, const io::Intrinsics& intrinsics);

// Same point in B, given the camera pose X_BC (ForwardKinematics(..., kWristCamera)).
Eigen::Vector3d PixelToBase(double u, double v, double depth_m, const io::Intrinsics& intrinsics,
                            const Eigen::Isometry3d& X_BC);

// Pixel (u, v) of a point in C; nullopt when the point is not in front (z <= 0).
std::optional<Eigen::Vector2d> ProjectToPixel(const Eigen::Vector3d& p_C,
                                              const io::Intrinsics& intrinsics);

// Unit ray direction in C through pixel (u, v).
Eigen::Vector3d PixelRay(double u, double v, const io::Intrinsics& intrinsics);

}  // namespace irl::agent::geometry
