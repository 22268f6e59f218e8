#include "runner/protocol.h"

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
#include "agent/motion/kinematics.h"
#include "agent/motion/robot_model.h"
#include "agent/perception/fingertip_detector.h"
#include "agent/perception/proto_object_detector.h"
#include "operators/pinch.h"
#include "runner/episode_support.h"
#include "runner/grasp_trial.h"
#include "runner/object_library.h"
#include "runner/protocol_cell.h"
#include "runner/protocol_trust.h"
#include "sim/ground_truth.h"
#include "sim/hash.h"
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

}  // namespace

ProtocolOutput RunProtocol(const Protocol& p, const ProtocolRunOptions& opt) {
  const double t_start = Now();
  const agent::RobotModel robot(opt.assets_dir + "/robot/ur10e.urdf");
  const std::uint64_t agent_seed = io::StreamSeed(p.seed, "agent");
  json cells = json::array(), timing_cells = json::array(), notes = json::array(), rows = json::array();
  int total_n = 0, total_ok = 0, total_prohibited = 0, total_warnings = 0;
  const auto say = [&](const std::string& s) {
    if (opt.progress) opt.progress(s);
  };
  const auto finish_cell = [&](json labels, const CellTally& t, const std::vector<std::string>& cell_notes,
                               json attempts, const std::optional<ThesisFigure>& thesis, double train_s,
                               double wall_s, json extra) {
    json c = {{"labels", labels}, {"n", t.n}, {"grasp_in_authorised_rate", RateJson(t.ok, t.n)},
              {"prohibited_contact_rate", RateJson(t.prohibited, t.n)}, {"grasps_in_authorised", t.ok},
              {"prohibited_contacts", t.prohibited}, {"physics_warnings", t.warnings}};
    for (auto it = extra.begin(); it != extra.end(); ++it) c[it.key()] = it.value();
    std::vector<std::string> n = cell_notes;
    if (!t.failures.empty()) n.push_back("failures: " + t.FailureSummary());
    json row = {{"cell", cells.size()}, {"labels", labels}, {"ours", Percent(t.ok, t.n)},
                {"ours_rate", RateJson(t.ok, t.n)}, {"prohibited_contact_rate", RateJson(t.prohibited, t.n)}};
    if (thesis) {
      row["thesis"] = thesis->text.empty() ? Percent(static_cast<int>(std::lround(thesis->rate * t.n)), t.n)
                                           : thesis->text;
      row["thesis_rate"] = Round9(thesis->rate);
      const bool meets = t.n > 0 && static_cast<double>(t.ok) / t.n + 1e-9 >= thesis->rate;
      row["meets_thesis"] = meets;
      if (!meets) {
        n.push_back("below the thesis's figure (" + row["thesis"].get<std::string>() + ")");
      }
    } else {
      row["thesis"] = nullptr;
      row["thesis_rate"] = nullptr;
      row["meets_thesis"] = nullptr;
    }
    if (!n.empty()) {
      c["notes"] = n;
      std::string label;
      for (auto it = labels.begin(); it != labels.end(); ++it) {
        label += (label.empty() ? "" : " ") + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
      }
      for (const std::string& s : n) notes.push_back(label + ": " + s);
    }
    c["attempts"] = std::move(attempts);
    cells.push_back(c);
    rows.push_back(row);
    timing_cells.push_back({{"labels", labels}, {"training_s", train_s}, {"wall_s", wall_s}});
    total_n += t.n;
    total_ok += t.ok;
    total_prohibited += t.prohibited;
    total_warnings += t.warnings;
    say("cell " + std::to_string(cells.size()) + ": " + labels.dump() + " " + Percent(t.ok, t.n) + ", prohibited " +
        Percent(t.prohibited, t.n) + (thesis ? " (thesis " + row["thesis"].get<std::string>() + ")" : "") +
        ", training " + std::to_string(train_s) + " s, wall " + std::to_string(wall_s) + " s");
  };

  // --- trust protocol (issue 5): the same cells, every decision scored by every method --------
  std::optional<TrustProtocolRun> trust_run;
  if (p.trust) {
    trust_run.emplace(p, opt, robot, agent_seed);
    for (const ProtocolObject& obj : p.objects) {
      for (const ProtocolVariant& var : p.variants) {
        for (int demos : p.demos) {
          const double t_cell = Now();
          const json labels = CellLabels(obj.train.model, obj.area, demos, var.name);
          TrustCellResult r = trust_run->RunCell(obj, var, demos, static_cast<int>(cells.size()), labels);
          std::optional<ThesisFigure> thesis;
          for (const ThesisFigure& f : obj.thesis) {
            if (f.demos == demos && f.variant == var.name) thesis = f;
          }
          finish_cell(labels, r.tally, r.notes, std::move(r.attempts), thesis, r.train_s, Now() - t_cell, r.extra);
        }
      }
    }
  }

  // --- single-object cells (tables 4.2-4.5) --------------------------------------------------
  const std::vector<ProtocolObject> table_objects = p.trust ? std::vector<ProtocolObject>{} : p.objects;
  for (const ProtocolObject& obj : table_objects) {
    const ProtocolArea& eval = obj.evaluate ? *obj.evaluate : obj.train;
    std::vector<std::pair<std::string, std::string>> ids = {{"train", obj.train.model}};
    if (obj.evaluate) ids.push_back({"evaluate", eval.model});
    const int eval_index = obj.evaluate ? 1 : 0;
    for (const ProtocolVariant& var : p.variants) {
      for (int demos : p.demos) {
        const double t_cell = Now();
        Cell cell(p, opt, robot, ids, agent_seed);
        std::vector<std::string> cell_notes;
        DemoStats ds;
        const std::vector<learning::TrainingExample> examples =
            Demonstrate(cell, p, 0, obj.train, demos, var.prohibited_areas, &cell_notes, &ds);
        const std::uint64_t train_seed =
            io::StreamSeed(p.seed, "protocol.train." + AreaKey(obj.train) + "." + std::to_string(demos) + "." +
                                       (var.prohibited_areas ? "p" : "np") + (var.weighted_loss ? "w" : "u"));
        learning::TrainReport rep;
        const double t_train = Now();
        const learning::AffordanceModel model =
            learning::AffordanceModel::Train(examples, TrainOpts(p, opt, var.weighted_loss, train_seed), &rep);
        const double train_s = Now() - t_train;
        const std::map<std::string, PartPreference> prefs = {{eval.model, Preference(eval)}};
        CellTally tally;
        json attempts = json::array();
        std::size_t poses = p.evaluation_poses.size();
        if (opt.max_evaluations > 0) poses = std::min<std::size_t>(poses, opt.max_evaluations);
        for (std::size_t k = 0; k < poses; ++k) {
          const ProtocolPose& pose = p.evaluation_poses[k];
          cell.Place(eval_index, pose);
          cell.Settle();
          Eigen::Isometry3d X_BC;
          const io::RgbdFrame frame = cell.Render(&X_BC);
          io::Grasp g;
          const learning::GraspPixel gp = PredictGrasp(cell, model, frame, X_BC, std::nullopt, &g);
          Attempt a = Execute(cell, gp, g, cell.world().objects()[eval_index].id, prefs);
          a.j["pose"] = {{"x", pose.x}, {"y", pose.y}, {"yaw_deg", pose.yaw_deg}};
          tally.Add(a);
          attempts.push_back(a.j);
        }
        std::optional<ThesisFigure> thesis;
        for (const ThesisFigure& f : obj.thesis) {
          if (f.demos == demos && f.variant == var.name) thesis = f;
        }
        json extra = {{"trained_on", obj.train.model},
                      {"evaluated_on", eval.model},
                      {"authorised", eval.authorised},
                      {"prohibited", eval.prohibited},
                      {"gestures_shown", ds.shown},
                      {"gestures_detected", ds.detected},
                      {"training_loss_first_epoch", Round9(rep.first_epoch_loss)},
                      {"training_loss_last_epoch", Round9(rep.last_epoch_loss)}};
        finish_cell(CellLabels(eval.model, obj.area, demos, var.name), tally, cell_notes, attempts, thesis, train_s,
                    Now() - t_cell, extra);
      }
    }
  }

  // --- clutter groups (table 4.6) ------------------------------------------------------------
  for (const ClutterGroup& g : p.clutter) {
    const double t_cell = Now();
    std::vector<std::pair<std::string, std::string>> ids = {{"reference", g.train.model}};
    for (std::size_t i = 0; i < g.members.size(); ++i) ids.push_back({"m" + std::to_string(i), g.members[i].model});
    Cell cell(p, opt, robot, ids, agent_seed);
    std::vector<std::string> cell_notes;
    DemoStats ds;
    const std::vector<learning::TrainingExample> examples = Demonstrate(cell, p, 0, g.train, 3, true, &cell_notes, &ds);
    const std::uint64_t train_seed = io::StreamSeed(p.seed, "protocol.train." + AreaKey(g.train) + ".3.pw");
    learning::TrainReport rep;
    const double t_train = Now();
    const learning::AffordanceModel model =
        learning::AffordanceModel::Train(examples, TrainOpts(p, opt, true, train_seed), &rep);
    const double train_s = Now() - t_train;
    std::map<std::string, PartPreference> prefs;
    for (const ProtocolArea& m : g.members) prefs[m.model] = Preference(m);
    std::vector<Footprint> fp;
    for (std::size_t i = 0; i < g.members.size(); ++i) fp.push_back(MeasureFootprint(cell, static_cast<int>(i + 1)));
    CellTally tally;
    json attempts = json::array(), layouts = json::array();
    int max_attempts = g.attempts;
    if (opt.max_evaluations > 0) max_attempts = std::min(max_attempts, opt.max_evaluations);
    for (int layout = 0; tally.n < max_attempts; ++layout) {
      std::mt19937_64 rng(io::StreamSeed(p.seed, "protocol.clutter." + g.name + "." + std::to_string(layout)));
      const std::vector<ProtocolPose> poses = Layout(g, fp, rng);
      json lj = json::array();
      for (std::size_t i = 0; i < poses.size(); ++i) {
        cell.Place(static_cast<int>(i + 1), poses[i]);
        lj.push_back({{"object", g.members[i].model}, {"x", Round9(poses[i].x)}, {"y", Round9(poses[i].y)},
                      {"yaw_deg", Round9(poses[i].yaw_deg)}});
      }
      layouts.push_back(lj);
      std::vector<bool> present(poses.size(), true);
      for (int round = 0; tally.n < max_attempts && round < static_cast<int>(poses.size()) + 2; ++round) {
        cell.Settle();
        for (std::size_t i = 0; i < poses.size(); ++i) {
          if (present[i] && !cell.OnTable(static_cast<int>(i + 1))) {
            present[i] = false;  // knocked off the table: cleared
            cell.Park(static_cast<int>(i + 1));
          }
        }
        if (std::none_of(present.begin(), present.end(), [](bool b) { return b; })) break;
        Eigen::Isometry3d X_BC;
        const io::RgbdFrame frame = cell.Render(&X_BC);
        // Agent side: proto-objects, one shape per proto-object, the most confident grasp.
        agent::perception::ProtoObjectOptions po;
        po.table_z_B = cell.config().table_z_B;
        po.workspace_centre_B = cell.config().workspace_centre_B.head<2>();
        const std::vector<agent::perception::ProtoObject> protos =
            agent::perception::DetectProtoObjects(frame, X_BC, po);
        learning::GraspPixel best;
        io::Grasp best_g;
        for (const agent::perception::ProtoObject& proto : protos) {
          io::Grasp gg;
          const learning::GraspPixel gp = PredictGrasp(cell, model, frame, X_BC, proto.centroid_px, &gg);
          if (gp.valid && (!best.valid || gp.value > best.value)) {
            best = gp;
            best_g = gg;
          }
        }
        // Ground truth: the object the grasp is about is the one with a part nearest the grasp.
        const Eigen::Isometry3d X_WB = sim::BaseInWorld(cell.world(), cell.state());
        const Eigen::Vector3d g_W = X_WB * Eigen::Vector3d(best_g.x, best_g.y, best_g.z);
        int target = -1;
        double nearest = 1e9;
        for (std::size_t i = 0; i < poses.size(); ++i) {
          if (!present[i]) continue;
          for (int geom : cell.world().objects()[i + 1].part_geoms) {
            const Eigen::Vector3d c = sim::GeomPose(cell.world(), cell.state(), geom).translation();
            const double d = std::hypot(c.x() - g_W.x(), c.y() - g_W.y());
            if (d < nearest) {
              nearest = d;
              target = static_cast<int>(i);
            }
          }
        }
        if (!best.valid || target < 0) {
          if (!best.valid) cell_notes.push_back("layout " + std::to_string(layout + 1) +
                                                ": the agent saw no object while some remained");
          break;
        }
        Attempt a = Execute(cell, best, best_g, cell.world().objects()[target + 1].id, prefs);
        a.j["layout"] = layout;
        a.j["target"] = g.members[target].model;
        a.j["objects_on_table"] = std::count(present.begin(), present.end(), true);
        tally.Add(a);
        attempts.push_back(a.j);
        // Cleared: the held object, or (a failure: "we remove the object manually") the target.
        int removed = target;
        const std::string held = a.j.value("held_object", std::string());
        for (std::size_t i = 0; i < poses.size(); ++i) {
          if (!held.empty() && cell.world().objects()[i + 1].id == held) removed = static_cast<int>(i);
        }
        present[removed] = false;
        cell.Park(removed + 1);
      }
      for (std::size_t i = 0; i < poses.size(); ++i) cell.Park(static_cast<int>(i + 1));
    }
    std::vector<std::string> member_models;
    for (const ProtocolArea& m : g.members) member_models.push_back(m.model);
    json extra = {{"trained_on", g.train.model},
                  {"members", member_models},
                  {"touching", g.touching},
                  {"layouts", layouts},
                  {"gestures_shown", ds.shown},
                  {"gestures_detected", ds.detected},
                  {"training_loss_first_epoch", Round9(rep.first_epoch_loss)},
                  {"training_loss_last_epoch", Round9(rep.last_epoch_loss)}};
    finish_cell(CellLabels(g.name, Join(g.train.authorised, "+"), 3, g.touching ? "touching" : "spaced"), tally,
                cell_notes, attempts, g.thesis, train_s, Now() - t_cell, extra);
  }

  ProtocolOutput out;
  json metrics = {{"success", true},
                  {"questions_asked", 0},
                  {"questions_oracle_min", 0},
                  {"grasp_attempts", total_n},
                  {"grasp_in_authorised_rate", RateJson(total_ok, total_n)},
                  {"prohibited_contact_rate", RateJson(total_prohibited, total_n)},
                  {"handover_max_error_m", nullptr},
                  {"physics_warnings", total_warnings},
                  {"cells", cells}};
  if (trust_run) metrics["trust"] = trust_run->MetricsTrust();
  Scenario expect_holder;
  expect_holder.expect = p.expect;
  json checks;
  out.thresholds_met = CheckExpect(expect_holder, WithFlatTrustPaths(metrics), &checks);
  metrics["success"] = out.thresholds_met;
  // A `success` bound (if any) was checked before success was known: recheck with it.
  out.thresholds_met = CheckExpect(expect_holder, WithFlatTrustPaths(metrics), &checks);
  // A trust protocol's thesis table is the trust table (trust_protocol.table); its cell table
  // is the acting network's grasps, with no thesis figure.
  json table = trust_run ? json{{"table", "grasps"},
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
                 {{"tuples", p.training.tuples},
                  {"epochs", p.training.epochs},
                  {"use_pretrained", p.training.use_pretrained}}},
                {"evaluation_poses", opt.max_evaluations > 0
                                         ? std::min<int>(opt.max_evaluations, static_cast<int>(p.evaluation_poses.size()))
                                         : static_cast<int>(p.evaluation_poses.size())},
                {"notes", notes}};
  if (trust_run) {
    out.result["trust_protocol"] = trust_run->ResultSection();
    out.result["trust_protocol"]["table_name"] = p.table;
    out.result["trust_protocol"]["citation"] = p.citation;
  }
  double training_total = 0;
  for (const json& c : timing_cells) training_total += c["training_s"].get<double>();
  out.timing = {{"wall_s", Now() - t_start}, {"training_s_total", training_total}, {"cells", timing_cells}};
  if (trust_run) out.timing["trust"] = trust_run->Timing();
  return out;
}

}  // namespace irl::runner
