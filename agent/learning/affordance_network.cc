// The affordance network of affordance_network.h: initialisation, forward pass, dropout, loss,
// data set and weight archive.
#include "agent/learning/affordance_network.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "agent/learning/cpu_kernels.h"

namespace irl::agent::learning::affordance_net {
namespace {

bool& Configured() {
  static bool configured = false;
  return configured;
}

torch::Tensor Conv(const torch::Tensor& x, const Params& p, int i, int stride) {
  return torch::conv2d(x, p.w[i], p.b[i], stride, /*padding=*/1);
}

torch::Tensor Up2(const torch::Tensor& x) {
  return torch::upsample_bilinear2d(x, {x.size(2) * 2, x.size(3) * 2}, /*align_corners=*/false);
}

}  // namespace

void Configure(int threads) {
  PinCpuKernels();
  at::set_num_threads(std::max(1, threads));
  at::globalContext().setDeterministicAlgorithms(true, /*warn_only=*/false);
  Configured() = true;
}

void EnsureConfigured() {
  if (!Configured()) Configure(1);
}

at::Generator MakeGenerator(std::uint64_t seed) { return at::make_generator<at::CPUGeneratorImpl>(seed); }

Params InitParams(at::Generator& gen) {
  Params p;
  torch::NoGradGuard no_grad;
  auto add = [&](const Layer& l) {
    auto w = torch::empty({l.out, l.in, 3, 3});
    const double bound = std::sqrt(6.0 / (l.in * 9.0));  // He-uniform for ReLU
    w.uniform_(-bound, bound, gen);
    p.w.push_back(w);
    p.b.push_back(torch::zeros({l.out}));
  };
  for (const Layer& l : kEncoder) add(l);
  for (const Layer& l : kHead) add(l);
  return p;
}

torch::Tensor Encode(const Params& p, const torch::Tensor& x) {
  torch::Tensor a = x;
  for (int i = 0; i < kEncoderLayers; ++i) a = torch::relu(Conv(a, p, i, kEncoder[i].stride));
  return a;
}

torch::Tensor Head(const Params& p, const torch::Tensor& f, const torch::Tensor& x) {
  torch::Tensor h = Up2(torch::relu(Conv(f, p, 4, 1)));
  h = Up2(torch::relu(Conv(h, p, 5, 1)));
  h = Up2(torch::relu(Conv(h, p, 6, 1)));
  return torch::tanh(Conv(torch::cat({h, x}, 1), p, 7, 1));
}

torch::Tensor Dropout(const torch::Tensor& f, double rate, at::Generator& gen) {
  if (rate <= 0.0) return f;
  const torch::Tensor keep = torch::bernoulli(torch::full_like(f, 1.0 - rate), gen);
  return f * keep / (1.0 - rate);
}

torch::Tensor DataLoss(const torch::Tensor& pred, const torch::Tensor& label, const torch::Tensor& inv_count,
                       bool weighted) {
  const torch::Tensor e2 = (pred - label).pow(2);
  if (!weighted) return e2.mean();
  return ((pred.detach().abs() + inv_count) * e2).mean();
}

std::vector<float> InverseCounts(const std::vector<std::int8_t>& labels, double lambda1) {
  long counts[3] = {0, 0, 0};
  for (std::int8_t l : labels) ++counts[l + 1];
  std::vector<float> inv(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) inv[i] = static_cast<float>(lambda1 / counts[labels[i] + 1]);
  return inv;
}

Dataset MakeDataset(const std::vector<TrainingExample>& tuples, double lambda1) {
  const int n = tuples.front().shape.size;
  const auto N = static_cast<long>(tuples.size());
  Dataset d{torch::empty({N, 1, n, n}), torch::empty({N, 1, n, n}), torch::empty({N, 1, n, n})};
  float* x = d.x.data_ptr<float>();
  float* y = d.y.data_ptr<float>();
  float* w = d.inv_count.data_ptr<float>();
  const std::size_t px = static_cast<std::size_t>(n) * n;
  for (long k = 0; k < N; ++k) {
    const TrainingExample& t = tuples[k];
    const std::vector<float> inv = InverseCounts(t.labels.labels, lambda1);
    for (std::size_t i = 0; i < px; ++i) {
      x[k * px + i] = t.shape.pixels[i] ? 1.0f : 0.0f;
      y[k * px + i] = static_cast<float>(t.labels.labels[i]);
      w[k * px + i] = inv[i];
    }
  }
  return d;
}

std::string ArchiveBytes(const Params& p, bool encoder_only) {
  torch::serialize::OutputArchive archive;
  const int layers = encoder_only ? kEncoderLayers : static_cast<int>(p.w.size());
  for (int i = 0; i < layers; ++i) {
    const std::string name = i < kEncoderLayers ? kEncoder[i].name : kHead[i - kEncoderLayers].name;
    archive.write(name + "_w", p.w[i].detach().clone());
    archive.write(name + "_b", p.b[i].detach().clone());
  }
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

void ReadArchive(const std::string& bytes, int first, int last, Params& p, const std::string& what) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(bytes.data(), bytes.size());
    for (int i = first; i < last; ++i) {
      const std::string name = i < kEncoderLayers ? kEncoder[i].name : kHead[i - kEncoderLayers].name;
      torch::Tensor w, b;
      archive.read(name + "_w", w);
      archive.read(name + "_b", b);
      if (!w.sizes().equals(p.w[i].sizes()) || !b.sizes().equals(p.b[i].sizes()) ||
          w.scalar_type() != torch::kFloat || b.scalar_type() != torch::kFloat)
        throw std::runtime_error(what + ": layer " + name + " has the wrong shape or type");
      p.w[i] = w.contiguous().clone();
      p.b[i] = b.contiguous().clone();
    }
  } catch (const c10::Error& e) {
    std::string msg = e.what_without_backtrace();
    throw std::runtime_error(what + ": not a valid weight archive (" + msg.substr(0, 200) + ")");
  }
}

}  // namespace irl::agent::learning::affordance_net
