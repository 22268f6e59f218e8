// The network of affordance_learner.h. The only file of irl_learning that includes torch: the
// public headers stay torch-free so that the rest of the agent compiles without it.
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
//
// Training: Adam (the thesis used SGD, lr 1e-4, momentum 0.9, for minutes on a GPU; Adam at 3e-3
// converges in a few hundred steps on one CPU thread). With a frozen encoder, its features of
// the fixed augmented tuples are computed once and only the head is trained.
#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/cpu_kernels.h"
#include "agent/learning/synthetic_shapes.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

struct Layer {
  const char* name;
  int in, out, stride;
};
constexpr Layer kEncoder[] = {{"e1", 1, 8, 2}, {"e2", 8, 16, 2}, {"e3", 16, 32, 2}, {"e4", 32, 32, 1}};
constexpr Layer kHead[] = {{"h1", 32, 16, 1}, {"h2", 16, 8, 1}, {"h3", 8, 8, 1}, {"h4", 9, 1, 1}};
constexpr char kModelMagic[] = "IRLAFFORDANCE\n";  // + u32 version, input size, dropout, length + archive
constexpr std::uint32_t kModelVersion = 1;

struct Params {
  std::vector<torch::Tensor> w, b;  // encoder layers then head layers
};

bool& Configured() {
  static bool configured = false;
  return configured;
}

void Configure(int threads) {
  PinCpuKernels();
  at::set_num_threads(std::max(1, threads));
  at::globalContext().setDeterministicAlgorithms(true, /*warn_only=*/false);
  Configured() = true;
}

// Inference in a process that never trained (a model loaded from the agent state) also runs on
// one thread, so predictions do not depend on the machine's core count.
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

constexpr int kEncoderLayers = 4;

torch::Tensor Conv(const torch::Tensor& x, const Params& p, int i, int stride) {
  return torch::conv2d(x, p.w[i], p.b[i], stride, /*padding=*/1);
}

torch::Tensor Encode(const Params& p, const torch::Tensor& x) {
  torch::Tensor a = x;
  for (int i = 0; i < kEncoderLayers; ++i) a = torch::relu(Conv(a, p, i, kEncoder[i].stride));
  return a;
}

torch::Tensor Up2(const torch::Tensor& x) {
  return torch::upsample_bilinear2d(x, {x.size(2) * 2, x.size(3) * 2}, /*align_corners=*/false);
}

// Head on encoder features `f` (dropout already applied) and the input image `x`.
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

torch::Tensor ShapeTensor(const ShapeImage& s) {
  auto t = torch::empty({1, 1, s.size, s.size});
  float* d = t.data_ptr<float>();
  for (std::size_t i = 0; i < s.pixels.size(); ++i) d[i] = s.pixels[i] ? 1.0f : 0.0f;
  return t;
}

// Weighted L2 of eq. 4.7-4.8 per batch (mean over samples and pixels). `inv_count` holds
// lambda1 / N_{label_i} per pixel; the weight is treated as a constant (|pred| detached): it
// focuses the gradient, it is not itself minimised.
torch::Tensor DataLoss(const torch::Tensor& pred, const torch::Tensor& label, const torch::Tensor& inv_count,
                       bool weighted) {
  const torch::Tensor e2 = (pred - label).pow(2);
  if (!weighted) return e2.mean();
  return ((pred.detach().abs() + inv_count) * e2).mean();
}

struct Dataset {
  torch::Tensor x, y, inv_count;  // [N,1,n,n]
};

// lambda1 / N_{label_i} for every pixel i of one label map.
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

