#include "runner/protocols/protocol.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "agent/agent.h"
#include "agent/learning/affordance_learner.h"
#include "agent/geometry/kinematics.h"
#include "agent/geometry/robot_model.h"
#include "agent/perception/fingertip_detector.h"
#include "agent/perception/proto_object_detector.h"
#include "operators/pinch.h"
#include "reports/seed_stats.h"
#include "runner/episode/episode_support.h"
#include "runner/episode/grasp_trial.h"
#include "runner/input/json_reader.h"
#include "runner/input/object_library.h"
#include "runner/protocols/cell_pictures.h"
#include "runner/protocols/protocol_bin.h"
#include "runner/protocols/protocol_cell.h"
#include "runner/protocols/protocol_trust.h"
#include "sim/ground_truth.h"
#include "sim/hash.h"
#include "sim/io/check.h"
#include "sim/io/seed.h"
#include "sim/renderer.h"
#include "sim/world.h"

namespace irl::runner {
namespace {

using nlohmann::json;
namespace learning = agent::learning;
using namespace protocol_detail;

json CellLabels(const std::string& object, const std::string& area, int demos, const std::string& variant) {
  return {{"object", object}, {"area", area}, {"demos", demos}, {"variant", variant}};
}

// "93% (3 seeds: min 89%, 95% CI 85-100%)".
std::string SeedText(const reports::SeedSummary& s) {
  const auto pc = [](double v) { return FormatNumber(std::round(100.0 * v)) + "%"; };
  std::string t =
      pc(s.mean) + " (" + std::to_string(s.seeds) + " seed" + (s.seeds == 1 ? "" : "s") + ": min " + pc(s.min);
  if (s.ci95) t += ", 95% CI " + pc(s.ci95->first) + "-" + pc(s.ci95->second);
  return t + ")";
}

// "socket_wrench handle 1 default": a cell's labels for notes.
std::string LabelText(const json& labels) {
  std::string label;
  for (auto it = labels.begin(); it != labels.end(); ++it) {
    label += (label.empty() ? "" : " ") + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
  }
  return label;
}

// The row of the cell table (result.json tables[0].rows[k]), without its "ours" figures.
json RowHead(std::size_t k, const ProtocolCellSpec& spec) { return {{"cell", k}, {"labels", spec.labels}}; }

// The deterministic part of cell k: its metrics.cells entry, its table row, its notes (with
// the cell's label), its totals.
json MakePart(std::size_t k, const ProtocolCellSpec& spec, const CellRun& r) {
  const CellTally& t = r.tally;
  json c = {{"labels", spec.labels}, {"n", t.n}, {"grasp_in_authorised_rate", RateJson(t.ok, t.n)},
            {"prohibited_contact_rate", RateJson(t.prohibited, t.n)}, {"grasps_in_authorised", t.ok},
            {"prohibited_contacts", t.prohibited}, {"physics_warnings", t.warnings},
            {"caught_by_authorised", t.caught}, {"caught_by_authorised_rate", RateJson(t.caught, t.n)}};
  for (auto it = r.extra.begin(); it != r.extra.end(); ++it) c[it.key()] = it.value();
  std::vector<std::string> n = r.notes;
  if (!t.failures.empty()) n.push_back("failures: " + t.FailureSummary());
  json row = RowHead(k, spec);
  row["ours"] = Percent(t.ok, t.n);
  row["ours_rate"] = RateJson(t.ok, t.n);
  row["prohibited_contact_rate"] = RateJson(t.prohibited, t.n);
  // The thesis's rule beside the strict one (reports/grasp_metrics.h).
  row["ours_thesis_rule"] = Percent(t.caught, t.n);
  row["ours_thesis_rule_rate"] = RateJson(t.caught, t.n);
  // Over training seeds the cell's figure is the mean of the seeds' rates.
  bool has_rate = t.n > 0;
  double rate = has_rate ? static_cast<double>(t.ok) / t.n : 0.0;
  if (!r.seeds.empty()) {
    c["seeds"] = r.seeds;
    has_rate = !r.seed_rates.empty();
    if (has_rate) {
      const reports::SeedSummary s = reports::SummariseSeeds(r.seed_rates);
      rate = s.mean;
      c["seed_rate_mean"] = Round9(s.mean);
      c["seed_rate_min"] = Round9(s.min);
      c["seed_rate_max"] = Round9(s.max);
      c["seed_rate_ci95"] = s.ci95 ? json::array({Round9(s.ci95->first), Round9(s.ci95->second)}) : json(nullptr);
      row["ours"] = SeedText(s);
      row["ours_rate"] = Round9(s.mean);
      row["ours_min_rate"] = Round9(s.min);
      row["ours_ci95"] = c["seed_rate_ci95"];
    }
  }
  if (spec.thesis) {
    const ThesisFigure& f = *spec.thesis;
    row["thesis"] = f.text.empty() ? Percent(static_cast<int>(std::lround(f.rate * t.n)), t.n) : f.text;
    row["thesis_rate"] = Round9(f.rate);
    const bool meets = has_rate && rate + 1e-9 >= f.rate;
    row["meets_thesis"] = meets;
    if (!meets) n.push_back("below the thesis's figure (" + row["thesis"].get<std::string>() + ")");
  } else {
    row["thesis"] = nullptr;
    row["thesis_rate"] = nullptr;
    row["meets_thesis"] = nullptr;
  }
  json notes = json::array();
  if (!n.empty()) {
    c["notes"] = n;
    const std::string label = LabelText(spec.labels);
    for (const std::string& s : n) notes.push_back(label + ": " + s);
  }
  c["attempts"] = r.attempts;
  return {{"cell", c},
          {"row", row},
          {"notes", notes},
          {"totals",
           {{"n", t.n}, {"ok", t.ok}, {"prohibited", t.prohibited}, {"warnings", t.warnings}, {"caught", t.caught}}}};
}

// The part of a cell that did not complete: no attempts, rates null, the error in the cell.
json ErrorPart(std::size_t k, const ProtocolCellSpec& spec, const json& error) {
  const std::string reason = error.value("reason", std::string("did not complete"));
  json c = {{"labels", spec.labels}, {"n", 0}, {"grasp_in_authorised_rate", nullptr},
            {"prohibited_contact_rate", nullptr}, {"grasps_in_authorised", 0}, {"prohibited_contacts", 0},
            {"physics_warnings", 0}, {"error", error}, {"notes", {"error: " + reason}}, {"attempts", json::array()}};
  json row = RowHead(k, spec);
  row["ours"] = "error";
  row["ours_rate"] = nullptr;
  row["prohibited_contact_rate"] = nullptr;
  row["thesis"] = !spec.thesis              ? json(nullptr)
                  : spec.thesis->text.empty() ? json(FormatNumber(100.0 * spec.thesis->rate) + "%")
                                              : json(spec.thesis->text);
  row["thesis_rate"] = spec.thesis ? json(Round9(spec.thesis->rate)) : json(nullptr);
  row["meets_thesis"] = spec.thesis ? json(false) : json(nullptr);
  return {{"cell", c},
          {"row", row},
          {"notes", {LabelText(spec.labels) + ": error: " + reason}},
          {"totals", {{"n", 0}, {"ok", 0}, {"prohibited", 0}, {"warnings", 0}, {"caught", 0}}}};
}

// A grasping-table cell (tables 4.2-4.5).
CellRun RunTableCell(const Protocol& p, const ProtocolRunOptions& opt, const agent::geometry::RobotModel& robot,
                     std::uint64_t agent_seed, const ProtocolObject& obj, const ProtocolVariant& var, int demos) {
  CellRun r;
  const ProtocolArea& eval = obj.evaluate ? *obj.evaluate : obj.train;
  std::vector<std::pair<std::string, std::string>> ids = {{"train", obj.train.model}};
  if (obj.evaluate) ids.push_back({"evaluate", eval.model});
  const int eval_index = obj.evaluate ? 1 : 0;
  Cell cell(p, opt, robot, ids, agent_seed);
  DemoStats ds;
  const std::vector<learning::TrainingExample> examples =
      Demonstrate(cell, p, 0, obj.train, demos, var.prohibited_areas, &r.notes, &ds);
  const std::string flags = std::string(var.prohibited_areas ? "p" : "np") + (var.weighted_loss ? "w" : "u");
  const std::vector<std::uint64_t> seeds = TrainSeeds(p, AreaKey(obj.train), std::to_string(demos) + "." + flags, flags);
  const std::map<std::string, PartPreference> prefs = {{eval.model, Preference(eval)}};
  std::size_t poses = p.evaluation_poses.size();
  if (opt.max_evaluations > 0) poses = std::min<std::size_t>(poses, opt.max_evaluations);
  learning::TrainReport rep;  // of the first seed
  CellPictures pictures(examples.empty() ? nullptr : &examples.front());
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    learning::TrainReport seed_rep;
    const double t_train = NowSeconds();
    const learning::AffordanceModel model =
        learning::AffordanceModel::Train(examples, TrainOpts(p, opt, var.weighted_loss, seeds[s]), &seed_rep);
    r.train_s += NowSeconds() - t_train;
    if (s == 0) rep = seed_rep;
    CellTally seed_tally;
    for (std::size_t k = 0; k < poses; ++k) {
      const ProtocolPose& pose = p.evaluation_poses[k];
      cell.Place(eval_index, pose);
      cell.Settle();
      Eigen::Isometry3d X_BC;
      const io::RgbdFrame frame = cell.Render(&X_BC);
      io::Grasp g;
      learning::PipelineGrasp run;
      const learning::GraspPixel gp = PredictGrasp(cell, model, ds, frame, X_BC, std::nullopt, &g, &run);
      Attempt a = Execute(cell, gp, g, cell.world().objects()[eval_index].id, prefs);
      a.j["pose"] = {{"x", pose.x}, {"y", pose.y}, {"yaw_deg", pose.yaw_deg}};
      if (p.training.seeds) a.j["training_seed"] = s;
      pictures.Offer(a, run);
      r.tally.Add(a);
      seed_tally.Add(a);
      r.attempts.push_back(a.j);
    }
    AddSeed(p, static_cast<int>(s), seed_tally, seed_rep, &r);
  }
  r.pictures = pictures.Pictures();
  r.extra = {{"trained_on", obj.train.model},
             {"evaluated_on", eval.model},
             {"authorised", eval.authorised},
             {"prohibited", eval.prohibited},
             {"gestures_shown", ds.shown},
             {"gestures_detected", ds.detected},
             {"training_loss_first_epoch", Round9(rep.first_epoch_loss)},
             {"training_loss_last_epoch", Round9(rep.last_epoch_loss)},
             {"optimiser_steps", rep.steps}};
  return r;
}

std::optional<ThesisFigure> FigureOf(const ProtocolObject& obj, int demos, const std::string& variant) {
  std::optional<ThesisFigure> thesis;
  for (const ThesisFigure& f : obj.thesis) {
    if (f.demos == demos && f.variant == variant) thesis = f;
  }
  return thesis;
}

}  // namespace

