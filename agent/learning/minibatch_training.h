// The optimiser step over the minibatch schedule of minibatch_loop.h. Includes torch: for the
// torch files of irl_learning only (compiled inside torch_unit.cc), never a public header.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "agent/learning/minibatch_loop.h"

namespace irl::agent::learning {

struct BatchLoss {
  torch::Tensor objective;  // what the step minimises (the data loss plus regularisation)
  torch::Tensor reported;   // what MinibatchLosses averages (the data loss)
};

// The loss of one batch from its sample rows `idx` (a kLong tensor, in the shuffled order).
using BatchForward = std::function<BatchLoss(const torch::Tensor& idx)>;

// Per batch of ForEachMinibatch: `forward`, then zero_grad, backward of the objective, one
// optimiser step, and the reported loss read back as a double.
inline MinibatchLosses TrainMinibatches(std::int64_t samples, std::int64_t batch_size, int epochs,
                                        std::mt19937_64& rng, torch::optim::Optimizer& optimiser,
                                        const BatchForward& forward) {
  return ForEachMinibatch(samples, batch_size, epochs, rng, [&](const std::int64_t* indices, std::int64_t count) {
    const torch::Tensor idx = torch::from_blob(const_cast<std::int64_t*>(indices), {count}, torch::kLong).clone();
    const BatchLoss loss = forward(idx);
    optimiser.zero_grad();
    loss.objective.backward();
    optimiser.step();
    return loss.reported.item<double>();
  });
}

// Layers first.. of a network made trainable (requires_grad), returned in the order the optimiser
// keeps their state: w[first], b[first], w[first + 1], b[first + 1], ...
inline std::vector<torch::Tensor> TrainableLayers(std::vector<torch::Tensor>& w, std::vector<torch::Tensor>& b,
                                                  std::size_t first = 0) {
  std::vector<torch::Tensor> trainable;
  for (std::size_t i = first; i < w.size(); ++i) {
    w[i].set_requires_grad(true);
    b[i].set_requires_grad(true);
    trainable.push_back(w[i]);
    trainable.push_back(b[i]);
  }
  return trainable;
}

// Sum of the squared elements of `tensors`, accumulated in order (the L2 regularisation term).
inline torch::Tensor SumOfSquares(const std::vector<torch::Tensor>& tensors) {
  torch::Tensor reg = torch::zeros({});
  for (const auto& t : tensors) reg = reg + t.pow(2).sum();
  return reg;
}

}  // namespace irl::agent::learning
