// PretrainEncoder of affordance_learner.h: the whole affordance network (affordance_network.h)
// trained on procedurally generated shapes (synthetic_shapes.h, never the object library), of
// which only the encoder's weights are kept (what assets/learning/encoder.pt holds).
#include <torch/torch.h>

#include <string>
#include <vector>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/affordance_network.h"
#include "agent/learning/minibatch_training.h"
#include "agent/learning/synthetic_shapes.h"
#include "sim/io/seed.h"

namespace irl::agent::learning {
namespace {

using affordance_net::ArchiveBytes;
using affordance_net::Configure;
using affordance_net::DataLoss;
using affordance_net::Dataset;
using affordance_net::Dropout;
using affordance_net::Encode;
using affordance_net::Head;
using affordance_net::InitParams;
using affordance_net::MakeDataset;
using affordance_net::MakeGenerator;
using affordance_net::Params;

}  // namespace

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
  std::vector<torch::Tensor> trainable = TrainableLayers(p.w, p.b);
  torch::optim::Adam optimiser(trainable, torch::optim::AdamOptions(o.learning_rate));
  const MinibatchLosses losses =
      TrainMinibatches(data.x.size(0), o.batch_size, o.epochs, rng, optimiser, [&](const torch::Tensor& idx) {
        const torch::Tensor x = data.x.index_select(0, idx);
        const torch::Tensor pred = Head(p, Dropout(Encode(p, x), 0.4, gen), x);
        const torch::Tensor loss_data =
            DataLoss(pred, data.y.index_select(0, idx), data.inv_count.index_select(0, idx), true);
        const torch::Tensor reg = SumOfSquares(trainable);
        return BatchLoss{loss_data + 5e-5 * reg, loss_data};
      });
  if (report) *report = {losses.first_epoch_loss, losses.last_epoch_loss};
  return ArchiveBytes(p, /*encoder_only=*/true);
}

}  // namespace irl::agent::learning
