#include "runner/protocols/protocol_files.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "reports/html/protocol_report.h"
#include "runner/output_dir.h"
#include "sim/hash.h"

namespace irl::runner {

namespace fs = std::filesystem;
using nlohmann::json;

std::string SlurpFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

json ParseFileOrNull(const fs::path& p) {
  const json j = json::parse(SlurpFile(p), nullptr, false);
  return j.is_discarded() ? json(nullptr) : j;
}

std::string ProtocolHash(const Protocol& p) {
  return sim::HashHex(sim::Fnv1a64(p.source_text.data(), p.source_text.size()));
}

json CompleteCellPart(const fs::path& dir, const Protocol& p, std::size_t k, const ProtocolCellSpec& spec,
                      int max_evaluations) {
  const json j = ParseFileOrNull(dir / "part.json");
  if (!j.is_object() || j.value("kind", "") != "protocol_cell") return nullptr;
  if (j.value("protocol_fnv1a64", "") != ProtocolHash(p)) return nullptr;
  if (!j.contains("cell") || j["cell"] != k || j.value("labels", json()) != spec.labels) return nullptr;
  if (!j.contains("max_evaluations") || j["max_evaluations"] != max_evaluations) return nullptr;
  if (!j.contains("part") || !j["part"].is_object()) return nullptr;
  return j;
}

ProtocolCellOutput ReadCellOutput(const fs::path& dir, const Protocol& p, std::size_t k, const ProtocolCellSpec& spec,
                                  int max_evaluations) {
  ProtocolCellOutput o;
  const json part = CompleteCellPart(dir, p, k, spec, max_evaluations);
  if (!part.is_null()) {
    o.part = part["part"];
    o.timing = ParseFileOrNull(dir / "timing.json");
    if (!o.timing.is_object()) o.timing = {{"training_s", 0.0}, {"wall_s", 0.0}};
    const json pictures = ParseFileOrNull(dir / kCellPicturesFile);
    if (pictures.is_array()) o.pictures = pictures;
    return o;
  }
  const json err = ParseFileOrNull(dir / "error.json");
  if (err.is_object() && err.contains("type") && err.contains("reason")) {
    o.error = {{"type", err["type"]}, {"reason", err["reason"]}};
  } else {
    o.error = {{"type", "missing"}, {"reason", "no complete output of this cell"}};
  }
  return o;
}

void WriteAssembledProtocol(const fs::path& out, const ProtocolOutput& po) {
  WriteFileAtomic((out / "timing.json").string(), po.timing.dump(2) + "\n");
  WriteFileAtomic((out / "report.html").string(), reports::html::ProtocolReportHtml(po.result, po.timing, po.pictures));
  WriteFileAtomic((out / "result.json").string(), po.result.dump(2) + "\n");
}

void RemoveProtocolRunFiles(const fs::path& out) {
  std::error_code ec;
  for (const char* f : {"result.json", "timing.json", "shard.json", "report.html"}) fs::remove(out / f, ec);
}

}  // namespace irl::runner
