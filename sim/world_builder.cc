#include "sim/world_builder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/sim_error.h"

namespace irl::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr char kCellMarker[] = "<!-- CELL -->";

// Shortest text that reads back to the same double: the XML is deterministic and exact.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Vec(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) {
    if (!s.empty()) s += ' ';
    s += Num(v);
  }
  return s;
}

struct Quat {
  double w, x, y, z;
};

Quat Mul(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Extrinsic rotations about x, then y, then z (degrees): R = Rz Ry Rx.
Quat FromEulerDeg(const std::array<double, 3>& e) {
  const double rx = e[0] * kPi / 180.0, ry = e[1] * kPi / 180.0, rz = e[2] * kPi / 180.0;
  const Quat qx{std::cos(rx / 2), std::sin(rx / 2), 0, 0};
  const Quat qy{std::cos(ry / 2), 0, std::sin(ry / 2), 0};
  const Quat qz{std::cos(rz / 2), 0, 0, std::sin(rz / 2)};
  return Mul(qz, Mul(qy, qx));
}

std::string GeomType(PartShape s) {
  switch (s) {
    case PartShape::kBox: return "box";
    case PartShape::kCylinder: return "cylinder";
    case PartShape::kCapsule: return "capsule";
    case PartShape::kSphere: return "sphere";
    case PartShape::kEllipsoid: return "ellipsoid";
  }
  return "box";
}

std::string GeomSize(const PartModel& p) {
  switch (p.shape) {
    case PartShape::kSphere: return Vec({p.size[0]});
    case PartShape::kCylinder:
    case PartShape::kCapsule: return Vec({p.size[0], p.size[1]});
    default: return Vec({p.size[0], p.size[1], p.size[2]});
  }
}

// Table, operator and scene camera: fixed cell content (W frame, metres).
std::string CellXml() {
  std::ostringstream x;
  const double top = kTableTopZ;
  x << "    <!-- table: top at z = " << Num(top) << " m, x in [0.15, 1.25], y in [-0.6, 0.6] -->\n";
  x << "    <body name=\"table\" pos=\"0.7 0 " << Num(top - 0.02) << "\">\n"
    << "      <geom name=\"table_top\" type=\"box\" size=\"0.55 0.6 0.02\" rgba=\"0.72 0.62 0.48 1\""
       " contype=\"1\" conaffinity=\"3\" friction=\"0.8 0.005 0.0001\"/>\n";
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.55, 0.55}) {
      x << "      <geom type=\"box\" pos=\"" << Vec({sx, sy, -(top - 0.02) / 2 - 0.01})
        << "\" size=\"" << Vec({0.03, 0.03, (top - 0.04) / 2}) << "\" rgba=\"0.4 0.35 0.3 1\""
        << " contype=\"0\" conaffinity=\"0\"/>\n";
    }
  }
  x << "    </body>\n";
  // Scene camera: fixed, sees the table and the operator. targetbody keeps it aimed.
  x << "    <body name=\"scene_target\" pos=\"0.95 0 0.95\"/>\n";
  x << "    <camera name=\"scene\" mode=\"targetbody\" target=\"scene_target\" pos=\"0.35 -2.1 1.9\""
       " fovy=\"50\"/>\n";
  // Operator: a standing person across the table, facing the robot (-x). Visual only; the
  // hands are mocap bodies that later operators move (pointing, demonstrations, hand-over).
  x << "    <body name=\"operator\" pos=\"1.6 0 0\">\n"
    << "      <geom name=\"operator_legs\" type=\"capsule\" fromto=\"0 0 0.1 0 0 0.85\" size=\"0.12\""
       " rgba=\"0.2 0.25 0.45 1\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "      <geom name=\"operator_torso\" type=\"capsule\" fromto=\"0 0 0.95 0 0 1.40\" size=\"0.17\""
       " rgba=\"0.15 0.45 0.3 1\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "      <geom name=\"operator_head\" type=\"sphere\" pos=\"0 0 1.68\" size=\"0.11\""
       " rgba=\"0.87 0.72 0.6 1\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "    </body>\n";
  for (const char* side : {"left", "right"}) {
    const double y = std::string(side) == "left" ? -0.28 : 0.28;
    x << "    <body name=\"operator_" << side << "_hand\" mocap=\"true\" pos=\"" << Vec({1.38, y, 0.95})
      << "\">\n"
      << "      <geom name=\"operator_" << side << "_hand\" type=\"sphere\" size=\"0.045\""
         " rgba=\"0.87 0.72 0.6 1\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "    </body>\n";
  }
  return x.str();
}

