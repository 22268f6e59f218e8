// Grasp-location affordance learned from fingertip demonstrations (thesis 4.3).
//
//   depth frame --ShapeFromDepth--> I in {0,1}^(n x n)   (table 0, object 1; a crop around the object)
//   fingertip gestures --MakeLabelMap--> L in {-1,0,1}^(n x n)   (authorised 1, prohibited -1)
//   (I, L) pairs --Augment (translation, rotation, random erasing), fresh every epoch-->
//   tuples_per_demonstration tuples per demonstration and epoch
//   --AffordanceModel::Train (light CNN, tanh output, weighted L2 of eq. 4.7-4.8)-->
//   G = Predict(I) in [-1,1]^(n x n) --GraspFromMap (argmax, PCA angle)--> pixel + angle
//   --ToBaseGrasp (intrinsics, X_BC, depth)--> io::Grasp g = (x, y, z, theta) in B.
//
// This header is torch-free (pimpl): the network lives in affordance_network.h. Images are
// row-major, row 0 at the top, (u, v) = (column, row) in full-image pixels with pixel centres
// at integer coordinates (the io::Intrinsics convention). Metres, radians; B = robot base,
// C = camera optical frame (OpenCV), X_BC = camera pose in B.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/io/types.h"

namespace irl::agent::learning {

// ---------------------------------------------------------------------------------------------
// Shape I.

// A square binary crop. Crop pixel (col, row) covers the full-image pixels
// [origin_u + col*stride, origin_u + (col+1)*stride) x [origin_v + row*stride, ...), so its centre
// is at full-image (origin_u + col*stride + (stride-1)/2, origin_v + row*stride + (stride-1)/2).
struct ShapeImage {
  int size = 0;                     // n = m, pixels per side
  std::vector<std::uint8_t> pixels; // size*size, 0 = table, 1 = object
  int origin_u = 0, origin_v = 0;   // full-image pixel of the crop's top-left corner
  int stride = 1;                   // full-image pixels per crop pixel (per side)
  double metres_per_px = 0.0025;    // crop-pixel pitch on the table plane, m (for radii)

