#include "agent/bt/fallback.h"

namespace irl::agent::bt {

Status Fallback::DoTick(double now_s) { return TickInOrderWithMemory(&current_, Status::kSuccess, now_s); }

Status ReactiveFallback::DoTick(double now_s) { return TickInOrderReactive(Status::kSuccess, now_s); }

}  // namespace irl::agent::bt
