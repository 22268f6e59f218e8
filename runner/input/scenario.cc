#include "runner/input/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <system_error>
#include <utility>

#include "runner/input/input_error.h"
#include "runner/input/interaction_reader.h"
#include "runner/input/json_reader.h"
#include "runner/input/object_library.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

const NumberRange kYawRange{-360.0, 360.0, false, false};            // deg
const NumberRange kJointRange{-360.0, 360.0, false, false};          // deg, UR10e
const NumberRange kElbowRange{-180.0, 180.0, false, false};          // deg, UR10e elbow
const NumberRange kMaxSimTimeRange{0.0, 600.0, /*lo_open=*/true, false};  // s
constexpr int kElbowJointIndex = 2;
constexpr const char* kRobotAsset = "robot/ur10e_2f85.xml";
constexpr const char* kPickByPart = "pick_by_part";
constexpr const char* kInteraction = "interaction";

// A length in metres for messages, to 0.1 mm.
std::string Metres(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.4f m", v);
  return buf;
}

// Reads x or y of a pose: metres in K, inside the workspace square.
double ReadWorkspaceCoordinate(const JsonReader& r, const char* axis) {
  const double v = r.Number();
  if (std::fabs(v) > sim::kWorkspaceHalfSize) {
    r.Fail("found " + FormatNumber(v) + " m; expected |" + axis + "| <= " +
           FormatNumber(sim::kWorkspaceHalfSize) +
           " m (inside the 30 cm x 30 cm workspace, frame K, origin at its centre)");
  }
  return v;
}

// A part name of `model` (the object task.object refers to).
std::string ReadPartName(const JsonReader& r, const sim::ObjectModel& model,
                         const std::string& object_id) {
  const std::string name = r.String();
  const std::vector<std::string> parts = PartNames(model);
  if (std::find(parts.begin(), parts.end(), name) == parts.end()) {
    r.Fail("object `" + object_id + "` (model `" + model.model + "`) has no part `" + name +
           "`;" + DidYouMean(name, parts) + " its parts are " + JoinQuoted(parts));
  }
  return name;
}

// A list of distinct part names of model.
std::vector<std::string> ReadPartList(const JsonReader& r, const sim::ObjectModel& model,
                                      const std::string& object_id, std::size_t min_size) {
  std::vector<std::string> out;
  for (const JsonReader& e : r.Elements(min_size, kMaxPartsPerObject)) {
    std::string name = ReadPartName(e, model, object_id);
    if (std::find(out.begin(), out.end(), name) != out.end()) {
      e.Fail("part `" + name + "` is listed twice");
    }
    out.push_back(std::move(name));
  }
  return out;
}

