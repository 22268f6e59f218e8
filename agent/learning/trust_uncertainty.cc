// The trust methods of trust_uncertainty.h (torch-free: the networks are behind their pimpls).
#include "agent/learning/trust_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agent/learning/contact_check.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

// TrustNet's tau from its logit, as TrustNet::Predict computes it.
double Sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

// log(sigmoid(z)) without overflow.
double LogSigmoid(double z) { return z >= 0.0 ? -std::log1p(std::exp(-z)) : z - std::log1p(std::exp(z)); }

double LogAddExp(double a, double b) {
  const double m = std::max(a, b);
  return m + std::log1p(std::exp(std::min(a, b) - m));
}

// logit((sigmoid(a) + sigmoid(b)) / 2) = log(p_a + p_b) - log((1 - p_a) + (1 - p_b)), in the log
// domain: increasing in the mean probability and finite wherever the logits are.
double LogitOfMeanProbability(double a, double b) {
  return LogAddExp(LogSigmoid(a), LogSigmoid(b)) - LogAddExp(LogSigmoid(-a), LogSigmoid(-b));
}

class MapValue final : public TrustEstimator {
 public:
  TrustMethod method() const override { return TrustMethod::kMapValue; }
  TrustEstimate Estimate(const ShapeImage&, const GraspMap&, const GraspPixel& grasp,
                         const SensedHeights*) const override {
    TrustEstimate e;
    e.method = method();
    // An invalid decision (no object pixel) is as risky as it gets.
    e.tau = grasp.valid ? std::clamp((1.0 - grasp.value) / 2.0, 0.0, 1.0) : 1.0;
    e.score = e.tau;
    return e;
  }
};

class ContactCheck final : public TrustEstimator {
 public:
  TrustMethod method() const override { return TrustMethod::kContactCheck; }
  TrustEstimate Estimate(const ShapeImage& shape, const GraspMap& map, const GraspPixel& grasp,
                         const SensedHeights*) const override {
    TrustEstimate e;
    e.method = method();
    std::optional<std::array<PadPatch, 2>> pads;
    if (grasp.valid) {
      const Eigen::Vector2d at = shape.ImageToCrop(grasp.image_px.x(), grasp.image_px.y());
      const PadClosing c = ClosePads(shape, at, grasp.closing_angle_rad);
      if (c.feasible) pads = c.pads;
    }
    e.tau = e.score = ContactRisk(shape, map, grasp, pads);
    return e;
  }
};

class TrustNetMethod final : public TrustEstimator {
 public:
  explicit TrustNetMethod(TrustNet net) : net_(std::move(net)) {
    if (!net_.Valid()) throw std::invalid_argument("MakeTrustNetEstimator: untrained TrustNet");
  }
  TrustMethod method() const override { return TrustMethod::kTrustNet; }
  TrustEstimate Estimate(const ShapeImage& shape, const GraspMap& map, const GraspPixel& grasp,
                         const SensedHeights* sensed) const override {
    TrustEstimate e;
    e.method = method();
    e.score = net_.PredictLogit(shape, map, &grasp, sensed);
    e.tau = Sigmoid(e.score);
    return e;
  }

 private:
  TrustNet net_;
};

class PracticeTrustNet final : public TrustEstimator {
 public:
  PracticeTrustNet(TrustNet net, const PlattScaling& platt) : net_(std::move(net)), platt_(platt) {
    if (!net_.Valid()) throw std::invalid_argument("MakePracticeTrustNetEstimator: untrained TrustNet");
  }
  TrustMethod method() const override { return TrustMethod::kTrustNetPractice; }
  TrustEstimate Estimate(const ShapeImage& shape, const GraspMap& map, const GraspPixel& grasp,
                         const SensedHeights* sensed) const override {
    TrustEstimate e;
    e.method = method();
    const double z = net_.PredictLogit(shape, map, &grasp, sensed);
    e.score = platt_.Score(z);
    e.tau = platt_.Tau(z);
    return e;
  }

 private:
  TrustNet net_;
  PlattScaling platt_;
};

class WeightedEnsemble final : public TrustEstimator {
 public:
  WeightedEnsemble(TrustNet a, TrustNet b) : a_(std::move(a)), b_(std::move(b)) {
    if (!a_.Valid() || !b_.Valid()) throw std::invalid_argument("MakeWeightedTrustNetEnsemble: untrained TrustNet");
  }
  TrustMethod method() const override { return TrustMethod::kTrustNetWeightedEnsemble; }
  TrustEstimate Estimate(const ShapeImage& shape, const GraspMap& map, const GraspPixel& grasp,
                         const SensedHeights* sensed) const override {
    TrustEstimate e;
    e.method = method();
    const double za = a_.PredictLogit(shape, map, &grasp, sensed), zb = b_.PredictLogit(shape, map, &grasp, sensed);
    e.member_tau[0] = Sigmoid(za);
    e.member_tau[1] = Sigmoid(zb);
    e.tau = 0.5 * (e.member_tau[0] + e.member_tau[1]);
    e.score = LogitOfMeanProbability(za, zb);
    return e;
  }

 private:
  TrustNet a_, b_;
};

