// libFuzzer target: sim::ParseRecording on arbitrary bytes. A SimError is the expected
// outcome for bad input; any other exception, a crash or a sanitizer report is a bug. A parsed
// recording's fields are checked for consistency; its world is never compiled.
//
// Each input is parsed twice: as given (exercises the magic, version and checksum checks),
// and with its last 8 bytes replaced by the correct checksum, so that mutations reach the
// header and tick parser instead of all stopping at the checksum.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>

#include "sim/hash.h"
#include "sim/recording.h"
#include "sim/sim_error.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

void ParseOne(const std::string& bytes) {
  try {
    const irl::sim::Recording rec = irl::sim::ParseRecording(bytes, "fuzz.rec");
    std::size_t total = rec.world_xml.size() + rec.scenario_text.size() + rec.meta.size();
    if (rec.nq <= 0 || rec.nmocap < 0) irl::fuzz::Bug("accepted implausible sizes");
    for (const irl::sim::TickRecord& t : rec.ticks) {
      if (t.qpos.size() != static_cast<std::size_t>(rec.nq) ||
          t.mocap_pos.size() != 3 * static_cast<std::size_t>(rec.nmocap) ||
          t.mocap_quat.size() != 4 * static_cast<std::size_t>(rec.nmocap)) {
        irl::fuzz::Bug("tick sizes do not match the header");
      }
      total += t.timeline.size() + t.qpos.size();
    }
    if (total > bytes.size()) irl::fuzz::Bug("parsed more data than the file holds");
  } catch (const irl::sim::SimError& e) {
    irl::fuzz::CheckMessage(e.what());
  } catch (const std::exception& e) {
    irl::fuzz::Bug(std::string("unexpected exception: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  ParseOne(bytes);
  if (bytes.size() >= 8) {
    const std::uint64_t h = irl::sim::Fnv1a64(bytes.data(), bytes.size() - 8);
    std::memcpy(&bytes[bytes.size() - 8], &h, 8);
    ParseOne(bytes);
  }
  return 0;
}
