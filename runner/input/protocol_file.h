// A protocol file, read and validated (runner/input/protocol_reader.cc; docs/scenarios.md
// "Protocols"): the objects, variants, demonstrations, clutter groups, training, trust section
// and thresholds of a grasping experiment (runner/protocols/protocol.h runs it).
//
// Frames: K = workspace frame (sim/world_spec.h), B = robot base, W = MuJoCo world. Metres,
// degrees in files, radians in code.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/learning/grasp_rule.h"
#include "agent/learning/trust_method.h"
#include "runner/input/scenario.h"
#include "sim/sensor_noise.h"

namespace irl::runner {

// The depth sensor model of a trust subset (sim/sensor_noise.h).
using sim::DepthNoise;

inline constexpr int kProtocolSchemaVersion = 1;

struct ProtocolPose {
  double x = 0.0, y = 0.0;  // K, m, each within +-kWorkspaceHalfSize
  double yaw_deg = 0.0;
};

// The person's preference on one model: the areas shown (and judged).
struct ProtocolArea {
  std::string model;                    // an object model of assets/objects
  std::vector<std::string> authorised;  // parts shown as authorised (at least one)
  std::vector<std::string> prohibited;  // parts shown as prohibited (may be empty)
};

// A number the thesis reports for a cell, printed beside ours.
struct ThesisFigure {
  int demos = 0;
  std::string variant;   // a variant name of the protocol
  double rate = 0.0;     // in [0, 1]
  std::string text;      // as printed in the thesis, e.g. "81% (29/36)"
};

struct ProtocolObject {
  std::string area;                      // the label of the cell ("handle", "foot", ...)
  ProtocolArea train;                    // the referenced object the demonstrations are on
  std::optional<ProtocolArea> evaluate;  // evaluate on another (similar, unreferenced) model
  std::vector<ThesisFigure> thesis;
};

struct ProtocolVariant {
  std::string name;
  bool prohibited_areas = true;  // false: no prohibited gesture (-1 replaced by 0, table 4.3)
  bool weighted_loss = true;     // false: unweighted L2 (table 4.4)
};

// Table 4.6: several similar objects on the table, cleared one by one.
struct ClutterGroup {
  std::string name;                  // "bulbs"
  ProtocolArea train;                // the referenced object of the model (3 demonstrations)
  std::vector<ProtocolArea> members; // the objects of a layout, in order (with their preferences)
  int attempts = 20;                 // grasp attempts of the group
  bool touching = false;             // objects side by side in contact (else >= min_gap_m apart)
  double min_gap_m = 0.02;
  std::optional<ThesisFigure> thesis;  // demos/variant unused
};

// How a demonstration's gestures become training labels: the part each gesture shows, grown
// over the shape (agent/learning/part_region.h, MakePartLabelMap), or the thesis's band of
// 12 mm around the thumb-index segment (MakeLabelMap). Protocol key "training.labels":
// "part_region" (default) or "band".
enum class TrainingLabels { kPartRegion, kBand };

// The affordance trainings of the cells (learning::TrainOptions; "training" in the file).
struct ProtocolTraining {
  int tuples_per_demonstration = 800;  // fresh augmented tuples per demonstration and epoch
  int epochs = 2;
  std::optional<double> learning_rate;  // Adam; none: TrainOptions' default
  bool use_pretrained = true;
  TrainingLabels labels = TrainingLabels::kPartRegion;
  // Training seeds per grasping-table or clutter cell: each trains its own network on the same
  // demonstrations and is evaluated on every pose; the seeds do not depend on the number of
  // demonstrations, so 1 -> 2 -> 3 compares like with like. None: one seed per cell, derived
  // from the number of demonstrations (the files written before seeds existed).
  std::optional<int> seeds;
};


// One evaluation subset of the trust protocol (every decision is in exactly one subset).
struct TrustSubset {
  enum class Kind {
    kPose,        // the trained (referenced) object at the subset's poses
    kSimilar,     // each object's "evaluate" model (unreferenced, similar); objects without one skip it
    kOcclusion,   // the trained object with another library object touching its footprint in view
    kDepthNoise,  // the trained object seen through the DepthNoise sensor model
  };
  std::string name;                    // unique, e.g. "pose", "similar", "occlusion", "depth_noise"
  Kind kind = Kind::kPose;
  std::vector<ProtocolPose> poses;     // default: the protocol's evaluation poses
  std::vector<std::string> occluders;  // occlusion: library models, used round-robin over the poses
  double gap_m = 0.0005;               // occlusion: footprint capsule gap to the object, m
  DepthNoise depth_noise;              // depth_noise
};

// A figure of thesis table A.2 for one method, printed beside ours (fractions in [0, 1]).
struct TrustThesisFigure {
  agent::learning::TrustMethod method = agent::learning::TrustMethod::kMapValue;
  std::string label;    // "TrustNet, Cornell"
  std::optional<double> auroc, gs_at_15_fpr, fpr_at_100_tpr, fpr_at_95_tpr;
};

// The "trust" section: per cell, besides the acting network, the deep-ensemble
// members, a calibration set from the agent's own demonstrations only and TrustNets gamma = 1 and
// gamma = 100; every method scores every evaluation decision of the acting network.
struct ProtocolTrust {
  // Default: every method but trustnet_practice (which needs the practice grasps below).
  std::vector<agent::learning::TrustMethod> methods;
  int calibration_views = 300;       // n held-out augmented views (CalibrationSet)
  int trustnet_epochs = 40;
  int mc_passes = 20;                // mc_dropout: T
  int ensemble_members = 5;          // ensemble: T (the acting network is member 0)
  double tau_thresh = 0.5;           // the operating point: ask iff tau >= tau_thresh
  double beta = 0.15;                // FPR budget of TPR@beta-FPR / GS-beta
  int bins = 10;                     // calibration bins (ECE, reliability)
  std::vector<TrustSubset> subsets;  // default: one "pose" subset
  std::vector<TrustThesisFigure> thesis;
  // trustnet_practice (runner/protocols/trust_practice.h): before the evaluation each cell executes
  // practice_grasps grasps of its own on a clean table, labels them by what it senses, and Platt-
  // scales the gamma = 1 TrustNet's logit to them with this prior weight (platt_scaling.h).
  int practice_grasps = 8;
  double practice_prior = 1.0;
};

// The bin-picking protocol (thesis 4.2; runner/protocols/bin_picking_cell.h): one cell per push
// reward x training seed, each a learner trained for train_moves moves over heaps of `parts`
// parts, then tested greedily on test_heaps fresh heaps (the same for every cell).
struct BinPickingSection {
  std::vector<std::string> rewards{"dispersion", "image_change"};  // "dispersion" | "image_change"
  int seeds = 3;
  int parts = 10;
  std::vector<std::string> part_cycle{"screw", "bolt", "screw", "nut", "screw"};  // library models
  int train_moves = 2000;
  int moves_per_heap = 30;
  int test_heaps = 30;
  int test_moves_per_heap = 30;
  std::optional<int> replay_batch, epsilon_decay_moves;  // BinQOptions' defaults when absent
  std::optional<double> learning_rate;
  // The future term of the learning targets (agent::BinFutureTerm): "always" (every non-terminal
  // move bootstraps) or "changed" (VPG's: only moves that held a part or changed the image).
  std::string future_term = "always";
  bool test_learns = false;  // the test phase learns online from the trained learner (VPG's test)
  // A learner to start every cell from (BinQLearner bytes; the key "model", a path in the assets
  // folder, e.g. "agent/bin_q_small.pt"), instead of fresh weights on the pretrained encoder.
  // Empty: fresh. model_file is the resolved path.
  std::string model, model_file;
};

struct Protocol {
  std::string file;
  std::string source_text;
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::string table;                 // the thesis table this protocol rebuilds, e.g. "4.2"
  std::string citation;              // where the thesis numbers come from
  ProtocolTraining training;
  // How the agent takes its grasp from the learned map (agent/learning/grasp_rule.h), the same rule
  // in every cell: "grasp_rule", "gripper" (default) or "thesis_argmax_pca".
  agent::learning::GraspRule grasp_rule = agent::learning::GraspRule::kGripperAware;
  std::vector<int> demos;            // numbers of demonstrations, e.g. {1, 2, 3}
  std::vector<ProtocolPose> demonstration_poses;  // at least max(demos)
  std::vector<ProtocolPose> evaluation_poses;     // default: 3 x 3 positions x 4 yaws
  std::vector<ProtocolVariant> variants;          // default: one, "default"
  std::vector<ProtocolObject> objects;
  std::vector<ClutterGroup> clutter;
  double settle_s = 0.3;             // simulated time an object settles after being placed
  std::optional<ProtocolTrust> trust;  // the trust-methods protocol (runner/protocols/protocol_trust.h)
  std::optional<BinPickingSection> bin_picking;  // a bin-picking protocol: no objects, demonstrations or poses
  // Thresholds on the overall metrics (exit 1 if not met). With a trust section, a metric may
  // also be a path into metrics.trust: "trust.<method>.<key>" (a scalar key of `irlbench
  // metrics`), "trust.<method>.at_threshold.<key>" or "trust.<method>.auroc_by_subset.<subset>".
  std::vector<Bound> expect;
};

// The default evaluation grid: positions {-d, 0, d}^2 (d = 0.08 m) x yaws {0, 90, 180, 270}.
std::vector<ProtocolPose> DefaultEvaluationPoses();

// Reads and validates a protocol; model and part names are checked against assets_dir/objects.
// Throws InputError naming the file, the key path and what was expected.
Protocol ReadProtocol(const std::string& path, const std::string& assets_dir);
Protocol ParseProtocol(const std::string& text, const std::string& file, const std::string& assets_dir);

}  // namespace irl::runner