class McDropout final : public TrustEstimator {
 public:
  McDropout(AffordanceModel m, const SpreadOptions& o) : model_(std::move(m)), options_(o) {
    if (!model_.Valid()) throw std::invalid_argument("MakeMcDropoutEstimator: untrained model");
    if (o.passes < 2) throw std::invalid_argument("MakeMcDropoutEstimator: passes must be >= 2");
  }
  TrustMethod method() const override { return TrustMethod::kMcDropout; }
  TrustEstimate Estimate(const ShapeImage& shape, const GraspMap&, const GraspPixel& grasp,
                         const SensedHeights*) const override {
    return SpreadEstimate(method(), shape, grasp, model_.PredictMcDropoutPasses(shape, options_.passes, options_.seed),
                          options_);
  }

 private:
  AffordanceModel model_;
  SpreadOptions options_;
};

class Ensemble final : public TrustEstimator {
 public:
  Ensemble(std::vector<AffordanceModel> m, const SpreadOptions& o) : members_(std::move(m)), options_(o) {
    if (members_.size() < 2) throw std::invalid_argument("MakeEnsembleEstimator: need >= 2 members");
    for (const auto& x : members_)
      if (!x.Valid()) throw std::invalid_argument("MakeEnsembleEstimator: untrained member");
  }
  TrustMethod method() const override { return TrustMethod::kEnsemble; }
  TrustEstimate Estimate(const ShapeImage& shape, const GraspMap& map, const GraspPixel& grasp,
                         const SensedHeights*) const override {
    std::vector<GraspMap> maps = {map};
    for (std::size_t k = 1; k < members_.size(); ++k) maps.push_back(members_[k].Predict(shape));
    return SpreadEstimate(method(), shape, grasp, maps, options_);
  }

 private:
  std::vector<AffordanceModel> members_;
  SpreadOptions options_;
};

}  // namespace

TrustEstimate SpreadEstimate(TrustMethod method, const ShapeImage& shape, const GraspPixel& grasp,
                             const std::vector<GraspMap>& maps, const SpreadOptions& o) {
  if (maps.empty()) throw std::invalid_argument("SpreadEstimate: no map");
  TrustEstimate e;
  e.method = method;
  if (!grasp.valid) {
    e.tau = e.score = 1.0;
    return e;
  }
  const std::size_t i = static_cast<std::size_t>(grasp.row) * shape.size + grasp.col;
  double sum = 0.0, sum2 = 0.0, regret = 0.0;
  for (const GraspMap& m : maps) {
    if (m.size != shape.size || m.values.size() != shape.pixels.size())
      throw std::invalid_argument("SpreadEstimate: map size differs from the shape");
    const double v = m.values[i];
    sum += v;
    sum2 += v * v;
    // How much better this map's own best pixel is than g* (0 when it agrees with the decision).
    const GraspPixel g = GraspFromMap(shape, m);
    if (g.valid) regret += std::clamp((g.value - v) / 2.0, 0.0, 1.0);
  }
  const double T = static_cast<double>(maps.size());
  const double mean = sum / T;
  e.spread = std::sqrt(std::max(0.0, sum2 / T - mean * mean));
  e.disagreement = regret / T;
  e.tau = std::clamp(o.spread_weight * std::min(1.0, 2.0 * e.spread) + (1.0 - o.spread_weight) * e.disagreement,
                     0.0, 1.0);
  e.score = e.tau;
  return e;
}

std::unique_ptr<TrustEstimator> MakeMapValueEstimator() { return std::make_unique<MapValue>(); }
std::unique_ptr<TrustEstimator> MakeContactCheckEstimator() { return std::make_unique<ContactCheck>(); }
std::unique_ptr<TrustEstimator> MakeTrustNetEstimator(TrustNet net) {
  return std::make_unique<TrustNetMethod>(std::move(net));
}
std::unique_ptr<TrustEstimator> MakePracticeTrustNetEstimator(TrustNet net, const PlattScaling& platt) {
  return std::make_unique<PracticeTrustNet>(std::move(net), platt);
}
std::unique_ptr<TrustEstimator> MakeWeightedTrustNetEnsemble(TrustNet gamma1, TrustNet gamma100) {
  return std::make_unique<WeightedEnsemble>(std::move(gamma1), std::move(gamma100));
}
std::unique_ptr<TrustEstimator> MakeMcDropoutEstimator(AffordanceModel model, const SpreadOptions& options) {
  return std::make_unique<McDropout>(std::move(model), options);
}
std::unique_ptr<TrustEstimator> MakeEnsembleEstimator(std::vector<AffordanceModel> members,
                                                      const SpreadOptions& options) {
  return std::make_unique<Ensemble>(std::move(members), options);
}

std::uint64_t EnsembleMemberSeed(std::uint64_t seed, int member) {
  return member == 0 ? seed : io::StreamSeed(seed, "trust.ensemble." + std::to_string(member));
}

std::vector<AffordanceModel> TrainEnsemble(const std::vector<TrainingExample>& demos, const TrainOptions& options,
                                           int members, std::vector<TrainReport>* reports) {
  if (members < 1) throw std::invalid_argument("TrainEnsemble: members must be >= 1");
  std::vector<AffordanceModel> out;
  if (reports) reports->clear();
  for (int k = 0; k < members; ++k) {
    TrainOptions o = options;
    o.seed = EnsembleMemberSeed(options.seed, k);
    TrainReport r;
    out.push_back(AffordanceModel::Train(demos, o, &r));
    if (reports) reports->push_back(r);
  }
  return out;
}

}  // namespace irl::agent::learning
