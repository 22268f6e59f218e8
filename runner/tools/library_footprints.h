// The object library's parts as top-view footprints in crop pixels, for the learning and trust
// benches (synthetic training on library shapes without rendering): each part's primitives from
// assets/objects/<model>.json, placed and rotated in a crop, and the part under a pixel. The
// benches are tools: they read the library's geometry directly, which the agent never does.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/learning/synthetic_shapes.h"

namespace irl::runner::tools {

using agent::learning::PlacedShape;
using agent::learning::Primitive;

struct Part {
  std::string name;
  std::vector<Primitive> primitives;  // footprint, crop pixels, object frame (y flipped: image y down)
};
struct Object {
  std::string model;
  std::vector<Part> parts;
};

// The library's parts as top-view footprints (the same reading as learning_bench).

// One object file, at mpp metres per crop pixel (object frame, y flipped: image y down).
Object LoadObject(const std::filesystem::path& f, double mpp);
// Every .json of dir, in file-name order.
std::vector<Object> LoadLibrary(const std::filesystem::path& dir, double mpp);

// The area-weighted centre of the footprint primitives' centres.
Eigen::Vector2d Centroid(const Object& o);
// The object's footprint centred on its centroid, turned by yaw (rad) about the crop centre
// (31.5, 31.5) + offset (pixels).
PlacedShape Place(const Object& o, double yaw, Eigen::Vector2d offset);
// The index of the part under crop pixel (col, row), -1 for none; later parts are on top.
int PartAt(const Object& o, const PlacedShape& placed, int col, int row);

}  // namespace irl::runner::tools
