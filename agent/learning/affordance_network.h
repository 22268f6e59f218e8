// The affordance network of affordance_learner.h on tensors, shared by AffordanceModel
// (affordance_model.cc) and the encoder pretraining (encoder_pretraining.cc). Includes torch: for
// the torch files of irl_learning only (compiled inside torch_unit.cc), never a public header.
//
// Architecture (input n x n, n divisible by 8; 64 by default), written functionally on tensors
// so that initialisation and dropout draw from a local generator (no global RNG state):
//   encoder (15 136 parameters, pretrained on synthetic shapes, frozen by default)
//     e1 conv3x3 1->8  stride 2, ReLU   n/2
//     e2 conv3x3 8->16 stride 2, ReLU   n/4
//     e3 conv3x3 16->32 stride 2, ReLU  n/8
//     e4 conv3x3 32->32, ReLU           n/8   (receptive field 31 input pixels)
//   dropout 40 %
//   head (6 450 parameters, thesis: 6 914)
//     h1 conv3x3 32->16, ReLU, bilinear x2    n/4
//     h2 conv3x3 16->8,  ReLU, bilinear x2    n/2
//     h3 conv3x3 8->8,   ReLU, bilinear x2    n
//     h4 conv3x3 (8 + the input I)->1, tanh   n     G in [-1, 1]
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "agent/learning/affordance_learner.h"

namespace irl::agent::learning::affordance_net {

struct Layer {
  const char* name;
  int in, out, stride;
};
constexpr Layer kEncoder[] = {{"e1", 1, 8, 2}, {"e2", 8, 16, 2}, {"e3", 16, 32, 2}, {"e4", 32, 32, 1}};
constexpr Layer kHead[] = {{"h1", 32, 16, 1}, {"h2", 16, 8, 1}, {"h3", 8, 8, 1}, {"h4", 9, 1, 1}};
constexpr int kEncoderLayers = 4;

struct Params {
  std::vector<torch::Tensor> w, b;  // encoder layers then head layers
};

// Pins the CPU kernels, sets `threads` intra-op threads and deterministic algorithms.
void Configure(int threads);
// Inference in a process that never trained (a model loaded from the agent state) also runs on
// one thread, so predictions do not depend on the machine's core count.
void EnsureConfigured();

at::Generator MakeGenerator(std::uint64_t seed);
// He-uniform weights drawn from `gen` (encoder layers then head layers), zero biases.
Params InitParams(at::Generator& gen);

// Encoder features of the images x [B,1,n,n] -> [B,32,n/8,n/8].
torch::Tensor Encode(const Params& p, const torch::Tensor& x);
// Head on encoder features `f` (dropout already applied) and the input image `x`: G [B,1,n,n].
torch::Tensor Head(const Params& p, const torch::Tensor& f, const torch::Tensor& x);
// Inverted dropout at `rate`, its mask drawn from `gen`; rate <= 0 returns f.
torch::Tensor Dropout(const torch::Tensor& f, double rate, at::Generator& gen);

// Weighted L2 of eq. 4.7-4.8 per batch (mean over samples and pixels). `inv_count` holds
// lambda1 / N_{label_i} per pixel; the weight is treated as a constant (|pred| detached): it
// focuses the gradient, it is not itself minimised.
torch::Tensor DataLoss(const torch::Tensor& pred, const torch::Tensor& label, const torch::Tensor& inv_count,
                       bool weighted);
// lambda1 / N_{label_i} for every pixel i of one label map.
std::vector<float> InverseCounts(const std::vector<std::int8_t>& labels, double lambda1);

struct Dataset {
  torch::Tensor x, y, inv_count;  // [N,1,n,n]
};
Dataset MakeDataset(const std::vector<TrainingExample>& tuples, double lambda1);

// The weights as a torch archive (the encoder layers only, or all); layer names e1..e4, h1..h4.
std::string ArchiveBytes(const Params& p, bool encoder_only);
// Reads the layers [first, last) from archive bytes into p, checking shapes. Throws runtime_error.
void ReadArchive(const std::string& bytes, int first, int last, Params& p, const std::string& what);

}  // namespace irl::agent::learning::affordance_net