std::vector<sim::ObjectInstance> ReadObjects(const JsonReader& r, const ObjectLibrary& library,
                                             std::map<std::string, std::string>* words,
                                             std::vector<std::string>* stock, bool heap) {
  if (!r.json().is_array()) r.Fail("expected an array of objects, found " + DescribeJson(r.json()));
  const std::size_t n = r.json().size();
  if (n == 0 && heap) return {};  // the heap's parts are the scene
  if (n == 0) r.Fail("found no objects; expected at least 1 object (or a heap)");
  if (n > kMaxScenarioObjects) {
    r.Fail("found " + std::to_string(n) + " objects; a scenario has at most " +
           std::to_string(kMaxScenarioObjects) + " objects");
  }
  std::map<std::string, sim::ObjectModel> loaded;  // model name -> model, read once each
  std::vector<sim::ObjectInstance> objects;
  const std::vector<JsonReader> entries = r.Elements(1, kMaxScenarioObjects);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const JsonReader& e = entries[i];
    e.ExpectObject({"id", "model", "pose", "word", "stock"});
    sim::ObjectInstance obj;
    const JsonReader id_reader = e.At("id");
    obj.id = id_reader.Identifier();
    for (std::size_t j = 0; j < objects.size(); ++j) {
      if (objects[j].id == obj.id) {
        id_reader.Fail("duplicate object id `" + obj.id + "` (also world.objects[" +
                       std::to_string(j) + "]); object ids must be unique");
      }
    }
    const JsonReader model_reader = e.At("model");
    const std::string model_name = model_reader.String();
    auto it = loaded.find(model_name);
    if (it == loaded.end()) {
      if (!library.Has(model_name)) {
        const std::vector<std::string> names = library.ModelNames();
        model_reader.Fail("unknown object model `" + model_name + "`;" +
                          DidYouMean(model_name, names) + " available models: " +
                          JoinQuoted(names) + " (in " + library.dir() + ")");
      }
      it = loaded.emplace(model_name, library.Load(model_name)).first;
    }
    obj.model = it->second;

    // A stock object (interaction scenarios) starts on the shelf behind the people; its pose
    // is where it would stand if it were on the table, and it takes no room at start.
    bool in_stock = false;
    if (const auto st = e.Find("stock")) in_stock = st->Bool();
    if (in_stock && stock) stock->push_back(obj.id);
    if (in_stock && !stock) e.At("stock").Fail("only an interaction scenario has a stock");
    const JsonReader pose = e.At("pose");
    pose.ExpectObject({"x", "y", "yaw_deg"});
    obj.x = ReadWorkspaceCoordinate(pose.At("x"), "x");
    obj.y = ReadWorkspaceCoordinate(pose.At("y"), "y");
    if (const auto yaw = pose.Find("yaw_deg")) obj.yaw_deg = yaw->Number(kYawRange);
    if (words) (*words)[obj.id] = obj.model.model;
    if (const auto word = e.Find("word")) {
      const std::string w = word->Identifier();
      if (words) (*words)[obj.id] = w;
    }
    objects.push_back(std::move(obj));
  }

  // Footprints: circles of FootprintRadius about each O; yaw does not change a circle.
  const auto stocked = [&](std::size_t i) {
    return stock && std::find(stock->begin(), stock->end(), objects[i].id) != stock->end();
  };
  for (std::size_t j = 0; j < objects.size(); ++j) {
    if (stocked(j)) continue;
    const double rj = FootprintRadius(objects[j].model);
    for (std::size_t i = 0; i < j; ++i) {
      if (stocked(i)) continue;
      const double ri = FootprintRadius(objects[i].model);
      const double d = std::hypot(objects[j].x - objects[i].x, objects[j].y - objects[i].y);
      if (d < ri + rj) {
        entries[j].At("pose").Fail(
            "objects `" + objects[i].id + "` (world.objects[" + std::to_string(i) + "]) and `" +
            objects[j].id + "` overlap at start: their centres are " + Metres(d) +
            " apart, but their footprint circles (radius " + Metres(ri) + " and " + Metres(rj) +
            ") need at least " + Metres(ri + rj));
      }
    }
  }
  return objects;
}

sim::WorldSpec ReadWorld(const JsonReader& r, const ObjectLibrary& library,
                         std::map<std::string, std::string>* words, std::vector<std::string>* stock) {
  r.ExpectObject({"objects", "initial_joints_deg", "physics_steps_per_tick", "cell", "heap"});
  sim::WorldSpec world;
  // "cell": the cell's variant (sim::CellKind), "table" unless the scenario says "bin".
  if (const auto cell = r.Find("cell")) {
    const std::string kind = cell->String();
    if (kind == "table") world.cell = sim::CellKind::kTable;
    else if (kind == "bin") world.cell = sim::CellKind::kBin;
    else cell->Fail("found `" + kind + "`; expected one of `table`, `bin`");
  }
  world.objects = ReadObjects(r.At("objects"), library, words, stock, r.Has("heap"));
  if (const auto joints = r.Find("initial_joints_deg")) {
    const std::vector<JsonReader> q = joints->Elements(io::kArmDof, io::kArmDof);
    for (int i = 0; i < io::kArmDof; ++i) {
      const NumberRange& range = i == kElbowJointIndex ? kElbowRange : kJointRange;
      world.initial_joints[i] = q[i].Number(range) * kDegToRad;  // deg -> rad
    }
  }
  if (const auto steps = r.Find("physics_steps_per_tick")) {
    world.physics_steps_per_tick = static_cast<int>(steps->Integer(1, 100));
  }
  return world;
}

