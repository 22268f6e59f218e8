// TrustNet of trust_net.h: the only file of the trust code that includes torch. Written
// functionally on tensors (as affordance_network.h) so that initialisation draws from a local
// generator; batches are shuffled by a local std::mt19937_64 (minibatch_loop.h); one intra-op
// thread and deterministic algorithms (DESIGN.md §3).
#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "agent/learning/cpu_kernels.h"
#include "agent/learning/minibatch_training.h"
#include "agent/learning/trust_net.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

constexpr int kMinInput = 16;  // smallest shape side accepted, pixels
constexpr int kFrame = 40;     // gripper branch: frame side, cells (GripperFrameOptions::size)
constexpr int kFrameCoarse = 5;  // its side after three stride-2 convolutions
constexpr int kFrameKept = 2;    // channels kept in place after the 1 x 1 reduction
constexpr int kMapScalars = 6;   // summary scalars of G
constexpr int kScalars = kMapScalars + kGripperFrameScalars;
constexpr double kSpotSigma = 2.0;  // px, the argmax marker channel
// + u32 version, input size, gamma (millionths), flags (bit 0: trained with heights), length + archive
constexpr char kMagic[] = "IRLTRUSTNET\n";
constexpr std::uint32_t kVersion = 2;

struct TrustLayer {
  const char* name;
  int in, out;  // channels (conv) or features (fc)
  bool conv;
  int kernel;   // conv: side (3 or 1)
};
// g* = global branch, l* = gripper-frame branch (l4: the 1 x 1 reduction), f* = classifier.
constexpr TrustLayer kLayers[] = {
    {"g1", 3, 8, true, 3},  {"g2", 8, 16, true, 3}, {"g3", 16, 16, true, 3},
    {"l1", kGripperFrameChannels, 8, true, 3}, {"l2", 8, 16, true, 3}, {"l3", 16, 16, true, 3},
    {"l4", 16, kFrameKept, true, 1},
    {"f1", 32 + 32 + kFrameKept * kFrameCoarse * kFrameCoarse + kScalars, 32, false, 0}, {"f2", 32, 1, false, 0}};
constexpr int kL4 = 6, kF1 = 7, kF2 = 8;
constexpr int kLayerCount = sizeof(kLayers) / sizeof(kLayers[0]);

struct TrustParams {
  std::vector<torch::Tensor> w, b;
};

void ConfigureTrust(int threads) {
  PinCpuKernels();
  at::set_num_threads(std::max(1, threads));
  at::globalContext().setDeterministicAlgorithms(true, /*warn_only=*/false);
}

TrustParams InitTrustParams(at::Generator& gen) {
  TrustParams p;
  torch::NoGradGuard no_grad;
  for (const TrustLayer& l : kLayers) {
    const int fan_in = l.conv ? l.in * l.kernel * l.kernel : l.in;
    auto w = l.conv ? torch::empty({l.out, l.in, l.kernel, l.kernel}) : torch::empty({l.out, l.in});
    const double bound = std::sqrt(6.0 / fan_in);  // He-uniform for ReLU
    w.uniform_(-bound, bound, gen);
    p.w.push_back(w);
    p.b.push_back(torch::zeros({l.out}));
  }
  return p;
}

torch::Tensor Pool(const torch::Tensor& a) {  // [B,C,h,w] -> [B,2C]: mean and max
  return torch::cat({a.mean({2, 3}), a.amax({2, 3})}, 1);
}

// Logit of tau for inputs: global [B,3,n,n], frame [B,4,40,40], scalars [B,kScalars].
torch::Tensor Forward(const TrustParams& p, const torch::Tensor& global, const torch::Tensor& frame,
                      const torch::Tensor& scalars) {
  torch::Tensor g = global;
  for (int i = 0; i < 3; ++i) g = torch::relu(torch::conv2d(g, p.w[i], p.b[i], 2, 1));
  torch::Tensor l = frame;
  for (int i = 3; i < 6; ++i) l = torch::relu(torch::conv2d(l, p.w[i], p.b[i], 2, 1));
  const torch::Tensor kept = torch::relu(torch::conv2d(l, p.w[kL4], p.b[kL4])).flatten(1);
  torch::Tensor h = torch::cat({Pool(g), Pool(l), kept, scalars}, 1);
  h = torch::relu(torch::linear(h, p.w[kF1], p.b[kF1]));
  return torch::linear(h, p.w[kF2], p.b[kF2]).squeeze(1);
}

