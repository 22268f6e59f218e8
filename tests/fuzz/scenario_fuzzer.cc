// libFuzzer target: runner::ParseScenario on arbitrary bytes, with the real assets folder
// (object models are read from it). An InputError is the expected outcome for bad input; any
// other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "runner/input/input_error.h"
#include "runner/input/scenario.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/support/build_paths.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const irl::runner::Scenario s = irl::runner::ParseScenario(text, "fuzz.json", irl::test_support::AssetsDir());
    // A scenario that parses must satisfy what the README promises: 1 to kMaxScenarioObjects
    // objects, or none with a heap (in the bin cell) whose 1 to kMaxScenarioObjects parts are the
    // scene.
    const bool heap_scene = s.world.objects.empty() && s.heap;
    if ((s.world.objects.empty() && !heap_scene) || s.world.objects.size() > irl::runner::kMaxScenarioObjects) {
      irl::fuzz::Bug("accepted a scenario with " + std::to_string(s.world.objects.size()) +
                     " objects");
    }
    if (s.heap && (s.heap->models.empty() || s.heap->models.size() > irl::runner::kMaxScenarioObjects ||
                   s.world.cell != irl::sim::CellKind::kBin)) {
      irl::fuzz::Bug("accepted a heap with " + std::to_string(s.heap->models.size()) +
                     " parts or outside the bin cell");
    }
    if (!(s.max_sim_time_s > 0.0 && s.max_sim_time_s <= 600.0)) {
      irl::fuzz::Bug("accepted max_sim_time_s out of range");
    }
    if (!(s.task.instruct_at_s >= 0.0 && s.task.instruct_at_s < s.max_sim_time_s)) {
      irl::fuzz::Bug("accepted instruct_at_s out of range");
    }
  } catch (const irl::runner::InputError& e) {
    irl::fuzz::CheckMessage(e.what());
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
  return 0;
}
