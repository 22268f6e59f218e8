// The libtorch code of irl_learning, compiled as one translation unit. torch/torch.h takes
// minutes of compiler time to parse on this project's 2-core machine, more than the rest of a
// cold build's files together; parsed once instead of once per file, it halves the part of the
// build no other job can run beside. The files keep their own names and internal names (their
// file-local helpers must not collide: TrustNet's carry a Trust prefix, the affordance
// network's live in namespace affordance_net).
#include "agent/learning/affordance_network.cc"
#include "agent/learning/affordance_model.cc"
#include "agent/learning/encoder_pretraining.cc"
#include "agent/learning/trust_net.cc"
