// Trains a small affordance model and prints the FNV-1a hash of its weights and what the
// process is pinned to; tests/agent/learning/cpu_kernels_test.cc runs it with different
// environments to show which settings change the trained network.
#include <cstdint>
#include <cstdio>
#include <string>

#include "agent/learning/affordance_learner.h"
#include "agent/learning/cpu_kernels.h"
#include "agent/learning/synthetic_shapes.h"
#include "tests/support/build_paths.h"

int main() {
  using namespace irl::agent::learning;
  TrainOptions o;
  o.encoder_file = std::string(irl::test_support::AssetsDir()) + "/learning/encoder.pt";
  o.use_pretrained = false;  // the whole network trains: every kernel kind is exercised
  o.tuples_per_demonstration = 64;
  o.epochs = 1;
  o.seed = 11;
  PlacedShape h = HammerShape(36, 6, 20, 7, 1, true);
  h.position = Eigen::Vector2d(31.5, 31.5);
  const AffordanceModel m = AffordanceModel::Train({Rasterize(h, 64)}, o);
  const std::vector<float> w = m.Weights();
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  const auto* bytes = reinterpret_cast<const unsigned char*>(w.data());
  for (std::size_t i = 0; i < w.size() * sizeof(float); ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ULL;
  const CpuKernelInfo k = DescribeCpuKernels();
  std::printf("weights %016llx aten %s dnnl %s pinned %d\n", static_cast<unsigned long long>(hash),
              k.aten_capability.c_str(), k.dnnl_max_isa.c_str(), k.pinned ? 1 : 0);
  return 0;
}
