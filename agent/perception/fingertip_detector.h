// Fingertip markers (thesis 6.2.3): the operator wears two coloured spheres, on the thumb
// (magenta) and on the index finger (cyan); the wrist camera sees them during pointing and
// grasp demonstrations. Each marker is the largest connected component of pixels in its
// hue band (HSV, saturated enough: shading changes the value, not the hue); its 3D centre
// comes from a least-squares fit of a sphere of the known radius to the blob's
// deprojected pixels (the surface seen lies one radius in front of the centre).
// Frames: B = robot base, C = camera optical frame; metres; pixels (u, v) = (column, row).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agent/perception/proto_object_detector.h"
#include "sim/io/types.h"

namespace irl::agent::perception {

struct HueBand {
  int hue_lo = 0, hue_hi = 0;  // OpenCV hue, 0..179, inclusive (lo > hi wraps through 0)
  int min_saturation = 0;      // 0..255
  int min_value = 0;           // 0..255
};

struct FingertipMarker {
  bool visible = false;   // found whole in the image and located in 3D
  bool clipped = false;   // found, but touching the image border: p_B is not trusted
  int pixels = 0;         // area of the blob
  Eigen::Vector2d centroid_px{0, 0};
  Eigen::Vector3d p_B{0, 0, 0};   // the sphere's centre (valid when visible)
  double fit_rms_m = 0.0;         // rms distance of the blob's points to the fitted sphere
};

struct Fingertips {
  FingertipMarker thumb;
  FingertipMarker index;
};

struct FingertipDetectorOptions {
  double marker_radius_m = 0.007;  // the markers' sphere radius (prior knowledge of the props)
  HueBand thumb{143, 163, 110, 40};   // magenta, hue ~153
  HueBand index{82, 98, 110, 40};     // cyan, hue ~90
  int min_pixels = 15;                // smaller blobs are noise (or too far away)
  int border_px = 1;                  // a blob this close to the border is clipped
};

// Finds both markers in a frame seen from X_BC (the camera's optical frame in B).
Fingertips DetectFingertips(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                            const FingertipDetectorOptions& options = {});

// Centre of a sphere of known radius whose visible surface passes through points_C (camera
// frame, the camera at the origin): Gauss-Newton on sum (|p - c| - r)^2, started one radius
// behind the points' mean along the viewing ray. nullopt if there are fewer than 3 points.
// rms_m (optional) receives the fit's rms residual.
std::optional<Eigen::Vector3d> FitSphereKnownRadius(const std::vector<Eigen::Vector3d>& points_C, double radius_m,
                                                    double* rms_m = nullptr);

struct PointingOptions {
  double max_distance_m = 0.04;  // fingertip to the object's footprint, horizontally in B
  double max_height_m = 0.12;    // fingertip at most this far above the object's top
  double table_z_B = 0.0;
};

// The proto-object the index fingertip points at: the one whose footprint (oriented
// rectangle centroid_B, yaw_rad, extent_m) is horizontally nearest the fingertip, if within
// max_distance_m and the fingertip is not too high above it. Index into `objects`, or
// nullopt (fingertip not visible, or nothing near it).
std::optional<int> PointingTarget(const FingertipMarker& index_tip, const std::vector<ProtoObject>& objects,
                                  const PointingOptions& options = {});

}  // namespace irl::agent::perception
