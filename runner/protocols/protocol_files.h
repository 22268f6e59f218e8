// The files of a protocol run's output directory, written by child cells and read back by the
// scheduler and the shard merge: DIR/cells/<cell>/{part.json, timing.json, error.json,
// pictures.json} and the assembled DIR/{timing.json, report.html, result.json}.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "runner/protocols/protocol.h"

namespace irl::runner {

// The whole file's bytes ("" when it cannot be read), parsed JSON or null.
std::string SlurpFile(const std::filesystem::path& p);
nlohmann::json ParseFileOrNull(const std::filesystem::path& p);

// A cell's decision pictures for report.html (ProtocolCellOutput::pictures); a cell without
// the file has none.
inline constexpr const char* kCellPicturesFile = "pictures.json";

// FNV-1a 64 of the protocol file's bytes: a cell's part belongs to the file that made it.
std::string ProtocolHash(const Protocol& p);

// The cell's part.json if it is a complete output of cell k of this protocol file (same
// bytes) with the same max_evaluations; null otherwise.
nlohmann::json CompleteCellPart(const std::filesystem::path& dir, const Protocol& p, std::size_t k,
                                const ProtocolCellSpec& spec, int max_evaluations);

// The output of cell k read back from dir: its part, timing and pictures, or its error.
ProtocolCellOutput ReadCellOutput(const std::filesystem::path& dir, const Protocol& p, std::size_t k,
                                  const ProtocolCellSpec& spec, int max_evaluations);

// Writes DIR/{timing.json, report.html, result.json (last)} of an assembled protocol.
void WriteAssembledProtocol(const std::filesystem::path& out, const ProtocolOutput& po);

// Removes the assembled files of an earlier run of DIR (before a new one writes them).
void RemoveProtocolRunFiles(const std::filesystem::path& out);

}  // namespace irl::runner
