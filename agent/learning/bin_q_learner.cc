// BinQLearner of bin_q_learner.h: the Q-network on rotated heightmap views, Double DQN with a
// target network, experience replay, epsilon-greedy. The one translation unit of the bin
// learner that includes torch.
#include "agent/learning/bin_q_learner.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "agent/learning/affordance_network.h"
#include "agent/learning/bin_rotation.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

using affordance_net::kEncoderLayers;
using affordance_net::Params;

struct QLayer {
  const char* name;
  int in, out;
};
// The Q head on the encoder's 32 channels at 1/8 resolution; q4 also sees the input canvas.
constexpr QLayer kQHead[] = {{"q1", 32, 16}, {"q2", 16, 8}, {"q3", 8, 8}, {"q4", 9, 2}};
constexpr int kLayers = kEncoderLayers + 4;
constexpr float kInfeasible = -std::numeric_limits<float>::infinity();

std::string LayerName(int i) {
  return i < kEncoderLayers ? affordance_net::kEncoder[i].name : kQHead[i - kEncoderLayers].name;
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("BinQLearner: cannot read the encoder file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

torch::Tensor Up2(const torch::Tensor& x) {
  return torch::upsample_bilinear2d(x, {x.size(2) * 2, x.size(3) * 2}, /*align_corners=*/false);
}

// Both Q-maps of canvases x [B,1,m,m] -> [B,2,m,m] (channel 0 push, 1 grasp).
torch::Tensor Forward(const Params& p, const torch::Tensor& x) {
  const torch::Tensor f = affordance_net::Encode(p, x);
  torch::Tensor h = Up2(torch::relu(torch::conv2d(f, p.w[4], p.b[4], 1, 1)));
  h = Up2(torch::relu(torch::conv2d(h, p.w[5], p.b[5], 1, 1)));
  h = Up2(torch::relu(torch::conv2d(h, p.w[6], p.b[6], 1, 1)));
  return torch::conv2d(torch::cat({h, x}, 1), p.w[7], p.b[7], 1, 1);
}

Params CloneParams(const Params& p) {
  Params c;
  for (const auto& w : p.w) c.w.push_back(w.detach().clone());
  for (const auto& b : p.b) c.b.push_back(b.detach().clone());
  return c;
}

void CopyInto(Params& dst, const Params& src) {
  torch::NoGradGuard no_grad;
  for (std::size_t i = 0; i < dst.w.size(); ++i) {
    dst.w[i].copy_(src.w[i]);
    dst.b[i].copy_(src.b[i]);
  }
}

// A canvas size that holds the Q grid in every rotation and that the encoder's three stride-2
// layers and the head's three x2 upsamplings bring back to itself (a multiple of 8).
int CanvasCells(int q) { return static_cast<int>(std::ceil((q * std::sqrt(2.0) + 2.0) / 8.0)) * 8; }

struct Transition {
  std::vector<float> grid, next_grid;  // the scaled Q-grid inputs
  BinAction action;
  float reward = 0.0f;
  bool terminal = false;
};

struct Greedy {
  int primitive = 0, rotation = 0, cell = 0;
  float q = kInfeasible;
};

}  // namespace

struct BinQLearner::Impl {
  BinQOptions o;
  int q = 0, m = 0;
  std::vector<std::vector<int>> source, cell_of;  // per rotation
  std::vector<std::uint8_t> feasible[2];          // per primitive, q x q
  std::vector<std::uint8_t> inside;               // q x q: the cell lies inside the walls
  Params online, target;
  std::unique_ptr<torch::optim::Adam> optimiser;
  std::mt19937_64 explore_rng, replay_rng;
  std::vector<Transition> replay;
  std::size_t replay_next = 0;
  int moves = 0, updates = 0;

  // Max-pools 2 x 2 the heightmap (m) into the Q grid (m); throws for a wrong size.
  std::vector<float> Pool(const std::vector<float>& h) const {
    const int n = o.map_cells;
    if (h.size() != static_cast<std::size_t>(n) * n)
      throw std::invalid_argument("BinQLearner: the heightmap has " + std::to_string(h.size()) + " cells, expected " +
                                  std::to_string(n * n));
    std::vector<float> g(static_cast<std::size_t>(q) * q);
    for (int r = 0; r < q; ++r)
      for (int c = 0; c < q; ++c) {
        const std::size_t i = static_cast<std::size_t>(2 * r) * n + 2 * c;
        g[static_cast<std::size_t>(r) * q + c] = std::max(std::max(h[i], h[i + 1]), std::max(h[i + n], h[i + n + 1]));
      }
    return g;
  }
  std::vector<float> Scale(const std::vector<float>& pooled) const {
    std::vector<float> s(pooled.size());
    for (std::size_t i = 0; i < s.size(); ++i)
      s[i] = std::clamp(pooled[i] / static_cast<float>(o.input_scale_m), 0.0f, 1.0f);
    return s;
  }
  // Rotation k's canvas of a scaled grid into dst (m * m floats).
  void Canvas(const std::vector<float>& grid, int k, float* dst) const {
    const std::vector<int>& src = source[k];
    for (std::size_t i = 0; i < src.size(); ++i) dst[i] = src[i] >= 0 ? grid[src[i]] : 0.0f;
  }
  torch::Tensor AllViews(const std::vector<float>& grid) const {
    torch::Tensor x = torch::empty({kBinRotations, 1, m, m});
    for (int k = 0; k < kBinRotations; ++k) Canvas(grid, k, x.data_ptr<float>() + static_cast<std::size_t>(k) * m * m);
    return x;
  }
  bool Occupied(const std::vector<float>& grid, std::size_t j) const {
    return grid[j] > static_cast<float>(o.occupied_min_height_m / o.input_scale_m);
  }
  // Per Q cell of a scaled grid: 1 where a push may start (feasible, and no occupied cell within
  // push_clear_radius_m).
  std::vector<std::uint8_t> PushStarts(const std::vector<float>& grid) const {
    std::vector<std::uint8_t> ok = feasible[0];
    const double px = 2.0 * o.map_pixel_m;
    const int reach = static_cast<int>(std::floor(o.push_clear_radius_m / px));
    for (int r = 0; r < q; ++r)
      for (int c = 0; c < q; ++c) {
        if (!Occupied(grid, static_cast<std::size_t>(r) * q + c)) continue;
        for (int dr = -reach; dr <= reach; ++dr)
          for (int dc = -reach; dc <= reach; ++dc) {
            const int rr = r + dr, cc = c + dc;
            if (rr < 0 || rr >= q || cc < 0 || cc >= q || (dr * dr + dc * dc) * px * px > o.push_clear_radius_m * o.push_clear_radius_m)
              continue;
            ok[static_cast<std::size_t>(rr) * q + cc] = 0;
          }
      }
    return ok;
  }
  // Whether a push from Q cell j in direction k meets an occupied cell inside the walls within
  // push_explore_reach_m (before a wall).
  bool PushTouches(const std::vector<float>& grid, int j, int k) const {
    const double px = 2.0 * o.map_pixel_m, a = BinRotationAngle(k);
    const int steps = static_cast<int>(std::ceil(o.push_explore_reach_m / px));
    for (int i = 1; i <= steps; ++i) {
      const int r = j / q + static_cast<int>(std::lround(i * std::sin(a)));
      const int c = j % q + static_cast<int>(std::lround(i * std::cos(a)));
      if (r < 0 || r >= q || c < 0 || c >= q) return false;
      const std::size_t cell = static_cast<std::size_t>(r) * q + c;
      if (!inside[cell]) return false;  // the line reached a wall first
      if (Occupied(grid, cell)) return true;
    }
    return false;
  }
  // Q-maps of the online or target net: [primitive][rotation][cell].
  std::vector<std::vector<std::vector<float>>> Maps(const Params& p, const std::vector<float>& grid) const {
    const std::vector<std::uint8_t> push_ok = PushStarts(grid);
    const std::vector<std::uint8_t>* allowed[2] = {&push_ok, &feasible[1]};
    torch::NoGradGuard no_grad;
    const torch::Tensor out = Forward(p, AllViews(grid)).contiguous();
    const float* v = out.data_ptr<float>();
    std::vector<std::vector<std::vector<float>>> maps(2, std::vector<std::vector<float>>(kBinRotations));
    for (int a = 0; a < 2; ++a)
      for (int k = 0; k < kBinRotations; ++k) {
        const float* plane = v + (static_cast<std::size_t>(k) * 2 + a) * m * m;
        std::vector<float>& map = maps[a][k];
        map.resize(static_cast<std::size_t>(q) * q);
        for (std::size_t j = 0; j < map.size(); ++j) map[j] = (*allowed[a])[j] ? plane[cell_of[k][j]] : kInfeasible;
      }
    return maps;
  }
  static Greedy Best(const std::vector<std::vector<std::vector<float>>>& maps) {
    Greedy g;
    for (int a = 0; a < 2; ++a)
      for (int k = 0; k < kBinRotations; ++k)
        for (std::size_t j = 0; j < maps[a][k].size(); ++j)
          if (maps[a][k][j] > g.q) g = {a, k, static_cast<int>(j), maps[a][k][j]};
    return g;
  }
  double Epsilon() const {
    if (moves >= o.epsilon_decay_moves || o.epsilon_decay_moves <= 0) return o.epsilon_end;
    return o.epsilon_start + (o.epsilon_end - o.epsilon_start) * moves / static_cast<double>(o.epsilon_decay_moves);
  }
  // The bootstrapped target of a transition (Double DQN).
  float Target(const Transition& t) const {
    if (t.terminal) return t.reward;
    const Greedy next = Best(Maps(online, t.next_grid));
    if (next.q == kInfeasible) return t.reward;
    torch::NoGradGuard no_grad;
    torch::Tensor x = torch::empty({1, 1, m, m});
    Canvas(t.next_grid, next.rotation, x.data_ptr<float>());
    const torch::Tensor out = Forward(target, x).contiguous();
    const float value = out.data_ptr<float>()[static_cast<std::size_t>(next.primitive) * m * m + cell_of[next.rotation][next.cell]];
    return t.reward + static_cast<float>(o.gamma) * value;
  }
  void MakeOptimiser() {
    std::vector<torch::Tensor> trainable;
    for (int i = o.finetune_encoder ? 0 : kEncoderLayers; i < kLayers; ++i) {
      trainable.push_back(online.w[i]);
      trainable.push_back(online.b[i]);
    }
    optimiser = std::make_unique<torch::optim::Adam>(trainable, torch::optim::AdamOptions(o.learning_rate));
  }
};

BinQLearner::BinQLearner(const BinQOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.o = options;
  if (options.map_cells <= 0 || options.map_cells % 2 != 0 || options.map_pixel_m <= 0.0 || options.input_scale_m <= 0.0)
    throw std::invalid_argument("BinQLearner: map_cells must be positive and even, map_pixel_m and input_scale_m positive");
  if (options.replay_capacity < 1 || options.replay_batch < 0 || options.target_sync_updates < 1 || options.gamma < 0.0 ||
      options.gamma >= 1.0 || options.learning_rate <= 0.0 || options.push_clear_radius_m < 0.0 ||
      options.push_explore_reach_m <= 0.0)
    throw std::invalid_argument("BinQLearner: replay_capacity >= 1, replay_batch >= 0, target_sync_updates >= 1, "
                                "gamma in [0, 1), a positive learning_rate and push_explore_reach_m and a "
                                "non-negative push_clear_radius_m are required");
  affordance_net::Configure(options.threads);
  s.q = options.map_cells / 2;
  s.m = CanvasCells(s.q);
  for (int k = 0; k < kBinRotations; ++k) {
    s.source.push_back(RotatedViewSource(s.q, s.m, k));
    s.cell_of.push_back(RotatedViewCellOf(s.q, s.m, k));
  }
  s.inside.assign(static_cast<std::size_t>(s.q) * s.q, 0);
  for (int r = 0; r < s.q; ++r)
    for (int c = 0; c < s.q; ++c) {
      double dx = 0.0, dy = 0.0;
      QCellOffset(r, c, &dx, &dy);
      const double half = options.bin_inner_half_size_m - options.map_pixel_m;  // the cell's half-width
      s.inside[static_cast<std::size_t>(r) * s.q + c] = std::abs(dx) < half && std::abs(dy) < half;
    }
  const double margins[2] = {options.push_region_margin_m, options.grasp_region_margin_m};
  for (int a = 0; a < 2; ++a) {
    s.feasible[a].assign(static_cast<std::size_t>(s.q) * s.q, 0);
    const double half = options.bin_inner_half_size_m - margins[a];
    for (int r = 0; r < s.q; ++r)
      for (int c = 0; c < s.q; ++c) {
        double dx = 0.0, dy = 0.0;
        QCellOffset(r, c, &dx, &dy);
        s.feasible[a][static_cast<std::size_t>(r) * s.q + c] = std::abs(dx) <= half && std::abs(dy) <= half;
      }
  }
  at::Generator gen = affordance_net::MakeGenerator(io::StreamSeed(options.seed, "learning.binq.init"));
  s.online = affordance_net::InitParams(gen);  // the encoder's layers; the affordance head is replaced below
  s.online.w.resize(kEncoderLayers);
  s.online.b.resize(kEncoderLayers);
  {
    torch::NoGradGuard no_grad;
    for (const QLayer& l : kQHead) {
      torch::Tensor w = torch::empty({l.out, l.in, 3, 3});
      const double bound = std::sqrt(6.0 / (l.in * 9.0));  // He-uniform, as the encoder's
      w.uniform_(-bound, bound, gen);
      s.online.w.push_back(w);
      s.online.b.push_back(torch::zeros({l.out}));
    }
  }
  if (options.use_pretrained) {
    if (options.encoder_file.empty()) throw std::invalid_argument("BinQLearner: use_pretrained but no encoder_file");
    affordance_net::ReadArchive(ReadFileBytes(options.encoder_file), 0, kEncoderLayers, s.online,
                                "encoder file '" + options.encoder_file + "'");
  }
  for (int i = 0; i < kLayers; ++i) {
    const bool train = options.finetune_encoder || i >= kEncoderLayers;
    s.online.w[i].set_requires_grad(train);
    s.online.b[i].set_requires_grad(train);
  }
  s.target = CloneParams(s.online);
  s.MakeOptimiser();
  s.explore_rng = io::MakeStream(options.seed, "learning.binq.explore");
  s.replay_rng = io::MakeStream(options.seed, "learning.binq.replay");
}

BinQLearner::~BinQLearner() = default;
BinQLearner::BinQLearner(BinQLearner&&) noexcept = default;
BinQLearner& BinQLearner::operator=(BinQLearner&&) noexcept = default;

const BinQOptions& BinQLearner::options() const { return impl_->o; }
int BinQLearner::q_cells() const { return impl_->q; }
double BinQLearner::q_pixel_m() const { return 2.0 * impl_->o.map_pixel_m; }
void BinQLearner::QCellOffset(int row, int col, double* dx_m, double* dy_m) const {
  const double px = q_pixel_m(), half = 0.5 * impl_->q;
  *dx_m = (col + 0.5 - half) * px;
  *dy_m = (row + 0.5 - half) * px;
}
int BinQLearner::moves() const { return impl_->moves; }
int BinQLearner::updates() const { return impl_->updates; }
double BinQLearner::Epsilon() const { return impl_->Epsilon(); }

std::vector<std::vector<std::vector<float>>> BinQLearner::QMaps(const std::vector<float>& height_m) const {
  return impl_->Maps(impl_->online, impl_->Scale(impl_->Pool(height_m)));
}

BinAction BinQLearner::Choose(const std::vector<float>& height_m, bool explore) {
  Impl& s = *impl_;
  const std::vector<float> pooled = s.Pool(height_m);
  const auto maps = s.Maps(s.online, s.Scale(pooled));
  BinAction a;
  if (explore && std::uniform_real_distribution<double>(0.0, 1.0)(s.explore_rng) < s.Epsilon()) {
    int prim = std::uniform_int_distribution<int>(0, 1)(s.explore_rng);
    const int k = std::uniform_int_distribution<int>(0, kBinRotations - 1)(s.explore_rng);
    const std::vector<float> grid = s.Scale(pooled);
    std::vector<int> cells, aimed;
    if (prim == 0) {  // push starts (finite on the push maps), those that touch a part first
      for (std::size_t j = 0; j < pooled.size(); ++j) {
        if (maps[0][k][j] == kInfeasible) continue;
        cells.push_back(static_cast<int>(j));
        if (s.PushTouches(grid, static_cast<int>(j), k)) aimed.push_back(static_cast<int>(j));
      }
      if (cells.empty()) prim = 1;
    }
    if (prim == 1) {
      for (std::size_t j = 0; j < pooled.size(); ++j) {
        if (!s.feasible[1][j]) continue;
        cells.push_back(static_cast<int>(j));
        if (s.Occupied(grid, j)) aimed.push_back(static_cast<int>(j));
      }
    }
    const std::vector<int>& pool = aimed.empty() ? cells : aimed;
    const int j = pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(s.explore_rng)];
    a.primitive = static_cast<BinPrimitive>(prim);
    a.rotation = k;
    a.row = j / s.q;
    a.col = j % s.q;
    a.q = maps[prim][k][j];
    a.explored = true;
    return a;
  }
  const Greedy g = Impl::Best(maps);
  a.primitive = static_cast<BinPrimitive>(g.primitive);
  a.rotation = g.rotation;
  a.row = g.cell / s.q;
  a.col = g.cell % s.q;
  a.q = g.q;
  return a;
}

