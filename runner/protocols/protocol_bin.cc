#include "runner/protocols/protocol_bin.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <string>

#include "runner/episode/episode_support.h"
#include "runner/protocols/bin_picking_cell.h"
#include "runner/protocols/protocol_cell.h"
#include "sim/io/seed.h"

namespace irl::runner {
namespace {

using nlohmann::json;
using protocol_detail::Percent;
using protocol_detail::RateJson;

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The thesis's completion after 2000 moves (section 4.2, dispersion reward) and the reference's
// (Zeng et al. 2018, VPG, image-change reward).
ThesisFigure CompletionFigure(const std::string& reward) {
  ThesisFigure f;
  f.variant = reward;
  if (reward == "dispersion") {
    f.rate = 0.82;
    f.text = "82% (thesis 4.2, 2000 moves)";
  } else {
    f.rate = 0.827;
    f.text = "82.7% (VPG, Zeng et al. 2018)";
  }
  return f;
}

// The published figures the learning curves are drawn beside: the thesis's completion after
// 2000 moves (section 4.2, the dispersion reward) and the reference's (Zeng et al. 2018, VPG, the
// image-change reward) completion and pushes followed by a successful grasp, at the end of its
// training.
json ReferenceMarks() {
  return json::array({{{"source", "thesis 4.2"}, {"metric", "completion_rate"}, {"rate", 0.82}, {"moves", 2000},
                       {"text", "82% completion after 2000 moves (thesis 4.2, dispersion reward)"}},
                      {{"source", "VPG (Zeng et al. 2018)"}, {"metric", "completion_rate"}, {"rate", 0.827}, {"moves", nullptr},
                       {"text", "82.7% completion (VPG, image-change reward)"}},
                      {{"source", "VPG (Zeng et al. 2018)"}, {"metric", "push_then_grasp_rate"}, {"rate", 0.609},
                       {"moves", nullptr}, {"text", "60.9% of pushes followed by a successful grasp (VPG)"}}});
}

const char* kMetrics[] = {"completion_rate", "grasp_success_rate", "push_then_grasp_rate", "parts_pushed_out",
                          "parts_pushed_over_walls",
                          "moves_per_completion"};

}  // namespace

std::vector<ProtocolCellSpec> BinProtocolCells(const Protocol& p) {
  std::vector<ProtocolCellSpec> cells;
  for (const std::string& reward : p.bin_picking->rewards) {
    for (int s = 0; s < p.bin_picking->seeds; ++s) {
      ProtocolCellSpec c;
      c.kind = ProtocolCellSpec::Kind::kBin;
      c.bin_reward = reward;
      c.bin_seed = s;
      c.labels = {{"reward", reward}, {"seed", s}};
      c.thesis = CompletionFigure(reward);
      cells.push_back(c);
    }
  }
  return cells;
}

ProtocolCellOutput RunBinProtocolCell(const Protocol& p, const ProtocolRunOptions& opt, std::size_t k,
                                      const ProtocolCellSpec& spec) {
  const BinPickingSection& b = *p.bin_picking;
  const double t0 = NowS();
  BinPickingCellOptions o;
  o.assets_dir = opt.assets_dir;
  // The training seed does not depend on the reward: both rewards start from the same network
  // and the same training heaps.
  o.seed = io::StreamSeed(p.seed, "bin.seed." + std::to_string(spec.bin_seed));
  o.test_seed = io::StreamSeed(p.seed, "bin.test");
  o.reward = spec.bin_reward == "dispersion" ? agent::BinPushReward::kDispersion : agent::BinPushReward::kImageChange;
  o.parts = b.parts;
  o.part_cycle = b.part_cycle;
  o.train_moves = b.train_moves;
  o.moves_per_heap = b.moves_per_heap;
  o.test_heaps = opt.max_evaluations > 0 ? std::min(b.test_heaps, opt.max_evaluations) : b.test_heaps;
  o.test_moves_per_heap = b.test_moves_per_heap;
  if (b.replay_batch) o.learner.replay_batch = *b.replay_batch;
  if (b.epsilon_decay_moves) o.learner.epsilon_decay_moves = *b.epsilon_decay_moves;
  if (b.learning_rate) o.learner.learning_rate = *b.learning_rate;
  o.test_learns = b.test_learns;
  o.clearer.future = b.future_term == "always" ? agent::BinFutureTerm::kAlways : agent::BinFutureTerm::kChanged;
  o.model_in = b.model_file;
  if (opt.progress) o.progress = [&](const std::string& s) { opt.progress("cell " + std::to_string(k) + ": " + s); };
  BinPickingTiming clock;
  const json r = RunBinPickingCell(o, &clock);
  const double wall_s = NowS() - t0;
  const json& test = r["test"];
  const int heaps = test["heaps"].get<int>(), completed = test["completed"].get<int>();
  json cell = {{"labels", spec.labels}, {"n", 0}, {"grasp_in_authorised_rate", nullptr},
               {"prohibited_contact_rate", nullptr}, {"physics_warnings", test["physics_warnings"].get<int>() +
                                                                              r["train"]["physics_warnings"].get<int>()},
               {"bin", r}};
  json row = {{"cell", k},
              {"labels", spec.labels},
              {"ours", Percent(completed, heaps) + " completion"},
              {"ours_rate", RateJson(completed, heaps)},
              {"thesis", spec.thesis->text},
              {"thesis_rate", spec.thesis->rate},
              {"meets_thesis", heaps > 0 && static_cast<double>(completed) / heaps + 1e-9 >= spec.thesis->rate}};
  ProtocolCellOutput out;
  out.part = {{"cell", cell},
              {"row", row},
              {"notes", json::array()},
              {"totals", {{"n", 0}, {"ok", 0}, {"prohibited", 0}, {"warnings", cell["physics_warnings"]}, {"caught", 0}}}};
  const int moves = r["train"]["moves"].get<int>() + test["moves"].get<int>();
  out.timing = {{"labels", spec.labels}, {"training_s", 0.0}, {"wall_s", wall_s}, {"moves", moves},
                {"wall_s_per_move", moves > 0 ? wall_s / moves : 0.0}, {"agent_s", clock.agent_s},
                {"physics_s", clock.physics_s}, {"render_s", clock.render_s}, {"ticks", clock.ticks}};
  if (opt.progress)
    opt.progress("cell " + std::to_string(k) + ": " + spec.labels.dump() + " " + row["ours"].get<std::string>() + ", " +
                 std::to_string(moves) + " moves, wall " + std::to_string(wall_s) + " s");
  return out;
}

void AddBinMetrics(const Protocol& p, const std::vector<json>& parts, json* metrics) {
  json section = json::object();
  for (const std::string& reward : p.bin_picking->rewards) {
    std::map<std::string, std::vector<double>> values;
    json curves = json::array();
    for (const json& part : parts) {
      const json& c = part["cell"];
      if (!c.contains("bin") || c["labels"]["reward"] != reward) continue;
      for (const char* m : kMetrics)
        if (c["bin"]["test"][m].is_number()) values[m].push_back(c["bin"]["test"][m].get<double>());
      curves.push_back({{"seed", c["labels"]["seed"]}, {"curve", c["bin"]["learning_curve"]},
                        {"smoothed", c["bin"]["learning_curves"]}, {"train_moves", c["bin"]["train"]["moves"]},
                        {"test_completion_rate", c["bin"]["test"]["completion_rate"]},
                        {"test_grasp_success_rate", c["bin"]["test"]["grasp_success_rate"]},
                        {"test_push_then_grasp_rate", c["bin"]["test"]["push_then_grasp_rate"]}});
    }
    json r = {{"thesis_completion", CompletionFigure(reward).text}, {"learning_curves", curves},
              {"reference_marks", ReferenceMarks()}};
    for (const char* m : kMetrics) {
      const std::vector<double>& v = values[m];
      if (v.empty()) {
        r[m] = {{"mean", nullptr}, {"min", nullptr}, {"max", nullptr}, {"seeds", 0}};
        (*metrics)["bin." + reward + "." + m] = nullptr;
        continue;
      }
      double sum = 0;
      for (double x : v) sum += x;
      const double mean = sum / v.size();
      r[m] = {{"mean", Round9(mean)},
              {"min", Round9(*std::min_element(v.begin(), v.end()))},
              {"max", Round9(*std::max_element(v.begin(), v.end()))},
              {"seeds", v.size()}};
      (*metrics)["bin." + reward + "." + m] = Round9(mean);
    }
    section[reward] = r;
  }
  (*metrics)["bin_picking"] = section;
}

}  // namespace irl::runner