// "heap": the parts (library models) and the drop seed of a heap in the bin cell.
Scenario::Heap ReadHeap(const JsonReader& r, const ObjectLibrary& library, const sim::WorldSpec& world) {
  r.ExpectObject({"parts", "seed"});
  if (world.cell != sim::CellKind::kBin) r.Fail("a heap needs the bin cell (\"cell\": \"bin\")");
  Scenario::Heap heap;
  const std::vector<JsonReader> parts = r.At("parts").Elements(1, kMaxScenarioObjects);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string m = parts[i].NonEmptyString();
    if (!library.Has(m)) {
      const std::vector<std::string> names = library.ModelNames();
      parts[i].Fail("unknown object model `" + m + "`;" + DidYouMean(m, names) + " available models: " + JoinQuoted(names));
    }
    const std::string id = m + "_" + std::to_string(i);  // sim::HeapDrop's ids
    for (const sim::ObjectInstance& o : world.objects) {
      if (o.id == id) parts[i].Fail("the heap's part id `" + id + "` is also an id of world.objects");
    }
    heap.models.push_back(library.Load(m));
  }
  heap.seed = static_cast<std::uint64_t>(r.At("seed").Integer(0, std::numeric_limits<std::int64_t>::max()));
  return heap;
}

PickTask ReadTask(const JsonReader& r, const std::vector<sim::ObjectInstance>& objects,
                  double max_sim_time_s) {
  r.ExpectObject({"type", "object", "part", "authorised", "prohibited", "instruct_at_s"});
  const JsonReader type = r.At("type");
  const std::string type_name = type.String();
  if (type_name != kPickByPart) {
    const std::vector<std::string> types{kPickByPart, kInteraction};
    type.Fail("unknown task type `" + type_name + "`;" + DidYouMean(type_name, types) +
              " available types: " + JoinQuoted(types));
  }
  PickTask task;
  const JsonReader object = r.At("object");
  task.object_id = object.String();
  const sim::ObjectInstance* target = nullptr;
  std::vector<std::string> ids;
  for (const sim::ObjectInstance& o : objects) {
    ids.push_back(o.id);
    if (o.id == task.object_id) target = &o;
  }
  if (target == nullptr) {
    object.Fail("`" + task.object_id + "` is not an id of world.objects;" +
                DidYouMean(task.object_id, ids) + " ids: " + JoinQuoted(ids));
  }
  const sim::ObjectModel& model = target->model;
  task.part = ReadPartName(r.At("part"), model, task.object_id);

  if (const auto a = r.Find("authorised")) {
    task.authorised = ReadPartList(*a, model, task.object_id, /*min_size=*/1);
  } else {
    task.authorised = {task.part};
  }
  if (const auto p = r.Find("prohibited")) {
    task.prohibited = ReadPartList(*p, model, task.object_id, /*min_size=*/0);
    const std::vector<JsonReader> entries = p->Elements(0, kMaxPartsPerObject);
    for (std::size_t i = 0; i < task.prohibited.size(); ++i) {
      const std::string& name = task.prohibited[i];
      if (std::find(task.authorised.begin(), task.authorised.end(), name) !=
          task.authorised.end()) {
        entries[i].Fail("part `" + name + "` is both authorised and prohibited" +
                        (r.Has("authorised") ? "" : " (task.authorised defaults to [task.part])"));
      }
    }
  } else {
    for (const std::string& name : PartNames(model)) {
      if (std::find(task.authorised.begin(), task.authorised.end(), name) ==
          task.authorised.end()) {
        task.prohibited.push_back(name);
      }
    }
  }

  const NumberRange instruct_range{0.0, max_sim_time_s, false, /*hi_open=*/true};  // s
  if (const auto t = r.Find("instruct_at_s")) {
    task.instruct_at_s = t->Number();
    if (!instruct_range.Contains(task.instruct_at_s)) {
      t->Fail("found " + FormatNumber(task.instruct_at_s) + " s; expected a time in " +
              instruct_range.Describe() + " s (before limits.max_sim_time_s)");
    }
  } else if (!instruct_range.Contains(task.instruct_at_s)) {
    throw InputError(r.file(), r.ChildPath("instruct_at_s"),
                     "the default " + FormatNumber(task.instruct_at_s) +
                         " s is not before limits.max_sim_time_s = " +
                         FormatNumber(max_sim_time_s) + " s; set task.instruct_at_s");
  }
  return task;
}