  std::uint8_t at(int col, int row) const { return pixels[static_cast<std::size_t>(row) * size + col]; }
  int ObjectPixels() const;
  // Crop pixel (col, row) (continuous) <-> full-image (u, v).
  Eigen::Vector2d CropToImage(double col, double row) const;
  Eigen::Vector2d ImageToCrop(double u, double v) const;
};

struct ShapeOptions {
  double table_z_B = 0.0;         // table-top height in B, m
  double table_margin_m = 0.004;  // a point this close to the table plane is table
  int size = 64;                  // network input, crop pixels per side
  int stride = 3;                 // full-image pixels per crop pixel: window = size*stride px
  bool keep_largest_component = true;  // drop other objects' pieces inside the window
};

// Binary shape from a wrist depth frame seen from camera pose X_BC. Every pixel is
// back-projected to B; it is object when its height above the table plane exceeds the margin
// (depth 0 = no return = table). The crop is centred on `centre_px` (e.g. a proto-object's
// centroid) or, when absent, on the centroid of all object pixels. Each crop pixel is object
// when at least half of its stride x stride full-image pixels are. Throws std::invalid_argument
// on an invalid frame or options; an empty scene gives an all-zero shape.
ShapeImage ShapeFromDepth(const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                          const ShapeOptions& options,
                          const std::optional<Eigen::Vector2d>& centre_px = std::nullopt);

// The 8-connected components of the nonzero pixels of an n x n row-major mask: a component id per
// pixel (0, 1, ... in row-major order of their first pixel; -1 off the mask), and, if sizes is
// given, the pixel count of each. Throws std::invalid_argument when pixels is not n x n.
std::vector<int> ComponentIds(const std::vector<std::uint8_t>& pixels, int n, std::vector<int>* sizes = nullptr);

// The pixels (row-major indices) outside the largest 8-connected component of the nonzero pixels
// of an n x n row-major mask (the first in row-major order wins a tie), zero pixels included;
// empty when the mask has fewer than two components. ShapeFromDepth's keep_largest_component
// clears them. Throws std::invalid_argument when pixels is not n x n.
std::vector<int> OutsideLargestComponent(const std::vector<std::uint8_t>& pixels, int n);

// ---------------------------------------------------------------------------------------------
// Demonstrations and the label map L.

// One grasp gesture: the thumb and index fingertip markers held on an area of the object.
struct FingertipGesture {
  Eigen::Vector2d thumb_px{0, 0};  // full-image pixels (u, v)
  Eigen::Vector2d index_px{0, 0};
  bool authorised = true;          // false = prohibited area
};

// The same gesture from 3D fingertip positions in B (e.g. from the marker detector).
FingertipGesture GestureFromBase(const Eigen::Vector3d& thumb_B, const Eigen::Vector3d& index_B,
                                 bool authorised, const io::Intrinsics& intrinsics,
                                 const Eigen::Isometry3d& X_BC);

struct LabelMap {
  int size = 0;
  std::vector<std::int8_t> labels;  // size*size, in {-1, 0, 1}
  std::int8_t at(int col, int row) const { return labels[static_cast<std::size_t>(row) * size + col]; }
  int Count(int label) const;
};

struct LabelOptions {
  double radius_m = 0.012;  // half-width of the labelled band around the thumb-index segment
};

// Rule: an OBJECT pixel (I = 1) whose centre lies within radius_m of the segment thumb-index
// (in the crop, radius converted with shape.metres_per_px) gets 1 for an authorised gesture and
// -1 for a prohibited one; all other pixels 0. Where an authorised and a prohibited band
// overlap, prohibited wins (safety first). Table pixels are always 0.
LabelMap MakeLabelMap(const ShapeImage& shape, const std::vector<FingertipGesture>& gestures,
                      const LabelOptions& options = {});

// One demonstration = one pose of the object with the gestures shown on it.
struct TrainingExample {
  ShapeImage shape;
  LabelMap labels;
};

// ---------------------------------------------------------------------------------------------
// Augmentation (applied identically to I and L, nearest-neighbour so values stay exact).

struct AugmentOptions {
  double max_translation_px = 6.0;  // uniform in [-t, t] per axis, crop pixels
  bool rotate = true;               // uniform angle in [0, 2 pi) about the crop centre
  int max_erasures = 3;             // 0..max rectangles set to table (I = 0, L = 0)
  int erase_min_px = 2, erase_max_px = 8;  // rectangle side range, crop pixels
};

// One random augmentation of `example`, drawing from `rng` only.
TrainingExample Augment(const TrainingExample& example, const AugmentOptions& options,
                        std::mt19937_64& rng);
// Same, with explicit parameters (used by Augment; exposed for tests).
TrainingExample Transform(const TrainingExample& example, double angle_rad, double dx_px, double dy_px);
// One epoch's training tuples: per_demonstration augmentations of each of the examples, round-robin
// (tuple k augments examples[k % examples.size()]), drawn in that order from `rng` only. Throws
// std::invalid_argument when examples is empty or per_demonstration is not positive.
std::vector<TrainingExample> AugmentEpoch(const std::vector<TrainingExample>& examples, int per_demonstration,
                                          const AugmentOptions& options, std::mt19937_64& rng);

// ---------------------------------------------------------------------------------------------
// Loss (eq. 4.7-4.8), on plain arrays; the training uses the same formula on tensors.

// Weighted L2: (1/(n m)) sum_i w_i (pred_i - label_i)^2, w_i = |pred_i| + lambda1 / N_{label_i},
// N_l = number of pixels of L with label l. weighted = false: w_i = 1 (table 4.4's variant).
double WeightedL2(const std::vector<float>& pred, const std::vector<std::int8_t>& labels,
                  double lambda1, bool weighted = true);

// ---------------------------------------------------------------------------------------------
// The network.

struct GraspMap {
  int size = 0;
  std::vector<float> values;  // size*size, in [-1, 1]
  float at(int col, int row) const { return values[static_cast<std::size_t>(row) * size + col]; }
};

struct UncertainGraspMap {
  GraspMap mean;
  std::vector<float> stddev;  // per pixel, over the T stochastic passes
};

class AffordanceModel;

// Online augmentation (thesis 4.3: the tuples are generated during the training): every epoch
// draws a fresh AugmentEpoch of tuples_per_demonstration tuples per example and makes one pass
// over it, so the data and the steps grow with the demonstrations (3 examples: 3x the tuples of
// one). Everything is drawn from the seed's streams: the same examples, options and seed give
// the same tuples and weights.
struct TrainOptions {
  int tuples_per_demonstration = 800;  // augmented (I, L) tuples per example and epoch
  int epochs = 2;                      // epochs, each on its own fresh tuples
  int batch_size = 32;
  double learning_rate = 3e-3;  // Adam (faster than the thesis's SGD 1e-4 + momentum 0.9 on CPU)
  double lambda1 = 20.0;
  double lambda2 = 5e-5;  // L2 regularisation of the trainable weights and biases
  bool weighted = true;   // false: unweighted L2 (table 4.4)
  bool use_pretrained = true;      // start the encoder from encoder_file
  bool finetune_encoder = false;   // false: the (pretrained) encoder stays frozen
  std::string encoder_file;        // assets/learning/encoder.pt; required when use_pretrained
  double dropout = 0.4;
  std::uint64_t seed = 1;
  AugmentOptions augment;
  int threads = 1;  // intra-op threads (DESIGN.md §3: one)
  // Continue from these weights (thesis 7.3.1: "training on few epochs from the current
  // weights") instead of the initialisation + pretrained encoder; non-owning, may be null. Its
  // input size and dropout rate are kept; the encoder stays frozen unless finetune_encoder.
  const AffordanceModel* init_from = nullptr;
};

struct TrainReport {
  double first_epoch_loss = 0.0, last_epoch_loss = 0.0;  // mean data loss per epoch
  int steps = 0;
  int tuples = 0;  // augmented tuples over all epochs
  // FNV-1a 64 of each epoch's tuples (the bytes of I then L of every tuple, in order): one per epoch.
  std::vector<std::uint64_t> epoch_tuple_hashes;
  int trainable_parameters = 0, total_parameters = 0;
};

class AffordanceModel {
 public:
  AffordanceModel();  // untrained (Valid() false)
  ~AffordanceModel();
  AffordanceModel(const AffordanceModel&);  // shares the immutable trained weights
  AffordanceModel& operator=(const AffordanceModel&);
  AffordanceModel(AffordanceModel&&) noexcept;
  AffordanceModel& operator=(AffordanceModel&&) noexcept;

