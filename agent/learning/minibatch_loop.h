// The minibatch schedule of every training in irl_learning (the affordance network, its encoder
// pretraining, TrustNet): per epoch, the sample order 0..N-1 is shuffled once with the caller's
// std::mt19937_64 (one std::shuffle before the epoch's first batch, nothing else drawn), then
// cut into consecutive batches of batch_size samples (the last one shorter when batch_size does
// not divide N). Torch-free; the optimiser step over it is minibatch_training.h.
#pragma once

#include <cstdint>
#include <functional>
#include <random>

namespace irl::agent::learning {

struct MinibatchLosses {
  double first_epoch_loss = 0.0;  // mean batch loss of the first epoch
  double last_epoch_loss = 0.0;   // mean batch loss of the last epoch
  int steps = 0;                  // batches over all epochs
};

// One step on the batch indices[0, count): sample rows of the caller's data set, in the
// shuffled order. Returns the batch's loss (what MinibatchLosses averages per epoch).
using MinibatchStep = std::function<double(const std::int64_t* indices, std::int64_t count)>;

// Runs `epochs` passes over `samples` samples in batches of `batch_size`, calling `step` once
// per batch in order. epochs = 0 runs nothing (all losses 0). Throws std::invalid_argument when
// samples or batch_size is not positive or epochs is negative.
MinibatchLosses ForEachMinibatch(std::int64_t samples, std::int64_t batch_size, int epochs, std::mt19937_64& rng,
                                 const MinibatchStep& step);

}  // namespace irl::agent::learning