double BinQLearner::Learn(const std::vector<float>& height_m, const BinAction& action, double reward,
                          const std::vector<float>& next_height_m, bool terminal) {
  Impl& s = *impl_;
  if (action.rotation < 0 || action.rotation >= kBinRotations || action.row < 0 || action.row >= s.q || action.col < 0 ||
      action.col >= s.q)
    throw std::invalid_argument("BinQLearner::Learn: the action is not on the Q grid");
  Transition newest{s.Scale(s.Pool(height_m)), s.Scale(s.Pool(next_height_m)), action, static_cast<float>(reward), terminal};
  std::vector<const Transition*> batch{&newest};
  for (int i = 0; i < s.o.replay_batch && !s.replay.empty(); ++i)
    batch.push_back(&s.replay[std::uniform_int_distribution<std::size_t>(0, s.replay.size() - 1)(s.replay_rng)]);
  const auto B = static_cast<long>(batch.size());
  torch::Tensor x = torch::empty({B, 1, s.m, s.m});
  std::vector<float> y(batch.size());
  std::vector<long> index(batch.size());
  for (long b = 0; b < B; ++b) {
    const Transition& t = *batch[b];
    s.Canvas(t.grid, t.action.rotation, x.data_ptr<float>() + static_cast<std::size_t>(b) * s.m * s.m);
    y[b] = s.Target(t);
    const int cell = t.action.row * s.q + t.action.col;
    index[b] = ((b * 2 + static_cast<int>(t.action.primitive)) * static_cast<long>(s.m) * s.m) + s.cell_of[t.action.rotation][cell];
  }
  const torch::Tensor out = Forward(s.online, x).reshape({-1});
  const torch::Tensor pred = out.index_select(0, torch::tensor(index, torch::kLong));
  const torch::Tensor loss = torch::smooth_l1_loss(pred, torch::tensor(y));
  s.optimiser->zero_grad();
  loss.backward();
  s.optimiser->step();
  ++s.updates;
  if (s.updates % s.o.target_sync_updates == 0) CopyInto(s.target, s.online);
  if (static_cast<int>(s.replay.size()) < s.o.replay_capacity) {
    s.replay.push_back(std::move(newest));
  } else {
    s.replay[s.replay_next] = std::move(newest);
    s.replay_next = (s.replay_next + 1) % s.replay.size();
  }
  ++s.moves;
  return loss.item<double>();
}

