#include "agent/bt/fallback.h"

namespace irl::agent::bt {

Status Fallback::DoTick(double now_s) {
  while (current_ < child_count()) {
    switch (mutable_child(current_).Tick(now_s)) {
      case Status::kRunning:
        return Status::kRunning;
      case Status::kSuccess:
        HaltChildren(0, now_s);
        current_ = 0;
        return Status::kSuccess;
      case Status::kFailure:
        ++current_;
        break;
      case Status::kIdle:  // Node::Tick never returns idle
        break;
    }
  }
  HaltChildren(0, now_s);
  current_ = 0;
  return Status::kFailure;
}

Status ReactiveFallback::DoTick(double now_s) {
  for (std::size_t i = 0; i < child_count(); ++i) {
    switch (mutable_child(i).Tick(now_s)) {
      case Status::kRunning:
        HaltChildren(i + 1, now_s);
        return Status::kRunning;
      case Status::kSuccess:
        HaltChildren(0, now_s);
        return Status::kSuccess;
      case Status::kFailure:
      case Status::kIdle:
        break;
    }
  }
  HaltChildren(0, now_s);
  return Status::kFailure;
}

}  // namespace irl::agent::bt
