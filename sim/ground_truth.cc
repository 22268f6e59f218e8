#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>

#include "sim/world_spec.h"

namespace irl::sim {
namespace {

Eigen::Isometry3d Pose(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = mat[3 * r + c];
  X.linear() = R;
  return X;
}

// Lowest point the finger links reach below the TCP, plus a margin above the table.
constexpr double kFingerBelowTcp = 0.010;
constexpr double kTableClearance = 0.003;
constexpr double kStroke = 0.085;

}  // namespace

std::vector<PadContact> PadContacts(const World& world, const SimState& state) {
  std::vector<PadContact> out;
  const mjData* d = state.data();
  const auto& objects = world.objects();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (int side = 0; side < 2; ++side) {
      const int pad = side == 0 ? c.geom1 : c.geom2;
      const int other = side == 0 ? c.geom2 : c.geom1;
      std::string pad_name;
      if (pad == world.left_pad_geom()) pad_name = "left";
      else if (pad == world.right_pad_geom()) pad_name = "right";
      else continue;
      for (std::size_t o = 0; o < objects.size(); ++o) {
        const auto& g = objects[o].part_geoms;
        const auto it = std::find(g.begin(), g.end(), other);
        if (it != g.end()) {
          out.push_back({pad_name, static_cast<int>(o), objects[o].part_names[it - g.begin()]});
        }
      }
    }
  }
  return out;
}

Eigen::Isometry3d BodyPose(const World& world, const SimState& state, int body) {
  return Pose(state.data()->xpos + 3 * body, state.data()->xmat + 9 * body);
}

Eigen::Isometry3d BaseInWorld(const World& world, const SimState& state) {
  return BodyPose(world, state, world.base_body());
}

Eigen::Isometry3d CameraPose(const World& world, const SimState& state, int camera) {
  return Pose(state.data()->cam_xpos + 3 * camera, state.data()->cam_xmat + 9 * camera);
}

Eigen::Isometry3d OpticalCameraPoseInBase(const World& world, const SimState& state, int camera) {
  Eigen::Isometry3d X_WC = CameraPose(world, state, camera);
  X_WC.linear() = X_WC.linear() * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return BaseInWorld(world, state).inverse() * X_WC;
}

Eigen::Isometry3d SceneCameraPoseInBase(const World& world, const SimState& state) {
  return OpticalCameraPoseInBase(world, state, world.scene_camera());
}

Eigen::Isometry3d SitePose(const World& world, const SimState& state, int site) {
  return Pose(state.data()->site_xpos + 3 * site, state.data()->site_xmat + 9 * site);
}

Eigen::Isometry3d GeomPose(const World& world, const SimState& state, int geom) {
  return Pose(state.data()->geom_xpos + 3 * geom, state.data()->geom_xmat + 9 * geom);
}

double GeomHalfExtent(const World& world, const SimState& state, int geom, const Eigen::Vector3d& u) {
  const mjModel* m = world.model();
  const Eigen::Isometry3d X = GeomPose(world, state, geom);
  const Eigen::Vector3d ul = X.linear().transpose() * u;  // u in the geom frame
  const mjtNum* s = m->geom_size + 3 * geom;
  switch (m->geom_type[geom]) {
    case mjGEOM_SPHERE: return s[0];
    case mjGEOM_CAPSULE: return s[0] + s[1] * std::abs(ul.z());
    case mjGEOM_CYLINDER:
      return s[0] * std::sqrt(std::max(0.0, 1.0 - ul.z() * ul.z())) + s[1] * std::abs(ul.z());
    case mjGEOM_ELLIPSOID:
      return std::sqrt(std::pow(s[0] * ul.x(), 2) + std::pow(s[1] * ul.y(), 2) +
                       std::pow(s[2] * ul.z(), 2));
    default:  // box
      return s[0] * std::abs(ul.x()) + s[1] * std::abs(ul.y()) + s[2] * std::abs(ul.z());
  }
}

double GeomSurfaceDistance(const World& world, const SimState& state, int geom, const Eigen::Vector3d& p_W) {
  const mjModel* m = world.model();
  const Eigen::Isometry3d X = GeomPose(world, state, geom);
  const Eigen::Vector3d p = X.inverse() * p_W;  // p in the geom frame
  const mjtNum* s = m->geom_size + 3 * geom;
  switch (m->geom_type[geom]) {
    case mjGEOM_SPHERE: return p.norm() - s[0];
    case mjGEOM_CAPSULE: {
      const Eigen::Vector3d on_axis(0.0, 0.0, std::clamp(p.z(), -s[1], s[1]));
      return (p - on_axis).norm() - s[0];
    }
    case mjGEOM_CYLINDER: {
      const double radial = std::hypot(p.x(), p.y()) - s[0];
      const double axial = std::abs(p.z()) - s[1];
      return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)) + std::min(std::max(radial, axial), 0.0);
    }
    case mjGEOM_ELLIPSOID: {
      const double n = p.norm();
      if (n < 1e-12) return -std::min({s[0], s[1], s[2]});
      return n - GeomHalfExtent(world, state, geom, X.linear() * (p / n));
    }
    default: {  // box
      const Eigen::Vector3d q = p.cwiseAbs() - Eigen::Vector3d(s[0], s[1], s[2]);
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
  }
}

bool GraspForPart(const World& world, const SimState& state, int object, const std::string& part,
                  io::Grasp* grasp_B, double* width_m) {
  const ObjectIds& ids = world.objects().at(object);
  const auto it = std::find(ids.part_names.begin(), ids.part_names.end(), part);
  if (it == ids.part_names.end()) return false;
  const int geom = ids.part_geoms[it - ids.part_names.begin()];
  // Narrowest horizontal direction, searched in 0.5° steps over [0, 180°).
  double best_width = 1e9, best_theta = 0.0;
  for (int k = 0; k < 360; ++k) {
    const double th = k * M_PI / 360.0;
    const double w = 2.0 * GeomHalfExtent(world, state, geom, {std::cos(th), std::sin(th), 0.0});
    if (w < best_width - 1e-12) {
      best_width = w;
      best_theta = th;
    }
  }
  if (width_m) *width_m = best_width;
  const Eigen::Vector3d centre_W = GeomPose(world, state, geom).translation();
  Eigen::Vector3d tcp_W = centre_W;
  tcp_W.z() = std::max(tcp_W.z(), kTableTopZ + kFingerBelowTcp + kTableClearance);
  const Eigen::Isometry3d X_WB = BaseInWorld(world, state);
  const Eigen::Vector3d tcp_B = X_WB.inverse() * tcp_W;
  const Eigen::Vector3d dir_B = X_WB.linear().transpose() *
                                Eigen::Vector3d(std::cos(best_theta), std::sin(best_theta), 0.0);
  grasp_B->x = tcp_B.x();
  grasp_B->y = tcp_B.y();
  grasp_B->z = tcp_B.z();
  grasp_B->theta = std::atan2(dir_B.y(), dir_B.x());
  return best_width < kStroke - 0.004;
}

}  // namespace irl::sim
