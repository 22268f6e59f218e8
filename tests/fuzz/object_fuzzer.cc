// libFuzzer target: runner::ParseObjectModel on arbitrary bytes. The expected model name is
// taken from the input's own "model" key when there is one (so that mutations of the library
// files get past the name check), else "fuzz". InputError is fine; anything else is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "runner/input/input_error.h"
#include "runner/input/object_library.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string expected = "fuzz";
  {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("model") && j["model"].is_string()) {
      expected = j["model"].get<std::string>();
    }
  }
  try {
    const irl::sim::ObjectModel m = irl::runner::ParseObjectModel(text, "fuzz.json", expected);
    if (m.parts.empty() || m.parts.size() > irl::runner::kMaxPartsPerObject) {
      irl::fuzz::Bug("accepted an object with " + std::to_string(m.parts.size()) + " parts");
    }
    const double r = irl::runner::FootprintRadius(m);
    if (!std::isfinite(r) || r < 0.0) irl::fuzz::Bug("footprint radius not finite");
    (void)irl::runner::PartNames(m);
  } catch (const irl::runner::InputError& e) {
    irl::fuzz::CheckMessage(e.what());
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
  return 0;
}
