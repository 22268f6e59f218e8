#include "runner/tools/library_footprints.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace irl::runner::tools {

namespace fs = std::filesystem;

Object LoadObject(const std::filesystem::path& f, double mpp) {
  std::ifstream in(f);
  const nlohmann::json j = nlohmann::json::parse(in);
  Object o;
  o.model = j.at("model");
  for (const auto& p : j.at("parts")) {
    Part part;
    part.name = p.at("name");
    const std::string shape = p.at("shape");
    const auto size = p.at("size");
    const double x = p.at("pos")[0].get<double>() / mpp, y = -p.at("pos")[1].get<double>() / mpp;
    const bool lying = p.contains("euler_deg") && std::abs(p["euler_deg"][1].get<double>()) > 45;
    Primitive prim;
    prim.centre = {x, y};
    if (shape == "box") {
      prim.half = {size[0].get<double>() / mpp, size[1].get<double>() / mpp};
      part.primitives.push_back(prim);
    } else if (shape == "sphere" || (shape == "cylinder" && !lying)) {
      prim.kind = Primitive::Kind::kDisc;
      prim.half = {size[0].get<double>() / mpp, size[0].get<double>() / mpp};
      part.primitives.push_back(prim);
    } else if (shape == "cylinder" || shape == "capsule") {  // lying along x
      prim.half = {size[1].get<double>() / mpp, size[0].get<double>() / mpp};
      part.primitives.push_back(prim);
      if (shape == "capsule")
        for (double sgn : {-1.0, 1.0}) {
          Primitive cap;
          cap.kind = Primitive::Kind::kDisc;
          cap.centre = {x + sgn * size[1].get<double>() / mpp, y};
          cap.half = {size[0].get<double>() / mpp, size[0].get<double>() / mpp};
          part.primitives.push_back(cap);
        }
    } else {
      throw std::runtime_error(f.string() + ": unsupported part shape " + shape);
    }
    o.parts.push_back(part);
  }
  return o;
}

Eigen::Vector2d Centroid(const Object& o) {
  Eigen::Vector2d c(0, 0);
  double a = 0;
  for (const Part& p : o.parts)
    for (const Primitive& q : p.primitives) {
      const double area =
          q.kind == Primitive::Kind::kDisc ? M_PI * q.half.x() * q.half.x() : 4 * q.half.x() * q.half.y();
      c += area * q.centre;
      a += area;
    }
  return c / a;
}

PlacedShape Place(const Object& o, double yaw, Eigen::Vector2d offset) {
  PlacedShape s;
  const Eigen::Vector2d c = Centroid(o);
  for (const Part& p : o.parts)
    for (Primitive q : p.primitives) {
      q.centre -= c;
      s.primitives.push_back(q);
    }
  s.position = Eigen::Vector2d(31.5, 31.5) + offset;
  s.yaw_rad = yaw;
  return s;
}

int PartAt(const Object& o, const PlacedShape& placed, int col, int row) {
  const double c = std::cos(placed.yaw_rad), s = std::sin(placed.yaw_rad);
  const Eigen::Vector2d d(col - placed.position.x(), row - placed.position.y());
  const Eigen::Vector2d q = Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y()) + Centroid(o);
  int hit = -1;
  for (std::size_t i = 0; i < o.parts.size(); ++i)
    for (const Primitive& p : o.parts[i].primitives)
      if (Inside(p, q)) hit = static_cast<int>(i);  // later parts are drawn on top
  return hit;
}

std::vector<Object> LoadLibrary(const fs::path& dir, double mpp) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Object> out;
  for (const fs::path& f : files) out.push_back(LoadObject(f, mpp));
  return out;
}

}  // namespace irl::runner::tools
