#include "agent/bt/sequence.h"

namespace irl::agent::bt {

Status Sequence::DoTick(double now_s) {
  while (current_ < child_count()) {
    switch (mutable_child(current_).Tick(now_s)) {
      case Status::kRunning:
        return Status::kRunning;
      case Status::kFailure:
        HaltChildren(0, now_s);
        current_ = 0;
        return Status::kFailure;
      case Status::kSuccess:
        ++current_;
        break;
      case Status::kIdle:  // Node::Tick never returns idle
        break;
    }
  }
  HaltChildren(0, now_s);
  current_ = 0;
  return Status::kSuccess;
}

Status ReactiveSequence::DoTick(double now_s) {
  for (std::size_t i = 0; i < child_count(); ++i) {
    switch (mutable_child(i).Tick(now_s)) {
      case Status::kRunning:
        HaltChildren(i + 1, now_s);
        return Status::kRunning;
      case Status::kFailure:
        HaltChildren(0, now_s);
        return Status::kFailure;
      case Status::kSuccess:
      case Status::kIdle:
        break;
    }
  }
  HaltChildren(0, now_s);
  return Status::kSuccess;
}

}  // namespace irl::agent::bt
