// libFuzzer target: runner::ParseProtocol (protocol files, runner/protocols/protocol.h) on arbitrary bytes,
// with the real assets folder (object models and parts are checked against it). An InputError
// is the expected outcome for bad input; any other exception, a crash or a sanitizer report is
// a bug, and so is an accepted protocol that breaks what the reader promises.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "runner/input/input_error.h"
#include "runner/input/protocol_file.h"
#include "sim/world_spec.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/support/build_paths.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const irl::runner::Protocol p = irl::runner::ParseProtocol(text, "fuzz.json", irl::test_support::AssetsDir());
    if (p.bin_picking) {  // a bin-picking protocol: its cells are push rewards x seeds, no objects
      const irl::runner::BinPickingSection& b = *p.bin_picking;
      if (!p.objects.empty() || !p.clutter.empty()) irl::fuzz::Bug("accepted a bin-picking protocol with objects");
      if (b.rewards.empty() || b.seeds < 1 || b.parts < 1 || b.part_cycle.empty())
        irl::fuzz::Bug("accepted a bin-picking protocol without cells or parts");
      for (const std::string& r : b.rewards)
        if (r != "dispersion" && r != "image_change") irl::fuzz::Bug("accepted an unknown push reward");
      if (b.train_moves < 0 || b.moves_per_heap < 1 || b.test_heaps < 0 || b.test_moves_per_heap < 1)
        irl::fuzz::Bug("accepted a bin-picking move count out of range");
      return 0;
    }
    if (p.objects.empty() && p.clutter.empty()) irl::fuzz::Bug("accepted a protocol without cells");
    if (p.demos.empty() || p.variants.empty() || p.evaluation_poses.empty()) {
      irl::fuzz::Bug("accepted a protocol with no demos, variants or evaluation poses");
    }
    const int max_demos = *std::max_element(p.demos.begin(), p.demos.end());
    if (static_cast<int>(p.demonstration_poses.size()) < max_demos) {
      irl::fuzz::Bug("accepted fewer demonstration poses than demonstrations");
    }
    for (const auto* poses : {&p.demonstration_poses, &p.evaluation_poses}) {
      for (const irl::runner::ProtocolPose& q : *poses) {
        if (!(std::abs(q.x) <= irl::sim::kWorkspaceHalfSize && std::abs(q.y) <= irl::sim::kWorkspaceHalfSize)) {
          irl::fuzz::Bug("accepted a pose outside the workspace");
        }
      }
    }
    for (const irl::runner::ProtocolObject& o : p.objects) {
      if (o.train.authorised.empty()) irl::fuzz::Bug("accepted an object without an authorised part");
      for (const irl::runner::ThesisFigure& f : o.thesis) {
        if (!(f.rate >= 0.0 && f.rate <= 1.0)) irl::fuzz::Bug("accepted a thesis rate outside [0, 1]");
      }
    }
    if (!(p.training.tuples_per_demonstration >= 1 && p.training.epochs >= 1)) irl::fuzz::Bug("accepted empty training");
  } catch (const irl::runner::InputError& e) {
    irl::fuzz::CheckMessage(e.what());
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
  return 0;
}
