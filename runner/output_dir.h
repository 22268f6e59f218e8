// Atomic output folders: files are written into a temporary sibling folder which is renamed
// to the requested name only when complete, so a failed or killed run never leaves a
// result.json that looks valid.
#pragma once

#include <string>

namespace irl::runner {

class OutputDir {
 public:
  // final_dir: the folder the user asked for (created or replaced on Commit()).
  explicit OutputDir(std::string final_dir);
  ~OutputDir();  // removes the temporary folder if Commit() was not called
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Writes a file into the temporary folder. Throws std::runtime_error on I/O failure.
  void Write(const std::string& name, const std::string& bytes);
  const std::string& temp_dir() const { return temp_; }
  // Renames the temporary folder to the final name (replacing an earlier output there).
  void Commit();

 private:
  std::string final_;
  std::string temp_;
  bool committed_ = false;
};

// Writes bytes to path through a temporary sibling file and a rename.
void WriteFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace irl::runner
