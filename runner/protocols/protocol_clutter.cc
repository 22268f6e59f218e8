// The clutter cells of table 4.6 (thesis 4.3.3-IV): several objects on the table, cleared one by one.
#include "runner/protocols/protocol_cell.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "agent/perception/proto_object_detector.h"
#include "runner/episode/episode_support.h"
#include "runner/protocols/cell_pictures.h"
#include "runner/wall_clock.h"
#include "sim/ground_truth.h"
#include "sim/io/seed.h"
#include "sim/world.h"

namespace irl::runner::protocol_detail {
namespace {

// One pass of the group's layouts with one trained model, until max_attempts grasps: each layout
// is placed, then the agent grasps the most confident proto-object and the grasped (or, on a
// failure, the targeted) object is removed, round after round. Layout k comes from the stream
// "protocol.clutter.<group>.<k>", the same for every seed; `layouts` gets the layouts not yet in it.
void ClutterPass(const Protocol& p, Cell& cell, const ClutterGroup& g, const learning::AffordanceModel& model,
                 const DemoStats& demos, const std::map<std::string, PartPreference>& prefs, const std::vector<Footprint>& fp,
                 int max_attempts, int seed_index, json* layouts, CellTally* seed_tally, CellRun* r,
                 CellPictures* pictures) {
  for (int layout = 0; seed_tally->n < max_attempts; ++layout) {
    std::mt19937_64 rng(io::StreamSeed(p.seed, "protocol.clutter." + g.name + "." + std::to_string(layout)));
    const std::vector<ProtocolPose> poses = Layout(g, fp, rng);
    json lj = json::array();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      cell.Place(static_cast<int>(i + 1), poses[i]);
      lj.push_back({{"object", g.members[i].model}, {"x", Round9(poses[i].x)}, {"y", Round9(poses[i].y)},
                    {"yaw_deg", Round9(poses[i].yaw_deg)}});
    }
    if (layout >= static_cast<int>(layouts->size())) layouts->push_back(lj);
    std::vector<bool> present(poses.size(), true);
    for (int round = 0; seed_tally->n < max_attempts && round < static_cast<int>(poses.size()) + 2; ++round) {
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
      learning::PipelineGrasp best_run;
      for (const agent::perception::ProtoObject& proto : protos) {
        io::Grasp gg;
        learning::PipelineGrasp run;
        const learning::GraspPixel gp = PredictGrasp(cell, model, demos, frame, X_BC, proto.centroid_px, &gg, &run);
        if (gp.valid && (!best.valid || gp.value > best.value)) {
          best = gp;
          best_g = gg;
          best_run = std::move(run);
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
        if (!best.valid) r->notes.push_back("layout " + std::to_string(layout + 1) +
                                              ": the agent saw no object while some remained");
        break;
      }
      Attempt a = Execute(cell, best, best_g, cell.world().objects()[target + 1].id, prefs);
      a.j["layout"] = layout;
      a.j["target"] = g.members[target].model;
      a.j["objects_on_table"] = std::count(present.begin(), present.end(), true);
      if (p.training.seeds) a.j["training_seed"] = seed_index;
      r->tally.Add(a);
      seed_tally->Add(a);
      r->attempts.push_back(a.j);
      pictures->Offer(a, best_run);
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
}

}  // namespace

CellRun RunClutterCell(const Protocol& p, const ProtocolRunOptions& opt, const agent::geometry::RobotModel& robot,
                       std::uint64_t agent_seed, const ClutterGroup& g) {
  CellRun r;
  std::vector<std::pair<std::string, std::string>> ids = {{"reference", g.train.model}};
  for (std::size_t i = 0; i < g.members.size(); ++i) ids.push_back({"m" + std::to_string(i), g.members[i].model});
  Cell cell(p, opt, robot, ids, agent_seed);
  DemoStats ds;
  const std::vector<learning::TrainingExample> examples = Demonstrate(cell, p, 0, g.train, 3, true, &r.notes, &ds);
  std::map<std::string, PartPreference> prefs;
  for (const ProtocolArea& m : g.members) prefs[m.model] = Preference(m);
  std::vector<Footprint> fp;
  for (std::size_t i = 0; i < g.members.size(); ++i) fp.push_back(MeasureFootprint(cell, static_cast<int>(i + 1)));
  int max_attempts = g.attempts;
  if (opt.max_evaluations > 0) max_attempts = std::min(max_attempts, opt.max_evaluations);
  json layouts = json::array();
  learning::TrainReport rep;  // of the first seed
  CellPictures pictures(examples.empty() ? nullptr : &examples.front());
  const std::vector<std::uint64_t> seeds = TrainSeeds(p, AreaKey(g.train), "3.pw", "pw");
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    learning::TrainReport seed_rep;
    const double t_train = NowSeconds();
    const learning::AffordanceModel model =
        learning::AffordanceModel::Train(examples, TrainOpts(p, opt, true, seeds[s]), &seed_rep);
    r.train_s += NowSeconds() - t_train;
    if (s == 0) rep = seed_rep;
    CellTally seed_tally;
    ClutterPass(p, cell, g, model, ds, prefs, fp, max_attempts, static_cast<int>(s), &layouts, &seed_tally, &r, &pictures);
    AddSeed(p, static_cast<int>(s), seed_tally, seed_rep, &r);
  }
  r.pictures = pictures.Pictures();
  std::vector<std::string> member_models;
  for (const ProtocolArea& m : g.members) member_models.push_back(m.model);
  r.extra = {{"trained_on", g.train.model},
             {"members", member_models},
             {"touching", g.touching},
             {"layouts", layouts},
             {"gestures_shown", ds.shown},
             {"gestures_detected", ds.detected},
             {"training_loss_first_epoch", Round9(rep.first_epoch_loss)},
             {"training_loss_last_epoch", Round9(rep.last_epoch_loss)}};
  return r;
}

}  // namespace irl::runner::protocol_detail
