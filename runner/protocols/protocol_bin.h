// The bin-picking protocol (thesis 4.2) inside `irlbench protocol` (protocol.h): its cells (push
// reward x training seed), each run by RunBinPickingCell (bin_picking_cell.h), and its sections
// of result.json: per reward, the test metrics over seeds (mean, min, max) beside the thesis's
// and the reference's figures, the flat metrics "bin.<reward>.<metric>" that "expect" bounds may
// name, and the learning curves.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "runner/protocols/protocol.h"

namespace irl::runner {

std::vector<ProtocolCellSpec> BinProtocolCells(const Protocol& protocol);

// Cell k of a bin-picking protocol; max_evaluations > 0 caps the test heaps.
ProtocolCellOutput RunBinProtocolCell(const Protocol& protocol, const ProtocolRunOptions& options, std::size_t k,
                                      const ProtocolCellSpec& spec);

// metrics["bin_picking"] and the flat "bin.<reward>.<metric>" keys, from the cells' parts (errored
// cells have no "bin" entry and are left out).
void AddBinMetrics(const Protocol& protocol, const std::vector<nlohmann::json>& parts, nlohmann::json* metrics);

}  // namespace irl::runner
