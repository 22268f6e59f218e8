// The object library: assets/objects/<model>.json, each an sim::ObjectModel.
#pragma once

#include <string>
#include <vector>

#include "sim/object_model.h"

namespace irl::runner {

// Reads and validates one object file. Throws InputError naming file and key path.
sim::ObjectModel ReadObjectModel(const std::string& path);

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
