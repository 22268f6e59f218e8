// Checks of programmer errors: a broken invariant of the code, never bad input (bad input is an
// InputError naming the file and key, exit 2). A failed IRL_CHECK throws InternalError, whose
// message starts with the source file (relative to the checkout) and line; irlbench prints it as
// "internal error: ..." and exits 3. Shared by every folder, hence here: sim/io/ is the one
// header folder that sim/, agent/, operators/ and runner/ may all include.
//
//   IRL_CHECK(impl_ != nullptr, "AffordanceModel::Predict: untrained model");
//   IRL_CHECK(outputs.size() == cells.size(), std::to_string(outputs.size()) + " outputs");
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace irl::io {

class InternalError : public std::logic_error {
 public:
  InternalError(const char* file, int line, const char* condition, const std::string& message)
      : std::logic_error(Format(file, line, condition, message)) {}

  // The path from the top-level folder of the checkout on ("runner/protocols/protocol.cc",
  // "tests/sim/world_test.cc"), so that messages are the same in every checkout.
  static std::string_view CheckoutRelative(std::string_view file) {
    std::size_t first = std::string_view::npos;
    for (const char* root : {"/sim/", "/agent/", "/operators/", "/runner/", "/reports/", "/tests/"}) {
      const std::size_t at = file.rfind(root);
      if (at != std::string_view::npos && (first == std::string_view::npos || at < first)) first = at;
    }
    return first == std::string_view::npos ? file : file.substr(first + 1);
  }

 private:
  static std::string Format(const char* file, int line, const char* condition, const std::string& message) {
    return std::string(CheckoutRelative(file)) + ":" + std::to_string(line) + ": check failed (" + condition +
           ")" + (message.empty() ? std::string() : ": " + message);
  }
};

}  // namespace irl::io

// Throws irl::io::InternalError when `condition` is false. `message` (a std::string expression)
// is evaluated only then.
#define IRL_CHECK(condition, message)                                              \
  do {                                                                             \
    if (!(condition)) throw ::irl::io::InternalError(__FILE__, __LINE__, #condition, (message)); \
  } while (false)
