// irl_train_bin_model: trains the small bin-picking model shipped with the agent
// (assets/agent/bin_q_small.pt, docs/bin_picking.md) and writes its bytes (BinQLearner::SaveBytes:
// online and target networks and counters). Deterministic: the fixed settings below give the
// same bytes on every run (scripts/train_bin_model.sh --check regenerates and compares).
//
// Settings (one protocol cell, runner/protocols/bin_picking_cell.h, without its test phase):
// cell seed 1, heaps of 3 parts (a screw, a bolt, a nut) from the cell's training-heap streams,
// the dispersion push reward, 100 training moves, at most 10 moves a heap, the learner's
// defaults (VPG's settings; epsilon from 0.5 falling over 1500 moves, so about 0.47 at the end).
//
//   irl_train_bin_model --out FILE [--assets DIR] [--quiet]
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "runner/protocols/bin_picking_cell.h"
#include "sim/hash.h"

namespace {

constexpr std::uint64_t kCellSeed = 1;
constexpr int kTrainMoves = 100;
constexpr int kMovesPerHeap = 10;

std::string Fnv1a64Hex(const std::string& bytes) { return irl::sim::HashHex(irl::sim::Fnv1a64(bytes.data(), bytes.size())); }

}  // namespace

int main(int argc, char** argv) {
  std::string out, assets = "assets";
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--out" || a == "--assets") && i + 1 < argc) {
      (a == "--out" ? out : assets) = argv[++i];
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::cerr << "usage: irl_train_bin_model --out FILE [--assets DIR] [--quiet]\n";
      return 2;
    }
  }
  if (out.empty()) {
    std::cerr << "usage: irl_train_bin_model --out FILE [--assets DIR] [--quiet]\n";
    return 2;
  }
  irl::runner::BinPickingCellOptions o;
  o.assets_dir = assets;
  o.seed = kCellSeed;
  o.test_seed = 0;
  o.reward = irl::agent::BinPushReward::kDispersion;
  // Every non-terminal move bootstraps (the protocols' default "future_term": "always"); with
  // VPG's rule the model cleared 2 of bin_picking_ci's 5 heaps instead of 4 and failed
  // scenarios/bin/clear_bin_request.json (docs/bin_picking.md).
  o.clearer.future = irl::agent::BinFutureTerm::kAlways;
  o.part_cycle = {"screw", "bolt", "nut"};
  o.parts = 3;
  o.train_moves = kTrainMoves;
  o.moves_per_heap = kMovesPerHeap;
  o.test_heaps = 0;
  const std::string tmp = out + ".tmp";
  o.model_out = tmp;  // renamed once complete: nothing half-written
  if (!quiet) o.progress = [](const std::string& s) { std::cerr << s << "\n"; };
  try {
    const nlohmann::json r = irl::runner::RunBinPickingCell(o);
    if (std::rename(tmp.c_str(), out.c_str()) != 0) {
      std::cerr << "irl_train_bin_model: cannot write '" << out << "'\n";
      return 2;
    }
    std::ifstream in(out, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const nlohmann::json& t = r["train"];
    std::cout << out << ": " << bytes.str().size() << " bytes, FNV-1a " << Fnv1a64Hex(bytes.str()) << "; training: "
              << t["moves"] << " moves, " << t["completed"] << " of " << t["heaps"] << " heaps cleared, "
              << t["parts_picked"] << " parts picked\n";
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    std::cerr << "irl_train_bin_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
