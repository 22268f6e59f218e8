#include "runner/input/object_library.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <system_error>
#include <utility>

#include "runner/input/input_error.h"
#include "runner/input/json_reader.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

struct ShapeInfo {
  const char* name;
  sim::PartShape shape;
  std::size_t size_count;    // how many entries "size" has
  const char* size_meaning;  // for messages
};

constexpr std::array<ShapeInfo, 5> kShapes{{
    {"box", sim::PartShape::kBox, 3, "3 half-sizes [x, y, z]"},
    {"cylinder", sim::PartShape::kCylinder, 2, "[radius, half-length]"},
    {"capsule", sim::PartShape::kCapsule, 2, "[radius, half-length]"},
    {"sphere", sim::PartShape::kSphere, 1, "[radius]"},
    {"ellipsoid", sim::PartShape::kEllipsoid, 3, "3 half-sizes [x, y, z]"},
}};

const NumberRange kSizeRange{0.0, 0.5, /*lo_open=*/true, /*hi_open=*/false};       // m
const NumberRange kPosRange{-0.5, 0.5, false, false};                              // m
const NumberRange kEulerRange{-360.0, 360.0, false, false};                        // deg
const NumberRange kRgbaRange{0.0, 1.0, false, false};
const NumberRange kMassRange{0.0, 10.0, /*lo_open=*/true, /*hi_open=*/false};      // kg
const NumberRange kFrictionRange{0.0, 10.0, /*lo_open=*/true, /*hi_open=*/false};  // sliding

using Vec3 = std::array<double, 3>;

// R * v with R = Rz(ez) Ry(ey) Rx(ex): extrinsic rotations about x, then y, then z (deg).
Vec3 Rotate(const std::array<double, 3>& euler_deg, const Vec3& v) {
  const double ax = euler_deg[0] * kPi / 180.0;
  const double ay = euler_deg[1] * kPi / 180.0;
  const double az = euler_deg[2] * kPi / 180.0;
  Vec3 a{v[0], std::cos(ax) * v[1] - std::sin(ax) * v[2],
         std::sin(ax) * v[1] + std::cos(ax) * v[2]};
  Vec3 b{std::cos(ay) * a[0] + std::sin(ay) * a[2], a[1],
         -std::sin(ay) * a[0] + std::cos(ay) * a[2]};
  return Vec3{std::cos(az) * b[0] - std::sin(az) * b[1],
              std::sin(az) * b[0] + std::cos(az) * b[1], b[2]};
}

// Horizontal distance (m) from O's z axis of a point given in O.
double HorizontalNorm(const Vec3& p) { return std::hypot(p[0], p[1]); }

// Horizontal bounding radius (m) about O of one part.
double PartFootprintRadius(const sim::PartModel& part) {
  const Vec3& c = part.pos;
  switch (part.shape) {
    case sim::PartShape::kSphere:
      return HorizontalNorm(c) + part.size[0];
    case sim::PartShape::kEllipsoid:
      return HorizontalNorm(c) + std::max({part.size[0], part.size[1], part.size[2]});
    case sim::PartShape::kCylinder:
    case sim::PartShape::kCapsule: {
      // Axis along the part's local z; the end points of the axis segment, plus the radius.
      const Vec3 axis = Rotate(part.euler_deg, Vec3{0.0, 0.0, part.size[1]});
      const Vec3 e1{c[0] + axis[0], c[1] + axis[1], c[2] + axis[2]};
      const Vec3 e2{c[0] - axis[0], c[1] - axis[1], c[2] - axis[2]};
      return std::max(HorizontalNorm(e1), HorizontalNorm(e2)) + part.size[0];
    }
    case sim::PartShape::kBox: {
      double r = 0.0;
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 local{(corner & 1 ? 1.0 : -1.0) * part.size[0],
                         (corner & 2 ? 1.0 : -1.0) * part.size[1],
                         (corner & 4 ? 1.0 : -1.0) * part.size[2]};
        const Vec3 d = Rotate(part.euler_deg, local);
        r = std::max(r, HorizontalNorm(Vec3{c[0] + d[0], c[1] + d[1], c[2] + d[2]}));
      }
      return r;
    }
  }
  return 0.0;
}

std::vector<std::string> ShapeNames() {
  std::vector<std::string> names;
  for (const ShapeInfo& s : kShapes) names.emplace_back(s.name);
  return names;
}

