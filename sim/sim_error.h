// Errors raised inside sim/: MuJoCo errors (its handler is replaced by one that throws),
// model compilation failures, bad recordings.
#pragma once

#include <stdexcept>
#include <string>

namespace irl::sim {

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs MuJoCo's error handler (throws SimError) once per process. Idempotent.
void InstallMujocoHandlers();

}  // namespace irl::sim