void Validate(const std::vector<TrainingExample>& examples) {
  if (examples.empty()) throw std::invalid_argument("AffordanceModel::Train: no training example");
  const int n = examples.front().shape.size;
  if (n <= 0 || n % 8 != 0) throw std::invalid_argument("AffordanceModel::Train: shape size must be a positive multiple of 8");
  for (const TrainingExample& e : examples) {
    if (e.shape.size != n || e.labels.size != n ||
        e.shape.pixels.size() != static_cast<std::size_t>(n) * n || e.labels.labels.size() != e.shape.pixels.size())
      throw std::invalid_argument("AffordanceModel::Train: examples of different or inconsistent sizes");
  }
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

// Reads the layers [first, last) from archive bytes into p, checking shapes. Throws runtime_error.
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

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read encoder file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int Count(const std::vector<torch::Tensor>& ts) {
  long n = 0;
  for (const auto& t : ts) n += t.numel();
  return static_cast<int>(n);
}


}  // namespace

double WeightedL2(const std::vector<float>& pred, const std::vector<std::int8_t>& labels, double lambda1,
                  bool weighted) {
  if (pred.size() != labels.size() || pred.empty()) throw std::invalid_argument("WeightedL2: size mismatch");
  // Through the same code as the training: InverseCounts and DataLoss on one 1 x n "image".
  const long n = static_cast<long>(pred.size());
  std::vector<float> y(labels.begin(), labels.end());
  std::vector<float> inv = InverseCounts(labels, lambda1);
  torch::NoGradGuard no_grad;
  const torch::Tensor p = torch::from_blob(const_cast<float*>(pred.data()), {1, 1, 1, n}).clone();
  const torch::Tensor l = torch::from_blob(y.data(), {1, 1, 1, n}).clone();
  const torch::Tensor w = torch::from_blob(inv.data(), {1, 1, 1, n}).clone();
  return DataLoss(p, l, w, weighted).item<double>();
}

struct AffordanceModel::Impl {
  Params params;
  int input_size = 64;
  double dropout = 0.4;  // the training's rate, reused by MC dropout
};