  // Trains one (human, object) model. Deterministic: the same examples, options and seed give
  // bit-identical weights. Throws std::invalid_argument on empty/mismatched examples and
  // std::runtime_error when the encoder file cannot be read.
  static AffordanceModel Train(const std::vector<TrainingExample>& examples, const TrainOptions& options,
                               TrainReport* report = nullptr);

  bool Valid() const { return impl_ != nullptr; }
  int input_size() const;
  // G in [-1, 1] (dropout off). Throws std::invalid_argument if the shape size differs.
  GraspMap Predict(const ShapeImage& shape) const;
  // MC dropout: T passes with dropout on, seeded; mean and per-pixel standard deviation.
  UncertainGraspMap PredictMcDropout(const ShapeImage& shape, int passes, std::uint64_t seed) const;
  // The T individual maps of the same passes (same seed -> the same dropout masks as
  // PredictMcDropout), for uncertainty measures that need more than mean and std (trust_uncertainty.h).
  std::vector<GraspMap> PredictMcDropoutPasses(const ShapeImage& shape, int passes, std::uint64_t seed) const;

  // Bytes for the agent's perceptual memory. Load throws std::runtime_error on bad bytes.
  std::string Save() const;
  static AffordanceModel Load(const std::string& bytes);

  // All weights, flattened in a fixed order (for tests and hashes).
  std::vector<float> Weights() const;