sim::PartModel ReadPart(const JsonReader& r) {
  r.ExpectObject({"name", "shape", "size", "pos", "euler_deg", "rgba", "mass_kg"});
  sim::PartModel part;
  part.name = r.At("name").Identifier();

  const JsonReader shape_reader = r.At("shape");
  const std::string shape_name = shape_reader.String();
  const ShapeInfo* info = nullptr;
  for (const ShapeInfo& s : kShapes) {
    if (shape_name == s.name) info = &s;
  }
  if (info == nullptr) {
    const std::string hint = DidYouMean(shape_name, ShapeNames());
    shape_reader.Fail("unknown shape `" + shape_name + "`;" + hint + (hint.empty() ? " " : " (") +
                      "expected one of " + JoinQuoted(ShapeNames()) + (hint.empty() ? "" : ")"));
  }
  part.shape = info->shape;

  const JsonReader size_reader = r.At("size");
  if (!size_reader.json().is_array() || size_reader.json().size() != info->size_count) {
    const std::string found = size_reader.json().is_array()
                                  ? std::to_string(size_reader.json().size()) + " numbers"
                                  : DescribeJson(size_reader.json());
    size_reader.Fail("found " + found + "; a " + info->name + " takes " + info->size_meaning +
                     " in metres");
  }
  const std::vector<double> size = size_reader.Numbers(info->size_count, kSizeRange);
  part.size = {0.0, 0.0, 0.0};
  std::copy(size.begin(), size.end(), part.size.begin());

  const std::vector<double> pos = r.At("pos").Numbers(3, kPosRange);
  std::copy(pos.begin(), pos.end(), part.pos.begin());
  if (const auto e = r.Find("euler_deg")) {
    const std::vector<double> euler = e->Numbers(3, kEulerRange);
    std::copy(euler.begin(), euler.end(), part.euler_deg.begin());
  }
  if (const auto c = r.Find("rgba")) {
    const std::vector<double> rgba = c->Numbers(4, kRgbaRange);
    std::copy(rgba.begin(), rgba.end(), part.rgba.begin());
  }
  part.mass_kg = r.At("mass_kg").Number(kMassRange);
  return part;
}

}  // namespace

sim::ObjectModel ParseObjectModel(const std::string& text, const std::string& file,
                                  const std::string& expected_model) {
  const Json root = ParseJsonText(text, file);
  const JsonReader r(root, file, "");
  r.ExpectVersionedRoot("an object model", kObjectSchemaVersion);
  r.ExpectObject({"schema_version", "model", "description", "friction", "default_grasp_part",
                  "parts"});

  sim::ObjectModel model;
  const JsonReader model_reader = r.At("model");
  model.model = model_reader.Identifier();
  if (model.model != expected_model) {
    model_reader.Fail("found `" + model.model + "`; expected `" + expected_model +
                      "` (the model name must equal the file name without .json)");
  }
  if (const auto d = r.Find("description")) model.description = d->String();
  if (const auto f = r.Find("friction")) model.friction = f->Number(kFrictionRange);

  const JsonReader parts_reader = r.At("parts");
  if (!parts_reader.json().is_array()) {
    parts_reader.Fail("expected an array, found " + DescribeJson(parts_reader.json()));
  }
  if (parts_reader.json().empty() || parts_reader.json().size() > kMaxPartsPerObject) {
    parts_reader.Fail("found " + std::to_string(parts_reader.json().size()) +
                      " parts; expected 1 to " + std::to_string(kMaxPartsPerObject) + " parts");
  }
  const std::vector<JsonReader> parts = parts_reader.Elements(1, kMaxPartsPerObject);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    sim::PartModel part = ReadPart(parts[i]);
    for (std::size_t j = 0; j < model.parts.size(); ++j) {
      if (model.parts[j].name == part.name) {
        parts[i].At("name").Fail("duplicate part name `" + part.name + "` (also parts[" +
                                 std::to_string(j) + "]); part names must be unique");
      }
    }
    model.parts.push_back(std::move(part));
  }

  const JsonReader grasp_reader = r.At("default_grasp_part");
  model.default_grasp_part = grasp_reader.String();
  const std::vector<std::string> names = PartNames(model);
  if (std::find(names.begin(), names.end(), model.default_grasp_part) == names.end()) {
    grasp_reader.Fail("`" + model.default_grasp_part + "` is not a part of `" + model.model +
                      "`;" + DidYouMean(model.default_grasp_part, names) +
                      " expected one of " + JoinQuoted(names));
  }
  return model;
}

sim::ObjectModel ReadObjectModel(const std::string& path) {
  const std::string text = ReadTextFile(path);
  return ParseObjectModel(text, path, fs::path(path).stem().string());
}

std::vector<std::string> PartNames(const sim::ObjectModel& model) {
  std::vector<std::string> names;
  names.reserve(model.parts.size());
  for (const sim::PartModel& p : model.parts) names.push_back(p.name);
  return names;
}

double FootprintRadius(const sim::ObjectModel& model) {
  double r = 0.0;
  for (const sim::PartModel& p : model.parts) r = std::max(r, PartFootprintRadius(p));
  return r;
}

ObjectLibrary::ObjectLibrary(std::string objects_dir) : dir_(std::move(objects_dir)) {}

std::vector<std::string> ObjectLibrary::ModelNames() const {
  std::vector<std::string> names;
  std::error_code ec;
  fs::directory_iterator it(dir_, ec);
  if (ec) return names;
  for (const fs::directory_entry& entry : it) {
    std::error_code entry_ec;
    if (!entry.is_regular_file(entry_ec) || entry.path().extension() != ".json") continue;
    names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

bool ObjectLibrary::Has(const std::string& model) const {
  if (model.empty() || model.find('/') != std::string::npos || model[0] == '.') return false;
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir_) / (model + ".json"), ec);
}

sim::ObjectModel ObjectLibrary::Load(const std::string& model) const {
  const std::string path = (fs::path(dir_) / (model + ".json")).string();
  if (!Has(model)) {
    const std::vector<std::string> names = ModelNames();
    throw InputError(path, "",
                     "unknown object model `" + model + "`;" + DidYouMean(model, names) +
                         " available models in " + dir_ + ": " + JoinQuoted(names));
  }
  return ReadObjectModel(path);
}

}  // namespace irl::runner