AffordanceModel::AffordanceModel() = default;
AffordanceModel::~AffordanceModel() = default;
AffordanceModel::AffordanceModel(const AffordanceModel&) = default;
AffordanceModel& AffordanceModel::operator=(const AffordanceModel&) = default;
AffordanceModel::AffordanceModel(AffordanceModel&&) noexcept = default;
AffordanceModel& AffordanceModel::operator=(AffordanceModel&&) noexcept = default;
AffordanceModel::AffordanceModel(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

int AffordanceModel::input_size() const { return impl_ ? impl_->input_size : 0; }

AffordanceModel AffordanceModel::Train(const std::vector<TrainingExample>& examples, const TrainOptions& o,
                                       TrainReport* report) {
  Validate(examples);
  if (o.tuples <= 0 || o.epochs <= 0 || o.batch_size <= 0)
    throw std::invalid_argument("AffordanceModel::Train: tuples, epochs and batch_size must be positive");
  Configure(o.threads);
  const std::uint64_t torch_seed = io::StreamSeed(o.seed, "learning.torch");
  torch::manual_seed(torch_seed);  // DESIGN.md §3; all draws below use the local generator
  at::Generator gen = MakeGenerator(torch_seed);
  std::mt19937_64 rng = io::MakeStream(o.seed, "learning.augment");

  auto impl = std::make_shared<Impl>();
  impl->input_size = examples.front().shape.size;
  impl->dropout = o.dropout;
  impl->params = InitParams(gen);
  Params& p = impl->params;
  if (o.init_from) {
    if (!o.init_from->impl_) throw std::invalid_argument("AffordanceModel::Train: init_from is an untrained model");
    if (o.init_from->impl_->input_size != impl->input_size)
      throw std::invalid_argument("AffordanceModel::Train: init_from has another input size");
    for (std::size_t i = 0; i < p.w.size(); ++i) {
      p.w[i] = o.init_from->impl_->params.w[i].detach().clone();
      p.b[i] = o.init_from->impl_->params.b[i].detach().clone();
    }
  } else if (o.use_pretrained) {
    if (o.encoder_file.empty()) throw std::runtime_error("AffordanceModel::Train: use_pretrained but no encoder_file");
    ReadArchive(ReadFile(o.encoder_file), 0, kEncoderLayers, p, "encoder file '" + o.encoder_file + "'");
  }
  const bool train_encoder = o.finetune_encoder || (!o.use_pretrained && !o.init_from);

  // The augmented tuples (round-robin over the demonstrations).
  std::vector<TrainingExample> tuples;
  tuples.reserve(o.tuples);
  for (int k = 0; k < o.tuples; ++k) tuples.push_back(Augment(examples[k % examples.size()], o.augment, rng));
  Dataset data = MakeDataset(tuples, o.lambda1);
  tuples.clear();

  std::vector<torch::Tensor> trainable;
  for (std::size_t i = 0; i < p.w.size(); ++i) {
    if (static_cast<int>(i) < kEncoderLayers && !train_encoder) continue;
    p.w[i].set_requires_grad(true);
    p.b[i].set_requires_grad(true);
    trainable.push_back(p.w[i]);
    trainable.push_back(p.b[i]);
  }
  torch::Tensor features;  // frozen encoder: computed once
  if (!train_encoder) {
    torch::NoGradGuard no_grad;
    features = Encode(p, data.x);
  }
  torch::optim::Adam optimiser(trainable, torch::optim::AdamOptions(o.learning_rate));
  const long N = data.x.size(0);
  std::vector<long> order(N);
  TrainReport r;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    for (long i = 0; i < N; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    const torch::Tensor perm = torch::from_blob(order.data(), {N}, torch::kLong).clone();
    double sum = 0.0;
    int batches = 0;
    for (long s = 0; s < N; s += o.batch_size) {
      const torch::Tensor idx = perm.slice(0, s, std::min(N, s + o.batch_size));
      const torch::Tensor x = data.x.index_select(0, idx);
      const torch::Tensor f = train_encoder ? Encode(p, x) : features.index_select(0, idx);
      const torch::Tensor pred = Head(p, Dropout(f, o.dropout, gen), x);
      const torch::Tensor loss_data =
          DataLoss(pred, data.y.index_select(0, idx), data.inv_count.index_select(0, idx), o.weighted);
      torch::Tensor reg = torch::zeros({});
      for (const auto& t : trainable) reg = reg + t.pow(2).sum();
      const torch::Tensor loss = loss_data + o.lambda2 * reg;
      optimiser.zero_grad();
      loss.backward();
      optimiser.step();
      sum += loss_data.item<double>();
      ++batches;
      ++r.steps;
    }
    if (epoch == 0) r.first_epoch_loss = sum / batches;
    r.last_epoch_loss = sum / batches;
  }
  for (auto& t : p.w) t = t.detach();
  for (auto& t : p.b) t = t.detach();
  r.trainable_parameters = Count(trainable);
  r.total_parameters = Count(p.w) + Count(p.b);
  if (report) *report = r;
  return AffordanceModel(impl);
}

GraspMap AffordanceModel::Predict(const ShapeImage& shape) const {
  if (!impl_) throw std::logic_error("AffordanceModel::Predict: untrained model");
  EnsureConfigured();
  if (shape.size != impl_->input_size || shape.pixels.size() != static_cast<std::size_t>(shape.size) * shape.size)
    throw std::invalid_argument("AffordanceModel::Predict: shape size " + std::to_string(shape.size) +
                                " != model input size " + std::to_string(impl_->input_size));
  torch::NoGradGuard no_grad;
  const torch::Tensor x = ShapeTensor(shape);
  const torch::Tensor g = Head(impl_->params, Encode(impl_->params, x), x).contiguous();
  GraspMap map;
  map.size = shape.size;
  map.values.assign(g.data_ptr<float>(), g.data_ptr<float>() + g.numel());
  return map;
}

UncertainGraspMap AffordanceModel::PredictMcDropout(const ShapeImage& shape, int passes, std::uint64_t seed) const {
  if (!impl_) throw std::logic_error("AffordanceModel::PredictMcDropout: untrained model");
  if (passes < 1) throw std::invalid_argument("AffordanceModel::PredictMcDropout: passes must be >= 1");
  EnsureConfigured();
  if (shape.size != impl_->input_size || shape.pixels.size() != static_cast<std::size_t>(shape.size) * shape.size)
    throw std::invalid_argument("AffordanceModel::PredictMcDropout: wrong shape size");
  torch::NoGradGuard no_grad;
  at::Generator gen = MakeGenerator(io::StreamSeed(seed, "learning.mc_dropout"));
  const torch::Tensor x = ShapeTensor(shape);
  const torch::Tensor f = Encode(impl_->params, x).expand({passes, -1, -1, -1}).contiguous();
  const torch::Tensor xs = x.expand({passes, -1, -1, -1}).contiguous();
  const torch::Tensor g = Head(impl_->params, Dropout(f, impl_->dropout, gen), xs);  // [T,1,n,n]
  const torch::Tensor mean = g.mean(0).contiguous();
  const torch::Tensor sd = g.std(0, /*unbiased=*/false).contiguous();
  UncertainGraspMap out;
  out.mean.size = shape.size;
  out.mean.values.assign(mean.data_ptr<float>(), mean.data_ptr<float>() + mean.numel());
  out.stddev.assign(sd.data_ptr<float>(), sd.data_ptr<float>() + sd.numel());
  return out;
}

std::vector<GraspMap> AffordanceModel::PredictMcDropoutPasses(const ShapeImage& shape, int passes,
                                                              std::uint64_t seed) const {
  if (!impl_) throw std::logic_error("AffordanceModel::PredictMcDropoutPasses: untrained model");
  if (passes < 1) throw std::invalid_argument("AffordanceModel::PredictMcDropoutPasses: passes must be >= 1");
  EnsureConfigured();
  if (shape.size != impl_->input_size || shape.pixels.size() != static_cast<std::size_t>(shape.size) * shape.size)
    throw std::invalid_argument("AffordanceModel::PredictMcDropoutPasses: wrong shape size");
  torch::NoGradGuard no_grad;
  at::Generator gen = MakeGenerator(io::StreamSeed(seed, "learning.mc_dropout"));
  const torch::Tensor x = ShapeTensor(shape);
  const torch::Tensor f = Encode(impl_->params, x).expand({passes, -1, -1, -1}).contiguous();
  const torch::Tensor xs = x.expand({passes, -1, -1, -1}).contiguous();
  const torch::Tensor g = Head(impl_->params, Dropout(f, impl_->dropout, gen), xs).contiguous();  // [T,1,n,n]
  const std::size_t px = static_cast<std::size_t>(shape.size) * shape.size;
  std::vector<GraspMap> out(passes);
  for (int t = 0; t < passes; ++t) {
    out[t].size = shape.size;
    out[t].values.assign(g.data_ptr<float>() + t * px, g.data_ptr<float>() + (t + 1) * px);
  }
  return out;
}

std::string AffordanceModel::Save() const {
  if (!impl_) throw std::logic_error("AffordanceModel::Save: untrained model");
  std::string out(kModelMagic);
  auto put32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  const std::string archive = ArchiveBytes(impl_->params, false);
  put32(kModelVersion);
  put32(static_cast<std::uint32_t>(impl_->input_size));
  put32(static_cast<std::uint32_t>(std::lround(impl_->dropout * 1e6)));  // dropout rate, millionths
  put32(static_cast<std::uint32_t>(archive.size()));
  return out + archive;
}

AffordanceModel AffordanceModel::Load(const std::string& bytes) {
  const std::size_t magic = sizeof(kModelMagic) - 1;
  constexpr std::size_t kHeader = 16;  // version, input size, dropout, archive length (u32 LE)
  if (bytes.size() < magic + kHeader || bytes.compare(0, magic, kModelMagic) != 0)
    throw std::runtime_error("AffordanceModel::Load: not an affordance model (bad magic or truncated header)");
  auto get32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    return v;
  };
  const std::uint32_t version = get32(magic), size = get32(magic + 4), dropout = get32(magic + 8),
                      length = get32(magic + 12);
  if (version != kModelVersion)
    throw std::runtime_error("AffordanceModel::Load: unsupported model version " + std::to_string(version) +
                             " (expected " + std::to_string(kModelVersion) + ")");
  if (size == 0 || size % 8 != 0 || size > 1024)
    throw std::runtime_error("AffordanceModel::Load: bad input size " + std::to_string(size));
  if (dropout >= 1000000u) throw std::runtime_error("AffordanceModel::Load: bad dropout rate");
  if (bytes.size() != magic + kHeader + length)
    throw std::runtime_error("AffordanceModel::Load: truncated or padded model (" + std::to_string(bytes.size()) +
                             " bytes, header says " + std::to_string(magic + kHeader + length) + ")");
  EnsureConfigured();
  at::Generator gen = MakeGenerator(0);
  auto impl = std::make_shared<Impl>();
  impl->input_size = static_cast<int>(size);
  impl->dropout = dropout * 1e-6;
  impl->params = InitParams(gen);
  ReadArchive(bytes.substr(magic + kHeader), 0, static_cast<int>(impl->params.w.size()), impl->params,
              "AffordanceModel::Load");
  return AffordanceModel(impl);
}

