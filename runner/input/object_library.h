// The object library: assets/objects/<model>.json, each an sim::ObjectModel.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "sim/object_model.h"

namespace irl::runner {

inline constexpr int kObjectSchemaVersion = 1;
inline constexpr std::size_t kMaxPartsPerObject = 16;

// Reads and validates one object file. Throws InputError naming file and key path.
sim::ObjectModel ReadObjectModel(const std::string& path);

// The same from text already in memory; `model` must equal expected_model (the file stem).
// file is used in messages only.
sim::ObjectModel ParseObjectModel(const std::string& text, const std::string& file,
                                  const std::string& expected_model);

// The part names of a model, in file order.
std::vector<std::string> PartNames(const sim::ObjectModel& model);

// Radius (m) of a circle about O's origin, in O's horizontal (x, y) plane, that contains the
// horizontal projection of every part: exact for boxes and spheres, slightly conservative
// for cylinders (axis end points + radius) and ellipsoids (largest half-size). Used to reject
// objects that overlap at the start of a scenario.
double FootprintRadius(const sim::ObjectModel& model);

class ObjectLibrary {
 public:
  explicit ObjectLibrary(std::string objects_dir);
  // Names of the models in the folder (file stems), sorted.
  std::vector<std::string> ModelNames() const;
  bool Has(const std::string& model) const;
  // Throws InputError if missing or invalid.
  sim::ObjectModel Load(const std::string& model) const;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

}  // namespace irl::runner