// The bin's four walls (boxes on the table around K's origin, contacts like the table's) and the
// drop zone's mat (visual only). Wall geoms are named "bin_wall_<+x|-x|+y|-y>".
std::string BinXml(const BinSpec& bin) {
  std::ostringstream x;
  const double h = bin.wall_height_m, t = bin.wall_thickness_m, a = bin.inner_half_size_m;
  x << "    <!-- bin: walls' inner faces at +-" << Num(a) << " m about the workspace centre, " << Num(h)
    << " m high -->\n";
  x << "    <body name=\"bin\" pos=\"" << Vec({kWorkspaceCentreX, kWorkspaceCentreY, kTableTopZ}) << "\">\n";
  struct Wall {
    const char* name;
    double cx, cy, hx, hy;
  };
  // The x walls span the full outer width, the y walls fit between them.
  const Wall walls[] = {{"+x", a + t / 2, 0, t / 2, a + t}, {"-x", -a - t / 2, 0, t / 2, a + t},
                        {"+y", 0, a + t / 2, a, t / 2},     {"-y", 0, -a - t / 2, a, t / 2}};
  for (const Wall& w : walls) {
    x << "      <geom name=\"bin_wall_" << w.name << "\" type=\"box\" pos=\"" << Vec({w.cx, w.cy, h / 2})
      << "\" size=\"" << Vec({w.hx, w.hy, h / 2}) << "\" rgba=\"0.3 0.42 0.6 1\""
      << " contype=\"1\" conaffinity=\"3\" friction=\"0.8 0.005 0.0001\"/>\n";
  }
  x << "      <geom name=\"drop_zone\" type=\"box\" pos=\""
    << Vec({bin.drop_zone_centre_x_K, bin.drop_zone_centre_y_K, 0.0005}) << "\" size=\""
    << Vec({bin.drop_zone_half_size_m, bin.drop_zone_half_size_m, 0.0005})
    << "\" rgba=\"0.25 0.55 0.3 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  x << "    </body>\n";
  return x.str();
}

std::string ObjectXml(const ObjectInstance& obj) {
  std::ostringstream x;
  const double yaw = obj.yaw_deg * kPi / 180.0;
  const bool resting = obj.z == 0.0 && obj.roll_deg == 0.0 && obj.pitch_deg == 0.0;
  const Quat q_WO = resting ? Quat{std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)}
                            : FromEulerDeg({obj.roll_deg, obj.pitch_deg, obj.yaw_deg});
  x << "    <body name=\"" << ObjectBodyName(obj.id) << "\" pos=\""
    << Vec({kWorkspaceCentreX + obj.x, kWorkspaceCentreY + obj.y, kTableTopZ + 0.001 + obj.z})
    << "\" quat=\"" << Vec({q_WO.w, q_WO.x, q_WO.y, q_WO.z}) << "\">\n";
  x << "      <freejoint name=\"" << ObjectBodyName(obj.id) << "\"/>\n";
  for (const PartModel& p : obj.model.parts) {
    const Quat q = FromEulerDeg(p.euler_deg);
    // condim 6: torsional and rolling friction keep round objects from rolling away.
    x << "      <geom name=\"" << PartGeomName(obj.id, p.name) << "\" type=\"" << GeomType(p.shape)
      << "\" size=\"" << GeomSize(p) << "\" pos=\"" << Vec({p.pos[0], p.pos[1], p.pos[2]})
      << "\" quat=\"" << Vec({q.w, q.x, q.y, q.z}) << "\" rgba=\""
      << Vec({p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]}) << "\" mass=\"" << Num(p.mass_kg)
      << "\" contype=\"1\" conaffinity=\"3\" condim=\"6\" friction=\""
      << Vec({obj.model.friction, 0.005, 0.0005}) << "\"/>\n";
  }
  x << "    </body>\n";
  return x.str();
}

}  // namespace

// The tag textures: <assets>/tags/ next to <assets>/robot/<robot MJCF>. The assembled MJCF
// names them without a folder ("aruco_4x4_50_3.png"); World puts the files into MuJoCo's VFS
// when it compiles, so the MJCF (and a recording) does not depend on where the checkout is.
std::filesystem::path TagTextureDir(const WorldSpec& spec) {
  namespace fs = std::filesystem;
  return (fs::absolute(fs::path(spec.robot_mjcf_path)).parent_path().parent_path() / "tags").lexically_normal();
}

std::string TagTextureName(int aruco_id) { return "aruco_4x4_50_" + std::to_string(aruco_id); }