  struct Impl;

 private:
  explicit AffordanceModel(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------------
// Encoder pretraining on procedurally generated shapes (see synthetic_shapes.h): returns the
// encoder's bytes (a torch archive, what assets/learning/encoder.pt holds). Deterministic.
struct PretrainOptions {
  int shapes = 8000;  // synthetic (I, L) tuples (light random erasing, no rotation: the shapes have random yaw)
  int epochs = 4;
  int batch_size = 32;
  double learning_rate = 3e-3;
  std::uint64_t seed = 20240401;
  int threads = 1;
};
struct PretrainReport {
  double first_epoch_loss = 0.0, last_epoch_loss = 0.0;
};
std::string PretrainEncoder(const PretrainOptions& options, PretrainReport* report = nullptr);

// ---------------------------------------------------------------------------------------------
// Grasp from the map.

struct GraspPixel {
  bool valid = false;            // false when the shape has no object pixel
  int col = 0, row = 0;          // argmax of G over object pixels (crop)
  Eigen::Vector2d image_px{0, 0};  // the same point in full-image pixels (u, v)
  float value = 0.0f;            // G at the argmax
  double axis_angle_rad = 0.0;   // local principal axis in the image, atan2(dv, du), (-pi/2, pi/2]
  double closing_angle_rad = 0.0;  // jaw-closing direction = axis + pi/2, in (-pi/2, pi/2]
};

struct GraspFromMapOptions {
  int pca_radius_px = 6;  // crop pixels: the PCA window is the disc of this radius
};

// TCP = argmax of G over the OBJECT pixels (row-major first on ties). The thesis sets table pixels
// to 0 and takes the argmax over the whole map; restricting it to object pixels is the same except
// when every object pixel is negative, where the thesis's rule would pick a table pixel. The angle
// comes from a PCA of the object pixels in a disc around the TCP: the jaws close across the local
// (major) axis. `value` tells how good the best pixel is (< 0: only prohibited/neutral left).
GraspPixel GraspFromMap(const ShapeImage& shape, const GraspMap& map, const GraspFromMapOptions& options = {});

struct GraspHeightOptions {
  double table_z_B = 0.0;
  double min_above_table_m = 0.013;  // the executor's floor (fingers reach 10 mm below the TCP)
  int window_px = 5;                 // full-image half-window for the local object-top height
  double table_margin_m = 0.004;
  // The depth sensor has speckle (isolated wrong returns) and per-pixel noise: each window pixel's
  // height is the median of its 3 x 3 neighbourhood (table and no return = 0), and a pixel whose
  // own height is more than outlier_m from that median never anchors (x, y). false: raw heights.
  bool robust = true;
  double outlier_m = 0.01;
};

// g in B: (x, y) of the object-top point at the grasp pixel, z = table + max(h/2, min) where h is
// the local object height (the highest point within the window), theta = the jaw-closing
// direction mapped through X_BC onto B's x-y plane, normalised to (-pi/2, pi/2]. With
// options.robust, h is the highest 3 x 3 median height in the window and the (x, y) anchor the
// nearest object pixel that agrees with its median (see GraspHeightOptions); on a clean frame
// that is the raw result within curvature (sub-millimetre), while one wrong return cannot raise
// h. When no pixel of the window passes (an object thinner than two pixels), the raw rule applies.
io::Grasp ToBaseGrasp(const GraspPixel& pixel, const io::RgbdFrame& frame, const Eigen::Isometry3d& X_BC,
                      const GraspHeightOptions& options);

}  // namespace irl::agent::learning
