// Bad user input (scenario, asset, recording, CLI): DESIGN.md §7's third tier. Carries the
// file, the key path or line, and what was expected; the CLI prints what() and exits 2.
#pragma once

#include <stdexcept>
#include <string>

namespace irl::runner {

class InputError : public std::runtime_error {
 public:
  // key: a JSON key path such as "world.objects[1].pose.yaw_deg", or "line 3", or "".
  InputError(std::string file, std::string key, const std::string& message)
      : std::runtime_error(Format(file, key, message)),
        file_(std::move(file)),
        key_(std::move(key)) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  static std::string Format(const std::string& file, const std::string& key,
                            const std::string& message) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!key.empty()) s += ": " + key;
    return s + ": " + message;
  }
  std::string file_;
  std::string key_;
};

}  // namespace irl::runner