namespace {

// Textures and materials of the props (an extra <asset> section before the worldbody).
std::string PropAssetXml(const WorldSpec& spec) {
  std::ostringstream x;
  x << "  <asset>\n";
  // Matte materials: no specular highlight to wash out the markers' colours.
  x << "    <material name=\"" << kThumbMarkerBody << "\" rgba=\"0.95 0.1 0.85 1\" specular=\"0\""
       " shininess=\"0\"/>\n";
  x << "    <material name=\"" << kIndexMarkerBody << "\" rgba=\"0.05 0.85 0.85 1\" specular=\"0\""
       " shininess=\"0\"/>\n";
  std::set<int> done;
  for (const TagSpec& tag : spec.tags) {
    if (!done.insert(tag.aruco_id).second) continue;
    const std::string name = TagTextureName(tag.aruco_id);
    const std::filesystem::path file = TagTextureDir(spec) / (name + ".png");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      throw SimError(file.string() + ": tag texture not found (tag of operator '" + tag.operator_id +
                     "'; scripts/make_tags.sh writes assets/tags/)");
    }
    x << "    <texture name=\"" << name << "\" type=\"2d\" file=\"" << name << ".png\"/>\n";
    x << "    <material name=\"" << name << "\" texture=\"" << name
      << "\" rgba=\"1 1 1 1\" specular=\"0\" shininess=\"0\"/>\n";
  }
  x << "  </asset>\n";
  return x.str();
}

// Props: identity tags and fingertip markers, mocap bodies parked below the floor.
std::string PropXml(const WorldSpec& spec) {
  std::ostringstream x;
  double park_x = 0.0;
  for (const TagSpec& tag : spec.tags) {
    x << "    <body name=\"" << TagBodyName(tag.operator_id) << "\" mocap=\"true\" pos=\""
      << Vec({park_x, 0.0, kParkedZ}) << "\">\n"
      << "      <geom name=\"" << TagBodyName(tag.operator_id) << "\" type=\"box\" size=\""
      << Vec({kTagSide / 2, kTagSide / 2, kTagThickness / 2}) << "\" material=\""
      << TagTextureName(tag.aruco_id) << "\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "    </body>\n";
    park_x += 0.2;
  }
  for (const char* marker : {kThumbMarkerBody, kIndexMarkerBody}) {
    x << "    <body name=\"" << marker << "\" mocap=\"true\" pos=\"" << Vec({park_x, 0.0, kParkedZ})
      << "\">\n"
      << "      <geom name=\"" << marker << "\" type=\"sphere\" size=\"" << Num(kFingertipMarkerRadius)
      << "\" material=\"" << marker << "\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "    </body>\n";
    park_x += 0.2;
  }
  return x.str();
}

void CheckTags(const WorldSpec& spec) {
  std::set<std::string> ids;
  for (const TagSpec& tag : spec.tags) {
    if (tag.operator_id.empty()) throw SimError("tag with an empty operator id");
    if (!ids.insert(tag.operator_id).second) {
      throw SimError("two tags for operator '" + tag.operator_id + "'");
    }
    if (tag.aruco_id < 0 || tag.aruco_id > kMaxTagId) {
      throw SimError("tag of operator '" + tag.operator_id + "': ArUco id " + std::to_string(tag.aruco_id) +
                     " outside 0.." + std::to_string(kMaxTagId) + " (the textures in assets/tags/)");
    }
  }
}

}  // namespace

std::string TagBodyName(const std::string& operator_id) { return "tag:" + operator_id; }

std::string ObjectBodyName(const std::string& object_id) { return "obj:" + object_id; }

std::string PartGeomName(const std::string& object_id, const std::string& part) {
  return "obj:" + object_id + ":" + part;
}

std::string BuildWorldXml(const WorldSpec& spec) {
  std::ifstream in(spec.robot_mjcf_path, std::ios::binary);
  if (!in) throw SimError(spec.robot_mjcf_path + ": cannot read the robot MJCF file");
  std::ostringstream buf;
  buf << in.rdbuf();
  std::string xml = buf.str();
  const auto at = xml.find(kCellMarker);
  if (at == std::string::npos) {
    throw SimError(spec.robot_mjcf_path + ": no '" + std::string(kCellMarker) +
                   "' marker in the worldbody");
  }
  CheckTags(spec);
  std::string cell = CellXml();
  if (spec.cell == CellKind::kBin) cell += BinXml(spec.bin);
  for (const ObjectInstance& obj : spec.objects) cell += ObjectXml(obj);
  // Props last: the ids of the cell's and the objects' elements do not depend on them.
  cell += PropXml(spec);
  xml.replace(at, sizeof(kCellMarker) - 1, cell);
  const auto wb = xml.find("<worldbody>");
  if (wb == std::string::npos) throw SimError(spec.robot_mjcf_path + ": no <worldbody>");
  xml.insert(wb, PropAssetXml(spec) + "\n  ");
  return xml;
}

}  // namespace irl::sim
