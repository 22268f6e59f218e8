#include "runner/output_dir.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace irl::runner {
namespace fs = std::filesystem;

OutputDir::OutputDir(std::string final_dir) : final_(std::move(final_dir)) {
  while (final_.size() > 1 && final_.back() == '/') final_.pop_back();
  const fs::path p(final_);
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error(parent.string() + ": cannot create the output folder's parent: " + ec.message());
  temp_ = (parent / ("." + p.filename().string() + ".partial-" + std::to_string(getpid()))).string();
  fs::remove_all(temp_, ec);
  fs::create_directory(temp_, ec);
  if (ec) throw std::runtime_error(temp_ + ": cannot create a temporary output folder: " + ec.message());
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void OutputDir::Write(const std::string& name, const std::string& bytes) {
  const fs::path path = fs::path(temp_) / name;
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.close();
  if (!f) throw std::runtime_error(path.string() + ": cannot write");
}

void OutputDir::Commit() {
  std::error_code ec;
  const std::string old = temp_ + ".old";
  if (fs::exists(final_)) {
    fs::rename(final_, old, ec);
    if (ec) throw std::runtime_error(final_ + ": cannot replace the earlier output: " + ec.message());
  }
  fs::rename(temp_, final_, ec);
  if (ec) throw std::runtime_error(final_ + ": cannot move the output into place: " + ec.message());
  fs::remove_all(old, ec);
  committed_ = true;
}

void WriteFileAtomic(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".partial-" + std::to_string(getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.close();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": cannot write");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot write: " + ec.message());
}

}  // namespace irl::runner
