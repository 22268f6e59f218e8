// The minibatch schedule of minibatch_loop.h.
#include "agent/learning/minibatch_loop.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace irl::agent::learning {

MinibatchLosses ForEachMinibatch(std::int64_t samples, std::int64_t batch_size, int epochs, std::mt19937_64& rng,
                                 const MinibatchStep& step) {
  if (samples <= 0 || batch_size <= 0 || epochs < 0)
    throw std::invalid_argument("ForEachMinibatch: samples and batch_size must be positive, epochs >= 0");
  std::vector<std::int64_t> order(samples);
  MinibatchLosses r;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    for (std::int64_t i = 0; i < samples; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    double sum = 0.0;
    int batches = 0;
    for (std::int64_t s = 0; s < samples; s += batch_size) {
      sum += step(order.data() + s, std::min(samples, s + batch_size) - s);
      ++batches;
      ++r.steps;
    }
    if (epoch == 0) r.first_epoch_loss = sum / batches;
    r.last_epoch_loss = sum / batches;
  }
  return r;
}

}  // namespace irl::agent::learning