std::vector<ProtocolCellSpec> ProtocolCells(const Protocol& p) {
  if (p.bin_picking) return BinProtocolCells(p);
  std::vector<ProtocolCellSpec> cells;
  for (const ProtocolObject& obj : p.objects) {
    const ProtocolArea& eval = obj.evaluate && !p.trust ? *obj.evaluate : obj.train;
    for (const ProtocolVariant& var : p.variants) {
      for (int demos : p.demos) {
        ProtocolCellSpec c;
        c.kind = p.trust ? ProtocolCellSpec::Kind::kTrust : ProtocolCellSpec::Kind::kTable;
        c.object = &obj;
        c.variant = &var;
        c.demos = demos;
        c.labels = CellLabels(p.trust ? obj.train.model : eval.model, obj.area, demos, var.name);
        c.thesis = FigureOf(obj, demos, var.name);
        cells.push_back(c);
      }
    }
  }
  for (const ClutterGroup& g : p.clutter) {
    ProtocolCellSpec c;
    c.kind = ProtocolCellSpec::Kind::kClutter;
    c.clutter = &g;
    c.demos = 3;
    c.labels = CellLabels(g.name, Join(g.train.authorised, "+"), 3, g.touching ? "touching" : "spaced");
    c.thesis = g.thesis;
    cells.push_back(c);
  }
  return cells;
}