// Eq. A.2 on log-probabilities (mean over the batch).
torch::Tensor LossFromLogs(const torch::Tensor& log_p, const torch::Tensor& log_1mp, const torch::Tensor& y,
                           const torch::Tensor& s, double w_fail, double w_success) {
  return -(s * (w_fail * y * log_p + w_success * (1 - y) * log_1mp)).mean();
}

torch::Tensor LossFromLogits(const torch::Tensor& z, const torch::Tensor& y, const torch::Tensor& s, double w_fail,
                             double w_success) {
  return LossFromLogs(-torch::softplus(-z), -torch::softplus(z), y, s, w_fail, w_success);
}

// The inputs of one decision, written into preallocated buffers.
void Features(const ShapeImage& shape, const GraspMap& map, const GraspPixel* decision, const SensedHeights* sensed,
              float* global, float* frame, float* scalars) {
  const int n = shape.size;
  const std::size_t px = static_cast<std::size_t>(n) * n;
  const GraspPixel g = decision ? *decision : GraspFromMap(shape, map);
  const int gc = g.valid ? g.col : n / 2, gr = g.valid ? g.row : n / 2;
  int objects = 0, positive = 0, near_max = 0;
  double sum = 0.0, second = -1.0;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * n + c;
      const bool obj = shape.pixels[i] != 0;
      const float v = obj ? map.values[i] : 0.0f;
      global[i] = obj ? 1.0f : 0.0f;
      global[px + i] = v;
      const double d2 = (c - gc) * (c - gc) + (r - gr) * (r - gr);
      global[2 * px + i] = g.valid ? static_cast<float>(std::exp(-d2 / (2 * kSpotSigma * kSpotSigma))) : 0.0f;
      if (!obj) continue;
      ++objects;
      sum += v;
      positive += v > 0.0f;
      near_max += g.valid && v >= g.value - 0.1f;
      if (d2 > 64.0) second = std::max(second, static_cast<double>(v));
    }
  GripperFrameOptions fo;
  fo.size = kFrame;
  const GripperFrame f = MakeGripperFrame(shape, map, g, sensed, fo);
  std::copy(f.channels.begin(), f.channels.end(), frame);
  std::copy(f.scalars.begin(), f.scalars.end(), scalars + kMapScalars);
  const double value = g.valid ? g.value : -1.0;
  scalars[0] = static_cast<float>(value);
  scalars[1] = static_cast<float>(second);
  scalars[2] = static_cast<float>(value - second);
  scalars[3] = objects ? static_cast<float>(sum / objects) : 0.0f;
  scalars[4] = objects ? static_cast<float>(static_cast<double>(positive) / objects) : 0.0f;
  scalars[5] = objects ? static_cast<float>(static_cast<double>(near_max) / objects) : 0.0f;
}

struct Inputs {
  torch::Tensor global, frame, scalars;
};

Inputs MakeInputs(const std::vector<const ShapeImage*>& shapes, const std::vector<const GraspMap*>& maps,
                  const std::vector<const GraspPixel*>& decisions, const std::vector<const SensedHeights*>& sensed,
                  int n) {
  const auto N = static_cast<long>(shapes.size());
  constexpr long kFramePlanes = static_cast<long>(kGripperFrameChannels) * kFrame * kFrame;
  Inputs in{torch::empty({N, 3, n, n}), torch::empty({N, kGripperFrameChannels, kFrame, kFrame}),
            torch::empty({N, kScalars})};
  for (long k = 0; k < N; ++k)
    Features(*shapes[k], *maps[k], decisions[k], sensed[k], in.global.data_ptr<float>() + k * 3 * n * n,
             in.frame.data_ptr<float>() + k * kFramePlanes, in.scalars.data_ptr<float>() + k * kScalars);
  return in;
}

