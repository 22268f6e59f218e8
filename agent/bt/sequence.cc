#include "agent/bt/sequence.h"

namespace irl::agent::bt {

Status Sequence::DoTick(double now_s) { return TickInOrderWithMemory(&current_, Status::kFailure, now_s); }

Status ReactiveSequence::DoTick(double now_s) { return TickInOrderReactive(Status::kFailure, now_s); }

}  // namespace irl::agent::bt