ProtocolCellOutput RunProtocolCell(const Protocol& p, const ProtocolRunOptions& opt, std::size_t k) {
  const std::vector<ProtocolCellSpec> specs = ProtocolCells(p);
  if (k >= specs.size()) {
    throw std::out_of_range("cell " + std::to_string(k) + " of a protocol with " + std::to_string(specs.size()) +
                            " cell(s)");
  }
  const ProtocolCellSpec& spec = specs[k];
  if (spec.kind == ProtocolCellSpec::Kind::kBin) return RunBinProtocolCell(p, opt, k, spec);
  const double t_cell = NowSeconds();
  const agent::geometry::RobotModel robot(opt.assets_dir + "/robot/ur10e.urdf");
  const std::uint64_t agent_seed = io::StreamSeed(p.seed, "agent");
  CellRun r;
  json trust_timing;
  json decisions;
  switch (spec.kind) {
    case ProtocolCellSpec::Kind::kTable:
      r = RunTableCell(p, opt, robot, agent_seed, *spec.object, *spec.variant, spec.demos);
      break;
    case ProtocolCellSpec::Kind::kClutter:
      r = RunClutterCell(p, opt, robot, agent_seed, *spec.clutter);
      break;
    case ProtocolCellSpec::Kind::kBin:
      break;  // run above
    case ProtocolCellSpec::Kind::kTrust: {
      const TrustProtocolRun run(p, opt, robot, agent_seed);
      TrustCellResult t = run.RunCell(*spec.object, *spec.variant, spec.demos, static_cast<int>(k), spec.labels);
      r.tally = t.tally;
      r.attempts = std::move(t.attempts);
      r.notes = std::move(t.notes);
      r.extra = std::move(t.extra);
      r.train_s = t.train_s;
      decisions = std::move(t.decisions);
      trust_timing = std::move(t.timing);
      r.pictures = std::move(t.pictures);
      break;
    }
  }
  ProtocolCellOutput out;
  out.part = MakePart(k, spec, r);
  out.pictures = r.pictures;
  if (spec.kind == ProtocolCellSpec::Kind::kTrust) out.part["trust_decisions"] = decisions;
  const double wall_s = NowSeconds() - t_cell;
  out.timing = {{"labels", spec.labels}, {"training_s", r.train_s}, {"wall_s", wall_s}};
  if (!trust_timing.is_null()) out.timing["trust"] = trust_timing;
  if (opt.progress) {
    const json& row = out.part["row"];
    const CellTally& t = r.tally;
    opt.progress("cell " + std::to_string(k) + ": " + spec.labels.dump() + " " + Percent(t.ok, t.n) +
                 ", prohibited " + Percent(t.prohibited, t.n) +
                 (spec.thesis ? " (thesis " + row["thesis"].get<std::string>() + ")" : "") + ", training " +
                 std::to_string(r.train_s) + " s, wall " + std::to_string(wall_s) + " s");
  }
  return out;
}