void CheckSizes(const ShapeImage& s, const GraspMap& m, int n, const char* what) {
  const std::size_t px = static_cast<std::size_t>(n) * n;
  if (s.size != n || m.size != n || s.pixels.size() != px || m.values.size() != px)
    throw std::invalid_argument(std::string(what) + ": shape/map size differs from " + std::to_string(n));
}

std::string TrustArchiveBytes(const TrustParams& p) {
  torch::serialize::OutputArchive archive;
  for (int i = 0; i < kLayerCount; ++i) {
    archive.write(std::string(kLayers[i].name) + "_w", p.w[i].detach().clone());
    archive.write(std::string(kLayers[i].name) + "_b", p.b[i].detach().clone());
  }
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

}  // namespace

double WeightedBce(const std::vector<double>& p, const std::vector<int>& wrong, double w_fail, double w_success,
                   const std::vector<double>& sample_weights) {
  if (p.empty() || p.size() != wrong.size() || (!sample_weights.empty() && sample_weights.size() != p.size()))
    throw std::invalid_argument("WeightedBce: empty input or size mismatch");
  if (!(w_fail >= 0.0) || !(w_success >= 0.0)) throw std::invalid_argument("WeightedBce: negative class weight");
  const long n = static_cast<long>(p.size());
  std::vector<float> pf(n), yf(n), sf(n, 1.0f);
  for (long i = 0; i < n; ++i) {
    if (!(p[i] >= 0.0 && p[i] <= 1.0)) throw std::invalid_argument("WeightedBce: p outside [0, 1]");
    if (wrong[i] != 0 && wrong[i] != 1) throw std::invalid_argument("WeightedBce: labels must be 0 or 1");
    pf[i] = static_cast<float>(p[i]);
    yf[i] = static_cast<float>(wrong[i]);
    if (!sample_weights.empty()) {
      if (!(sample_weights[i] >= 0.0)) throw std::invalid_argument("WeightedBce: negative sample weight");
      sf[i] = static_cast<float>(sample_weights[i]);
    }
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor tp = torch::from_blob(pf.data(), {n}).to(torch::kDouble);
  const torch::Tensor ty = torch::from_blob(yf.data(), {n}).to(torch::kDouble);
  const torch::Tensor ts = torch::from_blob(sf.data(), {n}).to(torch::kDouble);
  const torch::Tensor log_p = torch::log(tp.clamp_min(1e-12)), log_1mp = torch::log((1 - tp).clamp_min(1e-12));
  return LossFromLogs(log_p, log_1mp, ty, ts, w_fail, w_success).item<double>();
}

struct TrustNet::Impl {
  TrustParams params;
  int input_size = 64;
  double gamma = 1.0;
  bool with_heights = false;  // some training sample had sensed heights
};

TrustNet::TrustNet() = default;
TrustNet::~TrustNet() = default;
TrustNet::TrustNet(const TrustNet&) = default;
TrustNet& TrustNet::operator=(const TrustNet&) = default;
TrustNet::TrustNet(TrustNet&&) noexcept = default;
TrustNet& TrustNet::operator=(TrustNet&&) noexcept = default;
TrustNet::TrustNet(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}

int TrustNet::input_size() const { return impl_ ? impl_->input_size : 0; }
double TrustNet::gamma() const { return impl_ ? impl_->gamma : 0.0; }
bool TrustNet::trained_with_heights() const { return impl_ && impl_->with_heights; }

TrustNet TrustNet::Train(const std::vector<TrustSample>& samples, const TrustNetOptions& o, TrustNetReport* report) {
  if (samples.empty()) throw std::invalid_argument("TrustNet::Train: empty calibration set");
  if (o.epochs <= 0 || o.batch_size <= 0 || !(o.learning_rate > 0.0) || !(o.gamma > 0.0) || !(o.weight_decay >= 0.0))
    throw std::invalid_argument("TrustNet::Train: epochs, batch_size, learning_rate and gamma must be positive");
  const int n = samples.front().shape.size;
  if (n < kMinInput) throw std::invalid_argument("TrustNet::Train: shape smaller than 16 pixels");
  std::vector<const ShapeImage*> shapes;
  std::vector<const GraspMap*> maps;
  std::vector<const GraspPixel*> decisions;
  std::vector<const SensedHeights*> sensed;
  std::vector<float> y, s;
  TrustNetReport r;
  bool with_heights = false;
  for (const TrustSample& t : samples) {
    CheckSizes(t.shape, t.map, n, "TrustNet::Train");
    if (!(t.weight > 0.0) || !std::isfinite(t.weight)) throw std::invalid_argument("TrustNet::Train: bad sample weight");
    shapes.push_back(&t.shape);
    maps.push_back(&t.map);
    decisions.push_back(t.decision ? &*t.decision : nullptr);
    sensed.push_back(t.sensed ? &*t.sensed : nullptr);
    with_heights = with_heights || t.sensed.has_value();
    y.push_back(t.wrong ? 1.0f : 0.0f);
    s.push_back(static_cast<float>(t.weight));
    r.failures += t.wrong;
  }
  ConfigureTrust(o.threads);
  const std::uint64_t torch_seed = io::StreamSeed(o.seed, "trust.torch");
  torch::manual_seed(torch_seed);  // DESIGN.md §3; all draws below use the local generator
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(torch_seed);
  std::mt19937_64 rng = io::MakeStream(o.seed, "trust.shuffle");

  auto impl = std::make_shared<Impl>();
  impl->input_size = n;
  impl->gamma = o.gamma;
  impl->with_heights = with_heights;
  impl->params = InitTrustParams(gen);
  TrustParams& p = impl->params;
  const Inputs in = MakeInputs(shapes, maps, decisions, sensed, n);
  const long N = static_cast<long>(samples.size());
  const torch::Tensor ty = torch::from_blob(y.data(), {N}).clone();
  const torch::Tensor ts = torch::from_blob(s.data(), {N}).clone();
  std::vector<torch::Tensor> trainable = TrainableLayers(p.w, p.b);
  torch::optim::Adam optimiser(trainable, torch::optim::AdamOptions(o.learning_rate));
  const MinibatchLosses losses =
      TrainMinibatches(N, o.batch_size, o.epochs, rng, optimiser, [&](const torch::Tensor& idx) {
        const torch::Tensor z = Forward(p, in.global.index_select(0, idx), in.frame.index_select(0, idx),
                                        in.scalars.index_select(0, idx));
        const torch::Tensor data =
            LossFromLogits(z, ty.index_select(0, idx), ts.index_select(0, idx), o.gamma, 1.0);
        const torch::Tensor reg = SumOfSquares(p.w);  // weights only, not biases
        return BatchLoss{data + o.weight_decay * reg, data};
      });
  r.first_epoch_loss = losses.first_epoch_loss;
  r.last_epoch_loss = losses.last_epoch_loss;
  r.steps = losses.steps;
  long params = 0;
  for (auto& t : p.w) {
    t = t.detach();
    params += t.numel();
  }
  for (auto& t : p.b) {
    t = t.detach();
    params += t.numel();
  }
  r.parameters = static_cast<int>(params);
  r.samples = static_cast<int>(N);
  if (report) *report = r;
  return TrustNet(impl);
}

double TrustNet::Predict(const ShapeImage& shape, const GraspMap& map, const GraspPixel* decision,
                         const SensedHeights* sensed) const {
  if (!impl_) throw std::logic_error("TrustNet::Predict: untrained network");
  CheckSizes(shape, map, impl_->input_size, "TrustNet::Predict");
  static const bool configured = [] {  // one thread on any machine (a loaded network may never have trained here)
    ConfigureTrust(1);
    return true;
  }();
  (void)configured;
  return 1.0 / (1.0 + std::exp(-PredictLogit(shape, map, decision, sensed)));
}

double TrustNet::PredictLogit(const ShapeImage& shape, const GraspMap& map, const GraspPixel* decision,
                              const SensedHeights* sensed) const {
  if (!impl_) throw std::logic_error("TrustNet::PredictLogit: untrained network");
  CheckSizes(shape, map, impl_->input_size, "TrustNet::PredictLogit");
  static const bool configured = [] {
    ConfigureTrust(1);
    return true;
  }();
  (void)configured;
  torch::NoGradGuard no_grad;
  const Inputs in = MakeInputs({&shape}, {&map}, {decision}, {impl_->with_heights ? sensed : nullptr},
                               impl_->input_size);
  return Forward(impl_->params, in.global, in.frame, in.scalars).item<double>();
}

std::string TrustNet::Save() const {
  if (!impl_) throw std::logic_error("TrustNet::Save: untrained network");
  std::string out(kMagic);
  auto put32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  const std::string archive = TrustArchiveBytes(impl_->params);
  put32(kVersion);
  put32(static_cast<std::uint32_t>(impl_->input_size));
  put32(static_cast<std::uint32_t>(std::llround(impl_->gamma * 1e6)));
  put32(impl_->with_heights ? 1u : 0u);
  put32(static_cast<std::uint32_t>(archive.size()));
  return out + archive;
}

TrustNet TrustNet::Load(const std::string& bytes) {
  const std::size_t magic = sizeof(kMagic) - 1;
  constexpr std::size_t kHeader = 20;
  if (bytes.size() < magic + kHeader || bytes.compare(0, magic, kMagic) != 0)
    throw std::runtime_error("TrustNet::Load: not a TrustNet (bad magic or truncated header)");
  auto get32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    return v;
  };
  const std::uint32_t version = get32(magic), size = get32(magic + 4), gamma = get32(magic + 8),
                      flags = get32(magic + 12), length = get32(magic + 16);
  if (version != kVersion)
    throw std::runtime_error("TrustNet::Load: unsupported version " + std::to_string(version) + " (expected " +
                             std::to_string(kVersion) + ")");
  if (size < static_cast<std::uint32_t>(kMinInput) || size > 1024)
    throw std::runtime_error("TrustNet::Load: bad input size " + std::to_string(size));
  if (gamma == 0) throw std::runtime_error("TrustNet::Load: bad gamma");
  if (flags > 1) throw std::runtime_error("TrustNet::Load: unknown flags " + std::to_string(flags));
  if (bytes.size() != magic + kHeader + length)
    throw std::runtime_error("TrustNet::Load: truncated or padded (" + std::to_string(bytes.size()) +
                             " bytes, header says " + std::to_string(magic + kHeader + length) + ")");
  ConfigureTrust(1);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(0);
  auto impl = std::make_shared<Impl>();
  impl->input_size = static_cast<int>(size);
  impl->gamma = gamma * 1e-6;
  impl->with_heights = flags & 1u;
  impl->params = InitTrustParams(gen);
  try {
    torch::serialize::InputArchive archive;
    const std::string body = bytes.substr(magic + kHeader);
    archive.load_from(body.data(), body.size());
    for (int i = 0; i < kLayerCount; ++i) {
      torch::Tensor w, b;
      archive.read(std::string(kLayers[i].name) + "_w", w);
      archive.read(std::string(kLayers[i].name) + "_b", b);
      if (!w.sizes().equals(impl->params.w[i].sizes()) || !b.sizes().equals(impl->params.b[i].sizes()) ||
          w.scalar_type() != torch::kFloat || b.scalar_type() != torch::kFloat)
        throw std::runtime_error(std::string("TrustNet::Load: layer ") + kLayers[i].name +
                                 " has the wrong shape or type");
      impl->params.w[i] = w.contiguous().clone();
      impl->params.b[i] = b.contiguous().clone();
    }
  } catch (const c10::Error& e) {
    const std::string msg = e.what_without_backtrace();
    throw std::runtime_error("TrustNet::Load: not a valid weight archive (" + msg.substr(0, 200) + ")");
  }
  return TrustNet(impl);
}

std::vector<float> TrustNet::Weights() const {
  std::vector<float> out;
  if (!impl_) return out;
  for (int i = 0; i < kLayerCount; ++i)
    for (const torch::Tensor* t : {&impl_->params.w[i], &impl_->params.b[i]}) {
      const torch::Tensor c = t->contiguous();
      out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    }
  return out;
}

}  // namespace irl::agent::learning
