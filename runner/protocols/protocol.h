// Protocol files and their runner: the thesis's grasping experiments (section 4.3.3, tables
// 4.2-4.6) as a grid of cells, each a model trained from fingertip demonstrations and evaluated
// by executing its grasps (see README "Protocols").
//
// A cell = one object entry x one number of demonstrations x one variant. For each cell the
// runner builds the world, teleports the arm to the agent's observation pose and, for each of
// the first `demos` demonstration poses, places the object, has the virtual person hold the
// fingertip markers on the authorised part(s) (then, unless the variant drops them, on the
// prohibited part(s)), renders the wrist frame and lets the AGENT detect the markers
// (perception::DetectFingertips) and build the shape (marker-free frame) and the label map;
// it trains the model (seed from the protocol seed and the cell's key), then for each
// evaluation pose places the (evaluation) object, renders, lets the agent predict the grasp
// and executes it with RunGraspTrial; ground truth judges it. Clutter groups (table 4.6) put
// several objects on the table and clear them one by one.
//
// Frames: K = workspace frame (sim/world_spec.h), B = robot base, W = MuJoCo world. Metres,
// degrees in files, radians in code.
#pragma once

#include <functional>

#include <nlohmann/json.hpp>

#include "runner/input/protocol_file.h"

namespace irl::runner {

struct ProtocolRunOptions {
  std::string assets_dir;
  // Progress lines (one per cell), e.g. to stderr; may be empty.
  std::function<void(const std::string&)> progress;
  // Run only the first max_evaluations evaluation poses of each cell (0 = all): for tests.
  int max_evaluations = 0;
};

struct ProtocolOutput {
  nlohmann::json result;  // result.json ("kind": "protocol"); deterministic
  nlohmann::json timing;  // timing.json (wall times)
  // report.html's decision pictures: one array per cell (ProtocolCellOutput::pictures), never
  // in result.json.
  nlohmann::json pictures = nlohmann::json::array();
  bool thresholds_met = true;
};

// Runs the whole protocol in this process: every cell (RunProtocolCell) in order, then
// AssembleProtocol. Deterministic: the same protocol and build give the same result, byte for
// byte the one of `irlbench protocol --jobs N` or of merged shards. Throws std::runtime_error on
// a simulator or training failure.
ProtocolOutput RunProtocol(const Protocol& protocol, const ProtocolRunOptions& options);

// One cell of a protocol, in the order of metrics.cells: a trust protocol's objects x variants x
// demos; a bin-picking protocol's rewards x seeds; otherwise the objects x variants x demos,
// then the clutter groups.
struct ProtocolCellSpec {
  enum class Kind { kTable, kTrust, kClutter, kBin };
  Kind kind = Kind::kTable;
  const ProtocolObject* object = nullptr;    // kTable, kTrust
  const ProtocolVariant* variant = nullptr;  // kTable, kTrust
  int demos = 0;
  const ClutterGroup* clutter = nullptr;     // kClutter
  std::string bin_reward;                    // kBin: "dispersion" | "image_change"
  int bin_seed = 0;                          // kBin: the training seed's index
  nlohmann::json labels;                     // its metrics.cells entry's "labels"
  std::optional<ThesisFigure> thesis;        // the figure its table row shows
};
std::vector<ProtocolCellSpec> ProtocolCells(const Protocol& protocol);

// What one cell gives the protocol. `part` is deterministic (its metrics.cells entry, its table
// row, its notes, its totals, a trust cell's decisions); `timing` holds its wall times. `error`
// is null, or {"type", "reason"} for a cell that did not complete (its process crashed or timed
// out): then part and timing are ignored and the cell is reported as errored.
struct ProtocolCellOutput {
  nlohmann::json part;
  nlohmann::json timing;
  nlohmann::json error;
  // The pictures of one success and of the first failure for report.html
  // (runner/protocols/cell_pictures.h); deterministic but not part of result.json.
  nlohmann::json pictures = nlohmann::json::array();
};

// Runs cell k (an index into ProtocolCells) alone, whatever ran before it in this process.
ProtocolCellOutput RunProtocolCell(const Protocol& protocol, const ProtocolRunOptions& options, std::size_t k);

// result.json and timing.json from the outputs of every cell, in protocol order (cells.size()
// == ProtocolCells(protocol).size()). wall_s: the run's wall time for timing.json. An errored
// cell fails the protocol (outcome "failed").
ProtocolOutput AssembleProtocol(const Protocol& protocol, const ProtocolRunOptions& options,
                                const std::vector<ProtocolCellOutput>& cells, double wall_s);

}  // namespace irl::runner