ProtocolOutput RunProtocol(const Protocol& p, const ProtocolRunOptions& opt) {
  const double t_start = NowSeconds();
  std::vector<ProtocolCellOutput> cells;
  const std::size_t n = ProtocolCells(p).size();
  for (std::size_t k = 0; k < n; ++k) cells.push_back(RunProtocolCell(p, opt, k));
  return AssembleProtocol(p, opt, cells, NowSeconds() - t_start);
}

ProtocolOutput AssembleProtocol(const Protocol& p, const ProtocolRunOptions& opt,
                                const std::vector<ProtocolCellOutput>& outputs, double wall_s) {
  const std::vector<ProtocolCellSpec> specs = ProtocolCells(p);
  IRL_CHECK(outputs.size() == specs.size(),
            std::to_string(outputs.size()) + " cell output(s) for " + std::to_string(specs.size()) + " cell(s)");
  json cells = json::array(), timing_cells = json::array(), notes = json::array(), rows = json::array();
  json pictures = json::array();
  json decisions = json::array();
  std::vector<json> trust_timings;
  std::vector<json> parts;
  int total_n = 0, total_ok = 0, total_prohibited = 0, total_warnings = 0, total_caught = 0;
  bool errored = false;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const ProtocolCellOutput& o = outputs[k];
    errored = errored || !o.error.is_null();
    const json part = o.error.is_null() ? o.part : ErrorPart(k, specs[k], o.error);
    cells.push_back(part["cell"]);
    parts.push_back(part);
    pictures.push_back(o.error.is_null() ? o.pictures : json::array());
    rows.push_back(part["row"]);
    for (const json& s : part["notes"]) notes.push_back(s);
    const json& t = part["totals"];
    total_n += t["n"].get<int>();
    total_ok += t["ok"].get<int>();
    total_prohibited += t["prohibited"].get<int>();
    total_warnings += t["warnings"].get<int>();
    total_caught += t.value("caught", 0);
    if (part.contains("trust_decisions")) {
      for (const json& d : part["trust_decisions"]) decisions.push_back(d);
    }
    if (o.error.is_null()) {
      timing_cells.push_back({{"labels", specs[k].labels}, {"training_s", o.timing["training_s"]},
                              {"wall_s", o.timing["wall_s"]}});
      if (o.timing.contains("wall_s_per_move")) {  // a bin-picking cell
        timing_cells.back()["moves"] = o.timing["moves"];
        timing_cells.back()["wall_s_per_move"] = o.timing["wall_s_per_move"];
        for (const char* key : {"agent_s", "physics_s", "render_s", "ticks"})
          if (o.timing.contains(key)) timing_cells.back()[key] = o.timing[key];
      }
      if (o.timing.contains("trust")) trust_timings.push_back(o.timing["trust"]);
    } else {
      timing_cells.push_back({{"labels", specs[k].labels}, {"training_s", 0.0}, {"wall_s", 0.0}, {"error", true}});
    }
  }
  const bool trust = p.trust.has_value();

  ProtocolOutput out;
  out.pictures = pictures;
  json metrics = {{"success", true},
                  {"questions_asked", 0},
                  {"questions_oracle_min", 0},
                  {"grasp_attempts", total_n},
                  {"grasp_in_authorised_rate", RateJson(total_ok, total_n)},
                  {"prohibited_contact_rate", RateJson(total_prohibited, total_n)},
                  {"caught_by_authorised_rate", RateJson(total_caught, total_n)},
                  {"handover_max_error_m", nullptr},
                  {"physics_warnings", total_warnings},
                  {"cells", cells}};
  if (trust) metrics["trust"] = TrustMetricsSection(*p.trust, decisions, p.seed);
  if (p.bin_picking) AddBinMetrics(p, parts, &metrics);
  Scenario expect_holder;
  expect_holder.expect = p.expect;
  json checks;
  out.thresholds_met = CheckExpect(expect_holder, WithFlatTrustPaths(metrics), &checks);
  out.thresholds_met = out.thresholds_met && !errored;
  metrics["success"] = out.thresholds_met;
  // A `success` bound (if any) was checked before success was known: recheck with it.
  out.thresholds_met = CheckExpect(expect_holder, WithFlatTrustPaths(metrics), &checks) && !errored;
  // A trust protocol's thesis table is the trust table (trust_protocol.table); its cell table
  // is the acting network's grasps, with no thesis figure.
  json table = trust ? json{{"table", "grasps"},
                            {"citation", "the acting network's executed grasps (every decision of every subset)"},
                            {"rows", rows}}
                     : json{{"table", p.table}, {"citation", p.citation}, {"rows", rows}};
  out.result = {{"schema_version", 1},
                {"kind", "protocol"},
                {"protocol",
                 {{"name", p.name},
                  {"description", p.description},
                  {"source_fnv1a64", sim::HashHex(sim::Fnv1a64(p.source_text.data(), p.source_text.size()))}}},
                {"seed", p.seed},
                {"outcome", out.thresholds_met ? "passed" : "failed"},
                {"metrics", metrics},
                {"thresholds", checks},
                {"tables", json::array({table})},
                {"training",
                 {{"tuples_per_demonstration", p.training.tuples_per_demonstration},
                  {"epochs", p.training.epochs},
                  {"learning_rate", p.training.learning_rate.value_or(learning::TrainOptions{}.learning_rate)},
                  {"use_pretrained", p.training.use_pretrained}}},
                {"grasp_rule", learning::GraspRuleName(p.grasp_rule)},
                {"evaluation_poses", opt.max_evaluations > 0
                                         ? std::min<int>(opt.max_evaluations, static_cast<int>(p.evaluation_poses.size()))
                                         : static_cast<int>(p.evaluation_poses.size())},
                {"notes", notes}};
  if (p.bin_picking) {
    const BinPickingSection& b = *p.bin_picking;
    out.result["bin_picking"] = {{"rewards", b.rewards}, {"seeds", b.seeds}, {"parts", b.parts},
                                 {"part_cycle", b.part_cycle}, {"train_moves", b.train_moves},
                                 {"moves_per_heap", b.moves_per_heap},
                                 {"test_heaps", opt.max_evaluations > 0 ? std::min(opt.max_evaluations, b.test_heaps)
                                                                        : b.test_heaps},
                                 {"test_moves_per_heap", b.test_moves_per_heap}};
  }
  if (trust) {
    out.result["trust_protocol"] = TrustResultSection(*p.trust, decisions);
    out.result["trust_protocol"]["table_name"] = p.table;
    out.result["trust_protocol"]["citation"] = p.citation;
  }
  double training_total = 0;
  for (const json& c : timing_cells) training_total += c["training_s"].get<double>();
  out.timing = {{"wall_s", wall_s}, {"training_s_total", training_total}, {"cells", timing_cells}};
  if (trust) out.timing["trust"] = TrustTimingSection(*p.trust, trust_timings);
  return out;
}

}  // namespace irl::runner