std::string BinQLearner::SaveBytes() const {
  const Impl& s = *impl_;
  torch::serialize::OutputArchive archive;
  for (int i = 0; i < kLayers; ++i) {
    archive.write("online_" + LayerName(i) + "_w", s.online.w[i].detach().clone());
    archive.write("online_" + LayerName(i) + "_b", s.online.b[i].detach().clone());
    archive.write("target_" + LayerName(i) + "_w", s.target.w[i].detach().clone());
    archive.write("target_" + LayerName(i) + "_b", s.target.b[i].detach().clone());
  }
  archive.write("counters", torch::tensor(std::vector<long>{s.q, s.moves, s.updates}, torch::kLong));
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

void BinQLearner::LoadBytes(const std::string& bytes, const std::string& what) {
  Impl& s = *impl_;
  Params online = CloneParams(s.online), target = CloneParams(s.target);
  long moves = 0, updates = 0;
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(bytes.data(), bytes.size());
    for (int i = 0; i < kLayers; ++i) {
      for (auto* p : {&online, &target}) {
        const std::string prefix = (p == &online ? "online_" : "target_") + LayerName(i);
        torch::Tensor w, b;
        archive.read(prefix + "_w", w);
        archive.read(prefix + "_b", b);
        if (!w.sizes().equals(p->w[i].sizes()) || !b.sizes().equals(p->b[i].sizes()) || w.scalar_type() != torch::kFloat ||
            b.scalar_type() != torch::kFloat)
          throw std::runtime_error(what + ": layer " + prefix + " has the wrong shape or type");
        p->w[i] = w.contiguous().clone();
        p->b[i] = b.contiguous().clone();
      }
    }
    torch::Tensor counters;
    archive.read("counters", counters);
    if (counters.numel() != 3 || counters.scalar_type() != torch::kLong || counters[0].item<long>() != s.q)
      throw std::runtime_error(what + ": the counters do not belong to a learner of this grid");
    moves = counters[1].item<long>();
    updates = counters[2].item<long>();
  } catch (const c10::Error& e) {
    const std::string msg = e.what_without_backtrace();
    throw std::runtime_error(what + ": not a bin Q-learner archive (" + msg.substr(0, 200) + ")");
  }
  CopyInto(s.online, online);
  CopyInto(s.target, target);
  s.moves = static_cast<int>(moves);
  s.updates = static_cast<int>(updates);
  s.replay.clear();
  s.replay_next = 0;
  s.MakeOptimiser();
}

}  // namespace irl::agent::learning