std::vector<float> AffordanceModel::Weights() const {
  std::vector<float> out;
  if (!impl_) return out;
  for (std::size_t i = 0; i < impl_->params.w.size(); ++i) {
    for (const torch::Tensor* t : {&impl_->params.w[i], &impl_->params.b[i]}) {
      const torch::Tensor c = t->contiguous();
      out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

std::string PretrainEncoder(const PretrainOptions& o, PretrainReport* report) {
  Configure(o.threads);
  const std::uint64_t torch_seed = io::StreamSeed(o.seed, "learning.pretrain.torch");
  torch::manual_seed(torch_seed);
  at::Generator gen = MakeGenerator(torch_seed);
  std::mt19937_64 rng = io::MakeStream(o.seed, "learning.pretrain.shapes");
  const int n = 64;
  std::vector<TrainingExample> tuples;
  AugmentOptions erase_only;
  erase_only.rotate = false;
  erase_only.max_translation_px = 0.0;
  erase_only.max_erasures = 2;
  for (int k = 0; k < o.shapes; ++k)
    tuples.push_back(Augment(Rasterize(RandomPretrainShape(rng, n), n), erase_only, rng));
  Dataset data = MakeDataset(tuples, 20.0);
  tuples.clear();
  Params p = InitParams(gen);
  std::vector<torch::Tensor> trainable;
  for (std::size_t i = 0; i < p.w.size(); ++i) {
    p.w[i].set_requires_grad(true);
    p.b[i].set_requires_grad(true);
    trainable.push_back(p.w[i]);
    trainable.push_back(p.b[i]);
  }
  torch::optim::Adam optimiser(trainable, torch::optim::AdamOptions(o.learning_rate));
  const long N = data.x.size(0);
  std::vector<long> order(N);
  PretrainReport r;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    for (long i = 0; i < N; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    const torch::Tensor perm = torch::from_blob(order.data(), {N}, torch::kLong).clone();
    double sum = 0.0;
    int batches = 0;
    for (long s = 0; s < N; s += o.batch_size) {
      const torch::Tensor idx = perm.slice(0, s, std::min(N, s + o.batch_size));
      const torch::Tensor x = data.x.index_select(0, idx);
      const torch::Tensor pred = Head(p, Dropout(Encode(p, x), 0.4, gen), x);
      const torch::Tensor loss_data =
          DataLoss(pred, data.y.index_select(0, idx), data.inv_count.index_select(0, idx), true);
      torch::Tensor reg = torch::zeros({});
      for (const auto& t : trainable) reg = reg + t.pow(2).sum();
      const torch::Tensor loss = loss_data + 5e-5 * reg;
      optimiser.zero_grad();
      loss.backward();
      optimiser.step();
      sum += loss_data.item<double>();
      ++batches;
    }
    if (epoch == 0) r.first_epoch_loss = sum / batches;
    r.last_epoch_loss = sum / batches;
  }
  if (report) *report = r;
  return ArchiveBytes(p, /*encoder_only=*/true);
}

}  // namespace irl::agent::learning
