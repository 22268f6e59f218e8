// AffordanceModel of affordance_learner.h: training, prediction (plain and MC dropout) and model
// bytes, on the network of affordance_network.h.
//
// Training: Adam (the thesis used SGD, lr 1e-4, momentum 0.9, for minutes on a GPU; Adam at 3e-3
// converges in a few hundred steps on one CPU thread). Online augmentation: every epoch trains on
// a fresh AugmentEpoch of the examples (the augmentation stream, then that epoch's shuffle, drawn
// in that order). With a frozen encoder, each epoch's tuples are encoded once, without autograd,
// and only the head is trained on those features.
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/affordance_network.h"
#include "agent/learning/minibatch_training.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

using affordance_net::ArchiveBytes;
using affordance_net::Configure;
using affordance_net::DataLoss;
using affordance_net::Dataset;
using affordance_net::Dropout;
using affordance_net::Encode;
using affordance_net::EnsureConfigured;
using affordance_net::Head;
using affordance_net::InitParams;
using affordance_net::InverseCounts;
using affordance_net::kEncoderLayers;
using affordance_net::MakeDataset;
using affordance_net::MakeGenerator;
using affordance_net::Params;
using affordance_net::ReadArchive;

constexpr char kModelMagic[] = "IRLAFFORDANCE\n";  // + u32 version, input size, dropout, length + archive
constexpr std::uint32_t kModelVersion = 1;

torch::Tensor ShapeTensor(const ShapeImage& s) {
  auto t = torch::empty({1, 1, s.size, s.size});
  float* d = t.data_ptr<float>();
  for (std::size_t i = 0; i < s.pixels.size(); ++i) d[i] = s.pixels[i] ? 1.0f : 0.0f;
  return t;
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

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read encoder file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FNV-1a 64 of the tuples' I then L bytes, tuple by tuple.
std::uint64_t TupleHash(const std::vector<TrainingExample>& tuples) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto add = [&](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ULL;
  };
  for (const TrainingExample& t : tuples) {
    add(t.shape.pixels.data(), t.shape.pixels.size());
    add(t.labels.labels.data(), t.labels.labels.size());
  }
  return h;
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
  if (o.tuples_per_demonstration <= 0 || o.epochs <= 0 || o.batch_size <= 0)
    throw std::invalid_argument("AffordanceModel::Train: tuples_per_demonstration, epochs and batch_size must be positive");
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

  std::vector<torch::Tensor> trainable = TrainableLayers(p.w, p.b, train_encoder ? 0 : kEncoderLayers);
  torch::optim::Adam optimiser(trainable, torch::optim::AdamOptions(o.learning_rate));
  TrainReport r;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    std::vector<TrainingExample> tuples = AugmentEpoch(examples, o.tuples_per_demonstration, o.augment, rng);
    r.epoch_tuple_hashes.push_back(TupleHash(tuples));
    r.tuples += static_cast<int>(tuples.size());
    const Dataset data = MakeDataset(tuples, o.lambda1);
    tuples.clear();
    torch::Tensor features;  // frozen encoder: this epoch's features, no autograd graph
    if (!train_encoder) {
      torch::NoGradGuard no_grad;
      features = Encode(p, data.x);
    }
    const MinibatchLosses losses =
        TrainMinibatches(data.x.size(0), o.batch_size, 1, rng, optimiser, [&](const torch::Tensor& idx) {
          const torch::Tensor x = data.x.index_select(0, idx);
          const torch::Tensor f = train_encoder ? Encode(p, x) : features.index_select(0, idx);
          const torch::Tensor pred = Head(p, Dropout(f, o.dropout, gen), x);
          const torch::Tensor loss_data =
              DataLoss(pred, data.y.index_select(0, idx), data.inv_count.index_select(0, idx), o.weighted);
          const torch::Tensor reg = SumOfSquares(trainable);
          return BatchLoss{loss_data + o.lambda2 * reg, loss_data};
        });
    if (epoch == 0) r.first_epoch_loss = losses.first_epoch_loss;
    r.last_epoch_loss = losses.last_epoch_loss;
    r.steps += losses.steps;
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

}  // namespace irl::agent::learning