DebugFault ReadDebug(const JsonReader& r) {
  r.ExpectObject({"fault", "at_tick"});
  DebugFault f;
  const JsonReader fault = r.At("fault");
  const std::string name = fault.String();
  const std::vector<std::string>& names = DebugFaultNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    fault.Fail("unknown fault `" + name + "`;" + DidYouMean(name, names) +
               " available faults: " + JoinQuoted(names));
  }
  f.kind = static_cast<DebugFault::Kind>(it - names.begin());
  f.at_tick = r.At("at_tick").Integer(0, 1000000000);
  return f;
}

}  // namespace

std::vector<Bound> ReadExpect(const JsonReader& r) {
  if (!r.json().is_object()) {
    r.Fail("expected an object of metric bounds, found " + DescribeJson(r.json()));
  }
  const std::vector<std::string>& metrics = ExpectMetricNames();
  std::vector<Bound> out;
  const char* kShapes = "expected {\"min\": x}, {\"max\": x}, {\"min\": x, \"max\": y} or "
                        "{\"equals\": number or boolean}";
  for (const std::string& metric : r.Keys()) {
    const JsonReader b = r.At(metric);
    if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end()) {
      const std::string hint = DidYouMean(metric, metrics);
      b.Fail("unknown metric `" + metric + "`;" + hint + (hint.empty() ? " " : " (") +
             "valid metrics: " + JoinQuoted(metrics) + (hint.empty() ? "" : ")"));
    }
    if (!b.json().is_object()) b.Fail("found " + DescribeJson(b.json()) + "; " + kShapes);
    b.ExpectObject({"min", "max", "equals"});
    Bound bound;
    bound.metric = metric;
    if (const auto eq = b.Find("equals")) {
      if (b.Has("min") || b.Has("max")) {
        b.Fail("`equals` cannot be combined with `min` or `max`; " + std::string(kShapes));
      }
      double v = 0.0;
      if (eq->json().is_boolean()) {
        v = eq->Bool() ? 1.0 : 0.0;
      } else if (eq->json().is_number()) {
        v = eq->Number();
      } else {
        eq->Fail("expected a number or a boolean, found " + DescribeJson(eq->json()));
      }
      bound.min = v;
      bound.max = v;
    } else {
      if (const auto lo = b.Find("min")) bound.min = lo->Number();
      if (const auto hi = b.Find("max")) bound.max = hi->Number();
      if (!bound.min && !bound.max) b.Fail(std::string("found an empty bound; ") + kShapes);
      if (bound.min && bound.max && *bound.min > *bound.max) {
        b.Fail("min " + FormatNumber(*bound.min) + " is greater than max " +
               FormatNumber(*bound.max) + "; no value can satisfy it");
      }
    }
    out.push_back(std::move(bound));
  }
  return out;
}

const std::vector<std::string>& DebugFaultNames() {
  static const std::vector<std::string> kNames{"abort", "segfault", "spin", "diverge", "throw", "check"};
  return kNames;
}

const std::vector<std::string>& ExpectMetricNames() {
  static const std::vector<std::string> kNames{
      "success",
      "questions_asked",
      "questions_oracle_min",
      "grasp_attempts",
      "grasp_in_authorised_rate",
      "prohibited_contact_rate",
      "handover_max_error_m",
      "physics_warnings",
      "sim_time_s",
      "ticks",
      // Interaction scenarios' scripted mistakes (runner/episode/repair_grading.h).
      "mistakes_injected",
      "mistakes_repaired",
      "wrong_knowledge_at_end",
      "stop_halt_max_s",
      // Interaction scenarios whose agent decides with a trust method (runner/episode/decision_log.h).
      "trust_decisions",
      "trust_asked",
      "trust_missed_alarms",
      "trust_false_alarms",
      "trust_npv",
      "trust_missed_alarms_last_block",
      "trust_questions_first_block",
      "trust_questions_last_block",
      // Interaction scenarios: grasp lessons trained or reused (docs/dialogue.md, preference reuse).
      "trainings",
      "trainings_saved",
  };
  return kNames;
}

