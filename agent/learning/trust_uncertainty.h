// The trust methods of the uncertainty-aware pickup behind one torch-free interface: each
// gives, for one decision of the acting affordance network (its map G of the shape I and the
// executed grasp pixel g* of the grasp pipeline, grasp_pipeline.h DecideGrasp), a risk tau in
// [0, 1] (higher = riskier; ask iff tau >= tau_thresh).
//
//   "map_value"                  tau = (1 - G(g*)) / 2, the trivial baseline (no extra inference)
//   "trustnet"                   tau = TrustNet(I, G, g*, sensed depth), plain BCE (gamma = 1)
//   "trustnet_weighted_ensemble" tau = (TrustNet_gamma=1 + TrustNet_gamma=100) / 2 (see below)
//   "mc_dropout"                 T dropout passes of the acting network
//   "ensemble"                   T = 5 affordance networks trained with different seeds
//   "contact_check"              no training: ContactRisk (contact_check.h) of the decision, the
//                                pads closed at the executed pixel (ClosePads from its exact crop
//                                point along its closing angle) and G under what they press
//
// Spread methods (mc_dropout, ensemble), with T maps G_1..G_T (passes or members):
//   s = the standard deviation (population) of G_t(g*) over t, at the chosen grasp pixel g*;
//   d = the argmax disagreement, soft: the mean over t of (G_t(argmax G_t) - G_t(g*)) / 2, how
//       much better each map's own best pixel is than the chosen one (0 when every map would
//       grasp at g* or on a plateau of equal value with it, 1 when every map's best pixel is +1
//       and g* is -1 for it). A hard count of argmaxes farther than r px from g* was tried
//       first: on a long authorised band the argmax wanders along a plateau of equal values,
//       so the count measured the plateau, not the doubt;
//   tau = spread_weight * min(1, 2 s) + (1 - spread_weight) * d.
// G is in [-1, 1], so s <= 1 and 2 s = 1 when the maps spread over half the range; d is in
// [0, 1] by construction. Both terms are 0 for maps that agree and 1 for maps that disagree
// completely; the mapping is monotone, so it changes ECE but no ranking metric of either term.
//
// Weighted TrustNet ensemble: the MEAN of the two probabilities. The gamma = 100 network's tau is
// shifted up for every input (the class weight shifts its logit by about ln 100), so max(tau_1,
// tau_100) would almost always be tau_100 and the ensemble would collapse to one member; the mean
// keeps the gamma = 1 network's ordering where both are low (it separates the good decisions) and
// the gamma = 100 one's where both are high (it separates the bad ones, thesis figure A.3), and
// stays in [0, 1]. It is not calibrated (its ECE carries half of the gamma = 100 shift).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/platt_scaling.h"
#include "agent/learning/trust_method.h"
#include "agent/learning/trust_net.h"

namespace irl::agent::learning {

struct TrustEstimate {
  TrustMethod method = TrustMethod::kMapValue;
  double tau = 0.0;           // in [0, 1], higher = riskier
  // The ranking key, increasing with tau and never rounded: the logit for trustnet, the logit of
  // the mean probability (computed from the two logits in double) for the weighted ensemble,
  // tau itself for the other methods. Ranking metrics order by it (reports/trust_metrics.h).
  double score = 0.0;
  double spread = 0.0;        // spread methods: s (std of G at g*); 0 otherwise
  double disagreement = 0.0;  // spread methods: d; 0 otherwise
  double member_tau[2] = {0.0, 0.0};  // trustnet_weighted_ensemble: tau of gamma = 1 and gamma = 100
};

class TrustEstimator {
 public:
  virtual ~TrustEstimator() = default;
  virtual TrustMethod method() const = 0;
  // `map` is the acting network's G of `shape`, `grasp` the executed pixel and closing angle of
  // the grasp pipeline on them (the decision), `sensed` the depth around it (gripper_frame.h; may
  // be null: unknown; only TrustNets trained with heights use it).
  // Deterministic. Throws std::invalid_argument on size mismatches.
  virtual TrustEstimate Estimate(const ShapeImage& shape, const GraspMap& map, const GraspPixel& grasp,
                                 const SensedHeights* sensed) const = 0;
  TrustEstimate Estimate(const ShapeImage& shape, const GraspMap& map, const GraspPixel& grasp) const {
    return Estimate(shape, map, grasp, nullptr);
  }
};

struct SpreadOptions {
  int passes = 20;                     // mc_dropout: T inferences
  std::uint64_t seed = 1;              // mc_dropout: the dropout masks (the same for every decision)
  double spread_weight = 0.5;
};

// tau of the spread methods from the T maps (exposed for tests).
TrustEstimate SpreadEstimate(TrustMethod method, const ShapeImage& shape, const GraspPixel& grasp,
                             const std::vector<GraspMap>& maps, const SpreadOptions& options);

std::unique_ptr<TrustEstimator> MakeMapValueEstimator();
std::unique_ptr<TrustEstimator> MakeContactCheckEstimator();
std::unique_ptr<TrustEstimator> MakeTrustNetEstimator(TrustNet net);
// trustnet_practice: score = platt.Score(the net's logit), tau = platt.Tau(logit).
std::unique_ptr<TrustEstimator> MakePracticeTrustNetEstimator(TrustNet net, const PlattScaling& platt);
// gamma1.gamma() should be 1 and gamma100.gamma() 100 (not enforced: any two risk appetites).
std::unique_ptr<TrustEstimator> MakeWeightedTrustNetEnsemble(TrustNet gamma1, TrustNet gamma100);
std::unique_ptr<TrustEstimator> MakeMcDropoutEstimator(AffordanceModel model, const SpreadOptions& options = {});
// members: the acting network first (its map is not recomputed), then the others.
std::unique_ptr<TrustEstimator> MakeEnsembleEstimator(std::vector<AffordanceModel> members,
                                                      const SpreadOptions& options = {});

// A deep ensemble: `members` models trained on the same demonstrations with the seeds
// options.seed (member 0: the same model AffordanceModel::Train(demos, options) gives, so the
// acting network can be member 0) and io::StreamSeed(options.seed, "trust.ensemble.<k>").
std::vector<AffordanceModel> TrainEnsemble(const std::vector<TrainingExample>& demos, const TrainOptions& options,
                                           int members, std::vector<TrainReport>* reports = nullptr);
std::uint64_t EnsembleMemberSeed(std::uint64_t seed, int member);

}  // namespace irl::agent::learning
