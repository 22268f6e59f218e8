#include "runner/cli/self_exe.h"

#include <unistd.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace irl::runner {

std::string SelfExe() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe to start episode processes");
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

}  // namespace irl::runner