Scenario ParseScenario(const std::string& text, const std::string& file,
                       const std::string& assets_dir) {
  const Json root = ParseJsonText(text, file);
  const JsonReader r(root, file, "");
  r.ExpectVersionedRoot("a scenario", kScenarioSchemaVersion);
  r.ExpectObject({"schema_version", "name", "description", "seed", "world", "render", "task",
                  "agent", "operators", "script", "limits", "expect", "debug", "trust_report"});

  Scenario s;
  s.file = file;
  s.source_text = text;
  s.schema_version = kScenarioSchemaVersion;  // checked by ExpectVersionedRoot
  s.name = r.At("name").NonEmptyString();
  if (const auto d = r.Find("description")) s.description = d->String();
  s.seed = static_cast<std::uint64_t>(
      r.At("seed").Integer(0, std::numeric_limits<std::int64_t>::max(),  // [0, 2^63)
                           "a non-negative integer below 2^63 (at most 9223372036854775807)"));

  if (const auto limits = r.Find("limits")) {
    limits->ExpectObject({"max_sim_time_s"});
    if (const auto t = limits->Find("max_sim_time_s")) {
      s.max_sim_time_s = t->Number(kMaxSimTimeRange);
    }
  }

  const ObjectLibrary library((fs::path(assets_dir) / "objects").string());
  std::map<std::string, std::string> words;
  const JsonReader task = r.At("task");
  const bool interaction = task.json().is_object() && task.json().contains("type") &&
                           task.json()["type"].is_string() && task.json()["type"] == kInteraction;
  std::vector<std::string> stock;
  s.world = ReadWorld(r.At("world"), library, &words, interaction ? &stock : nullptr);
  s.world.seed = s.seed;
  if (const auto heap = r.At("world").Find("heap")) s.heap = ReadHeap(*heap, library, s.world);

  if (const auto render = r.Find("render")) {
    render->ExpectObject({"wrist", "scene", "every_ticks", "scene_every_ticks"});
    if (const auto w = render->Find("wrist")) s.world.render.wrist = w->Bool();
    if (const auto sc = render->Find("scene")) s.world.render.scene = sc->Bool();
    if (const auto k = render->Find("every_ticks")) s.render_every_ticks = static_cast<int>(k->Integer(1, 50));
    s.scene_every_ticks = s.render_every_ticks;
    if (const auto k = render->Find("scene_every_ticks")) s.scene_every_ticks = static_cast<int>(k->Integer(1, 50));
  }

  if (interaction) {
    task.ExpectObject({"type"});
    s.task_type = kInteraction;
    s.interaction = ReadInteraction(r, s.world.objects, words, stock, s.world.cell == sim::CellKind::kBin);
    if (const auto a = r.Find("agent")) {
      if (const auto t = a->Find("trust")) s.agent_trust = ReadTrustConfig(*t);
    }
    if (const auto t = r.Find("trust_report")) {
      t->ExpectObject({"counterfactual", "block", "beta", "bins"});
      if (const auto c = t->Find("counterfactual")) s.trust_report.counterfactual = c->Bool();
      if (const auto b = t->Find("block")) s.trust_report.block = static_cast<int>(b->Integer(1, 1000));
      if (const auto b = t->Find("beta")) s.trust_report.beta = b->Number({0.0, 1.0, false, false});
      if (const auto b = t->Find("bins")) s.trust_report.bins = static_cast<int>(b->Integer(1, 1000));
    }
    for (const operators::OperatorSpec& op : s.interaction->operators) {
      s.world.tags.push_back({op.id, op.tag_id});
    }
  } else {
    for (const char* key : {"agent", "operators", "script", "trust_report"}) {
      if (const auto k = r.Find(key)) {
        k->Fail(std::string("`") + key + "` belongs to a scenario whose task.type is `interaction`");
      }
    }
    s.task = ReadTask(task, s.world.objects, s.max_sim_time_s);
  }
  if (const auto e = r.Find("expect")) s.expect = ReadExpect(*e);
  if (const auto d = r.Find("debug")) s.debug = ReadDebug(*d);  // test-only

  const std::string robot = (fs::path(assets_dir) / kRobotAsset).string();
  std::error_code ec;
  if (!fs::is_regular_file(robot, ec)) {
    throw InputError(robot, "",
                     "robot model not found; expected " + std::string(kRobotAsset) +
                         " under the assets directory `" + assets_dir +
                         "` (is the assets directory right?)");
  }
  s.world.robot_mjcf_path = robot;
  return s;
}

Scenario ReadScenario(const std::string& path, const std::string& assets_dir) {
  const std::string text = ReadTextFile(path);
  return ParseScenario(text, path, assets_dir);
}

}  // namespace irl::runner
