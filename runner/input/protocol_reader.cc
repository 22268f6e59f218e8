// Reading and validating protocol files (runner/protocols/protocol.h; README "Protocols"). Only the
// readers are linked here (json_reader, scenario's ReadExpect, object_library), so that the
// protocol fuzzer can compile this file alone.
#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "runner/input/json_reader.h"
#include "runner/input/message_text.h"
#include "runner/input/object_library.h"
#include "runner/input/protocol_file.h"
#include "sim/world_spec.h"

namespace irl::runner {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxPoses = 400;
constexpr std::size_t kMaxObjects = 64;
constexpr std::size_t kMaxDemos = 10;

const NumberRange kPositionRange{-sim::kWorkspaceHalfSize, sim::kWorkspaceHalfSize};
const NumberRange kYawRange{-360.0, 360.0};

ProtocolPose ReadPose(const JsonReader& r) {
  r.ExpectObject({"x", "y", "yaw_deg"});
  ProtocolPose p;
  p.x = r.At("x").Number(kPositionRange);
  p.y = r.At("y").Number(kPositionRange);
  if (const auto yaw = r.Find("yaw_deg")) p.yaw_deg = yaw->Number(kYawRange);
  return p;
}

std::vector<ProtocolPose> ReadPoses(const JsonReader& r) {
  std::vector<ProtocolPose> out;
  for (const JsonReader& e : r.Elements(1, kMaxPoses)) out.push_back(ReadPose(e));
  return out;
}

// Evaluation poses: a list of poses, or a grid {"positions_m": [...], "yaws_deg": [...]}
// (every x, y of positions_m crossed with every yaw).
std::vector<ProtocolPose> ReadEvaluationPoses(const JsonReader& r) {
  if (r.json().is_array()) return ReadPoses(r);
  if (!r.json().is_object()) {
    r.Fail("expected a list of poses or a grid object {\"positions_m\": [...], \"yaws_deg\": [...]}, got " +
           DescribeJson(r.json()));
  }
  r.ExpectObject({"positions_m", "yaws_deg"});
  std::vector<double> positions, yaws;
  for (const JsonReader& e : r.At("positions_m").Elements(1, 20)) positions.push_back(e.Number(kPositionRange));
  for (const JsonReader& e : r.At("yaws_deg").Elements(1, 20)) yaws.push_back(e.Number(kYawRange));
  std::vector<ProtocolPose> out;
  for (double x : positions)
    for (double y : positions)
      for (double yaw : yaws) out.push_back({x, y, yaw});
  return out;
}

std::vector<std::string> ReadPartList(const JsonReader& r, const std::vector<std::string>& parts,
                                      std::size_t min_size) {
  std::vector<std::string> out;
  for (const JsonReader& e : r.Elements(min_size, kMaxPartsPerObject)) {
    const std::string p = e.NonEmptyString();
    if (std::find(parts.begin(), parts.end(), p) == parts.end()) {
      e.Fail("unknown part `" + p + "`;" + DidYouMean(p, parts) + " the model's parts are " + JoinQuoted(parts));
    }
    if (std::find(out.begin(), out.end(), p) != out.end()) e.Fail("part `" + p + "` is listed twice");
    out.push_back(p);
  }
  return out;
}

// {"model", "authorised", "prohibited"} (plus the caller's extra keys, already allowed).
ProtocolArea ReadArea(const JsonReader& r, const ObjectLibrary& library) {
  ProtocolArea a;
  const JsonReader m = r.At("model");
  a.model = m.Identifier();
  if (!library.Has(a.model)) {
    m.Fail("unknown object model `" + a.model + "`;" + DidYouMean(a.model, library.ModelNames()) +
           " the library (" + library.dir() + ") has " + JoinQuoted(library.ModelNames()));
  }
  const std::vector<std::string> parts = PartNames(library.Load(a.model));
  a.authorised = ReadPartList(r.At("authorised"), parts, 1);
  if (const auto p = r.Find("prohibited")) {
    a.prohibited = ReadPartList(*p, parts, 0);
    for (const std::string& q : a.prohibited) {
      if (std::find(a.authorised.begin(), a.authorised.end(), q) != a.authorised.end()) {
        p->Fail("part `" + q + "` is both authorised and prohibited");
      }
    }
  }
  return a;
}

ThesisFigure ReadFigure(const JsonReader& r, bool with_cell) {
  if (with_cell) {
    r.ExpectObject({"demos", "variant", "rate", "text"});
  } else {
    r.ExpectObject({"rate", "text"});
  }
  ThesisFigure f;
  if (with_cell) {
    f.demos = static_cast<int>(r.At("demos").Integer(1, kMaxDemos));
    if (const auto v = r.Find("variant")) f.variant = v->Identifier();
  }
  f.rate = r.At("rate").Number({0.0, 1.0});
  if (const auto t = r.Find("text")) f.text = t->String();
  return f;
}

// The scalar keys of `irlbench metrics` (reports::TrustMetricsJson) a bound may name.
const std::vector<std::string>& TrustScalarKeys() {
  static const std::vector<std::string> kKeys = {
      "n", "failures", "successes", "threshold", "beta", "bins", "auroc", "fpr_at_95_tpr", "tpr_at_beta_fpr",
      "gs_at_beta_fpr", "threshold_at_beta_fpr", "cn_fpr_at_95_tpr", "ap_errors", "ap_success", "aurc", "e_aurc",
      "aurc_optimal", "e_aurc_optimal", "ece", "mce", "brier"};
  return kKeys;
}
const std::vector<std::string>& TrustAtThresholdKeys() {
  static const std::vector<std::string> kKeys = {"tp", "fp", "tn", "fn", "npv", "ppv", "acc", "tpr", "fpr"};
  return kKeys;
}

DepthNoise ReadDepthNoise(const JsonReader& r) {
  r.ExpectObject({"edge_dropout", "speckle", "sigma_m"});
  DepthNoise n;
  if (const auto v = r.Find("edge_dropout")) n.edge_dropout = v->Number({0.0, 1.0});
  if (const auto v = r.Find("speckle")) n.speckle = v->Number({0.0, 1.0});
  if (const auto v = r.Find("sigma_m")) n.sigma_m = v->Number({0.0, 0.05});
  return n;
}

const std::vector<std::pair<std::string, TrustSubset::Kind>>& SubsetKinds() {
  static const std::vector<std::pair<std::string, TrustSubset::Kind>> kKinds = {
      {"pose", TrustSubset::Kind::kPose},
      {"similar", TrustSubset::Kind::kSimilar},
      {"occlusion", TrustSubset::Kind::kOcclusion},
      {"depth_noise", TrustSubset::Kind::kDepthNoise}};
  return kKinds;
}

TrustSubset ReadSubset(const JsonReader& r, const ObjectLibrary& library) {
  r.ExpectObject({"name", "kind", "poses", "occluders", "gap_m", "depth_noise"});
  TrustSubset s;
  s.name = r.At("name").Identifier();
  const JsonReader k = r.At("kind");
  const std::string kind = k.NonEmptyString();
  std::vector<std::string> kinds;
  bool found = false;
  for (const auto& [name, value] : SubsetKinds()) {
    kinds.push_back(name);
    if (name == kind) s.kind = value, found = true;
  }
  if (!found) k.Fail("unknown subset kind `" + kind + "`;" + DidYouMean(kind, kinds) + " the kinds are " + JoinQuoted(kinds));
  if (const auto p = r.Find("poses")) s.poses = ReadEvaluationPoses(*p);
  const bool occlusion = s.kind == TrustSubset::Kind::kOcclusion;
  const bool noise = s.kind == TrustSubset::Kind::kDepthNoise;
  for (const char* key : {"occluders", "gap_m"}) {
    if (!occlusion && r.Has(key)) r.At(key).Fail(std::string("only a subset of kind \"occlusion\" has `") + key + "`");
  }
  if (!noise && r.Has("depth_noise")) r.At("depth_noise").Fail("only a subset of kind \"depth_noise\" has `depth_noise`");
  if (occlusion) {
    for (const JsonReader& e : r.At("occluders").Elements(1, 8)) {
      const std::string m = e.Identifier();
      if (!library.Has(m)) {
        e.Fail("unknown object model `" + m + "`;" + DidYouMean(m, library.ModelNames()) + " the library (" +
               library.dir() + ") has " + JoinQuoted(library.ModelNames()));
      }
      s.occluders.push_back(m);
    }
    if (const auto g = r.Find("gap_m")) s.gap_m = g->Number({0.0, 0.02});
  }
  if (noise) s.depth_noise = ReadDepthNoise(r.At("depth_noise"));
  return s;
}

bool Lists(const std::vector<agent::learning::TrustMethod>& methods, agent::learning::TrustMethod m) {
  return std::find(methods.begin(), methods.end(), m) != methods.end();
}

ProtocolTrust ReadTrust(const JsonReader& r, const ObjectLibrary& library) {
  r.ExpectObject({"methods", "calibration_views", "trustnet", "mc_passes", "ensemble_members", "tau_thresh", "beta",
                  "bins", "subsets", "thesis", "practice"});
  ProtocolTrust t;
  const std::vector<std::string>& all = agent::learning::TrustMethodNames();
  if (const auto m = r.Find("methods")) {
    for (const JsonReader& e : m->Elements(1, all.size())) {
      const std::string name = e.NonEmptyString();
      const std::optional<agent::learning::TrustMethod> method = agent::learning::TrustMethodFromName(name);
      if (!method) {
        e.Fail("unknown trust method `" + name + "`;" + DidYouMean(name, all) + " the methods are " + JoinQuoted(all));
      }
      if (Lists(t.methods, *method)) e.Fail("method `" + name + "` is listed twice");
      t.methods.push_back(*method);
    }
  } else {
    for (agent::learning::TrustMethod m : agent::learning::AllTrustMethods())
      if (m != agent::learning::TrustMethod::kTrustNetPractice) t.methods.push_back(m);
  }
  if (const auto v = r.Find("practice")) {
    if (!Lists(t.methods, agent::learning::TrustMethod::kTrustNetPractice)) {
      v->Fail("practice grasps are only run for the method `trustnet_practice`; list it in trust.methods");
    }
    v->ExpectObject({"grasps", "prior"});
    if (const auto g = v->Find("grasps")) t.practice_grasps = static_cast<int>(g->Integer(1, 200));
    if (const auto g = v->Find("prior")) t.practice_prior = g->Number({1e-6, 1e6});
  }
  if (const auto v = r.Find("calibration_views")) t.calibration_views = static_cast<int>(v->Integer(10, 100000));
  if (const auto v = r.Find("trustnet")) {
    v->ExpectObject({"epochs"});
    if (const auto e = v->Find("epochs")) t.trustnet_epochs = static_cast<int>(e->Integer(1, 1000));
  }
  if (const auto v = r.Find("mc_passes")) t.mc_passes = static_cast<int>(v->Integer(2, 1000));
  if (const auto v = r.Find("ensemble_members")) t.ensemble_members = static_cast<int>(v->Integer(2, 20));
  if (const auto v = r.Find("tau_thresh")) t.tau_thresh = v->Number({0.0, 1.0});
  if (const auto v = r.Find("beta")) t.beta = v->Number({0.0, 1.0});
  if (const auto v = r.Find("bins")) t.bins = static_cast<int>(v->Integer(1, 1000));
  if (const auto v = r.Find("subsets")) {
    for (const JsonReader& e : v->Elements(1, 16)) {
      TrustSubset s = ReadSubset(e, library);
      for (const TrustSubset& o : t.subsets) {
        if (o.name == s.name) e.At("name").Fail("subset `" + s.name + "` is defined twice");
      }
      t.subsets.push_back(std::move(s));
    }
  } else {
    TrustSubset s;
    s.name = "pose";
    t.subsets.push_back(s);
  }
  if (const auto v = r.Find("thesis")) {
    for (const JsonReader& e : v->Elements(0, 32)) {
      e.ExpectObject({"method", "label", "auroc", "gs_at_15_fpr", "fpr_at_100_tpr", "fpr_at_95_tpr"});
      TrustThesisFigure f;
      const JsonReader m = e.At("method");
      const std::string name = m.NonEmptyString();
      const std::optional<agent::learning::TrustMethod> method = agent::learning::TrustMethodFromName(name);
      if (!method || !Lists(t.methods, *method)) {
        m.Fail("method `" + name + "` is not among trust.methods (" + JoinQuoted(agent::learning::TrustMethodNames(t.methods)) + ")");
      }
      f.method = *method;
      f.label = e.At("label").NonEmptyString();
      if (const auto x = e.Find("auroc")) f.auroc = x->Number({0.0, 1.0});
      if (const auto x = e.Find("gs_at_15_fpr")) f.gs_at_15_fpr = x->Number({0.0, 1.0});
      if (const auto x = e.Find("fpr_at_100_tpr")) f.fpr_at_100_tpr = x->Number({0.0, 1.0});
      if (const auto x = e.Find("fpr_at_95_tpr")) f.fpr_at_95_tpr = x->Number({0.0, 1.0});
      t.thesis.push_back(f);
    }
  }
  return t;
}

// "trust.<method>.<key>", "trust.<method>.at_threshold.<key>" or
// "trust.<method>.auroc_by_subset.<subset>"; fails at b otherwise.
void CheckTrustMetricPath(const std::string& metric, const JsonReader& b, const std::optional<ProtocolTrust>& trust) {
  if (!trust) b.Fail("a bound on `" + metric + "` needs a \"trust\" section in the protocol");
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = metric.find('.', start)) != std::string::npos; start = dot + 1) {
    parts.push_back(metric.substr(start, dot - start));
  }
  parts.push_back(metric.substr(start));
  const char* kShape =
      "expected trust.<method>.<key>, trust.<method>.at_threshold.<key> or trust.<method>.auroc_by_subset.<subset>";
  if (parts.size() < 3 || parts.size() > 4) b.Fail("unknown metric `" + metric + "`; " + kShape);
  const std::optional<agent::learning::TrustMethod> method = agent::learning::TrustMethodFromName(parts[1]);
  if (!method || !Lists(trust->methods, *method)) {
    const std::vector<std::string> names = agent::learning::TrustMethodNames(trust->methods);
    b.Fail("unknown metric `" + metric + "`: `" + parts[1] + "` is not among trust.methods;" +
           DidYouMean(parts[1], names) + " the methods are " + JoinQuoted(names));
  }
  if (parts.size() == 3) {
    if (std::find(TrustScalarKeys().begin(), TrustScalarKeys().end(), parts[2]) == TrustScalarKeys().end()) {
      b.Fail("unknown metric `" + metric + "`: `" + parts[2] + "` is not a key of `irlbench metrics`;" +
             DidYouMean(parts[2], TrustScalarKeys()) + " the keys are " + JoinQuoted(TrustScalarKeys()));
    }
    return;
  }
  if (parts[2] == "at_threshold") {
    if (std::find(TrustAtThresholdKeys().begin(), TrustAtThresholdKeys().end(), parts[3]) ==
        TrustAtThresholdKeys().end()) {
      b.Fail("unknown metric `" + metric + "`;" + DidYouMean(parts[3], TrustAtThresholdKeys()) +
             " at_threshold has " + JoinQuoted(TrustAtThresholdKeys()));
    }
    return;
  }
  if (parts[2] == "auroc_by_subset") {
    std::vector<std::string> names;
    for (const TrustSubset& s : trust->subsets) names.push_back(s.name);
    if (std::find(names.begin(), names.end(), parts[3]) == names.end()) {
      b.Fail("unknown metric `" + metric + "`: no subset `" + parts[3] + "`;" + DidYouMean(parts[3], names) +
             " the subsets are " + JoinQuoted(names));
    }
    return;
  }
  b.Fail("unknown metric `" + metric + "`; " + kShape);
}

// A bound {"min": x} / {"max": x} / both / {"equals": v} (the shapes of ReadExpect).
Bound ReadTrustBound(const std::string& metric, const JsonReader& b) {
  const char* kShapes = "expected {\"min\": x}, {\"max\": x}, {\"min\": x, \"max\": y} or {\"equals\": number}";
  if (!b.json().is_object()) b.Fail("found " + DescribeJson(b.json()) + "; " + kShapes);
  b.ExpectObject({"min", "max", "equals"});
  Bound bound;
  bound.metric = metric;
  if (const auto eq = b.Find("equals")) {
    if (b.Has("min") || b.Has("max")) b.Fail("`equals` cannot be combined with `min` or `max`; " + std::string(kShapes));
    bound.min = bound.max = eq->Number();
    return bound;
  }
  if (const auto v = b.Find("min")) bound.min = v->Number();
  if (const auto v = b.Find("max")) bound.max = v->Number();
  if (!bound.min && !bound.max) b.Fail(std::string("an empty bound; ") + kShapes);
  if (bound.min && bound.max && *bound.min > *bound.max) b.At("min").Fail("min is above max");
  return bound;
}

// "expect": the headline metrics through ReadExpect (scenario.cc), trust paths here; in file order.
// A bin-picking protocol's flat metric "bin.<reward>.<metric>" (runner/protocols/protocol_bin.h).
void CheckBinMetricPath(const std::string& key, const JsonReader& b, const BinPickingSection* bin) {
  const std::vector<std::string> metrics = {"completion_rate", "grasp_success_rate", "push_then_grasp_rate",
                                            "parts_pushed_out", "moves_per_completion"};
  if (!bin) b.Fail("`bin.` metrics exist only in a bin-picking protocol");
  const std::size_t dot = key.find('.', 4);
  const std::string reward = dot == std::string::npos ? "" : key.substr(4, dot - 4);
  const std::string metric = dot == std::string::npos ? "" : key.substr(dot + 1);
  if (std::find(bin->rewards.begin(), bin->rewards.end(), reward) == bin->rewards.end())
    b.Fail("expected bin.<reward>.<metric> with a reward of bin_picking.rewards (" + JoinQuoted(bin->rewards) + ")");
  if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end())
    b.Fail("unknown bin metric `" + metric + "`;" + DidYouMean(metric, metrics) + " expected one of " + JoinQuoted(metrics));
}

std::vector<Bound> ReadProtocolExpect(const JsonReader& r, const std::optional<ProtocolTrust>& trust,
                                      const BinPickingSection* bin = nullptr) {
  if (!r.json().is_object()) r.Fail("expected an object of metric bounds, found " + DescribeJson(r.json()));
  Json others = Json::object();
  std::vector<std::string> order;
  for (const std::string& key : r.Keys()) {
    if (key.rfind("trust.", 0) != 0 && key.rfind("bin.", 0) != 0) others[key] = r.json()[key];
  }
  const std::vector<Bound> plain = ReadExpect(JsonReader(others, r.file(), r.path()));
  std::vector<Bound> out;
  std::size_t next_plain = 0;
  for (const std::string& key : r.Keys()) {
    if (key.rfind("trust.", 0) == 0) {
      const JsonReader b = r.At(key);
      CheckTrustMetricPath(key, b, trust);
      out.push_back(ReadTrustBound(key, b));
    } else if (key.rfind("bin.", 0) == 0) {
      const JsonReader b = r.At(key);
      CheckBinMetricPath(key, b, bin);
      out.push_back(ReadTrustBound(key, b));
    } else if (next_plain < plain.size()) {
      out.push_back(plain[next_plain++]);
    }
  }
  return out;
}

BinPickingSection ReadBinPicking(const JsonReader& b, const std::string& assets_dir) {
  b.ExpectObject({"rewards", "seeds", "parts", "part_cycle", "train_moves", "moves_per_heap", "test_heaps",
                  "test_moves_per_heap", "replay_batch", "epsilon_decay_moves", "learning_rate", "future_term", "test_learns", "model"});
  BinPickingSection s;
  if (const auto v = b.Find("rewards")) {
    s.rewards.clear();
    const std::vector<std::string> names = {"dispersion", "image_change"};
    for (const JsonReader& e : v->Elements(1, 2)) {
      const std::string name = e.String();
      if (std::find(names.begin(), names.end(), name) == names.end())
        e.Fail("found `" + name + "`;" + DidYouMean(name, names) + " expected one of " + JoinQuoted(names));
      if (std::find(s.rewards.begin(), s.rewards.end(), name) != s.rewards.end()) e.Fail("`" + name + "` listed twice");
      s.rewards.push_back(name);
    }
  }
  if (const auto v = b.Find("seeds")) s.seeds = static_cast<int>(v->Integer(1, 20));
  if (const auto v = b.Find("parts")) s.parts = static_cast<int>(v->Integer(1, 30));
  if (const auto v = b.Find("part_cycle")) {
    const ObjectLibrary library((fs::path(assets_dir) / "objects").string());
    s.part_cycle.clear();
    for (const JsonReader& e : v->Elements(1, 30)) {
      const std::string m = e.NonEmptyString();
      const std::vector<std::string> models = library.ModelNames();
      if (std::find(models.begin(), models.end(), m) == models.end())
        e.Fail("unknown object model `" + m + "`;" + DidYouMean(m, models) + " the library has " + JoinQuoted(models));
      s.part_cycle.push_back(m);
    }
  }
  if (const auto v = b.Find("train_moves")) s.train_moves = static_cast<int>(v->Integer(0, 100000));
  if (const auto v = b.Find("moves_per_heap")) s.moves_per_heap = static_cast<int>(v->Integer(1, 1000));
  if (const auto v = b.Find("test_heaps")) s.test_heaps = static_cast<int>(v->Integer(0, 1000));
  if (const auto v = b.Find("test_moves_per_heap")) s.test_moves_per_heap = static_cast<int>(v->Integer(1, 1000));
  if (const auto v = b.Find("replay_batch")) s.replay_batch = static_cast<int>(v->Integer(0, 64));
  if (const auto v = b.Find("epsilon_decay_moves")) s.epsilon_decay_moves = static_cast<int>(v->Integer(0, 100000));
  if (const auto v = b.Find("learning_rate")) s.learning_rate = v->Number({1e-7, 1.0});
  if (const auto v = b.Find("test_learns")) s.test_learns = v->Bool();
  if (const auto v = b.Find("future_term")) {
    const std::vector<std::string> names = {"changed", "always"};
    s.future_term = v->String();
    if (std::find(names.begin(), names.end(), s.future_term) == names.end())
      v->Fail("found `" + s.future_term + "`;" + DidYouMean(s.future_term, names) + " expected one of " + JoinQuoted(names));
  }
  if (const auto v = b.Find("model")) {
    s.model = v->NonEmptyString();
    s.model_file = (fs::path(assets_dir) / s.model).string();
    std::error_code ec;
    if (!fs::is_regular_file(s.model_file, ec)) v->Fail("no file `" + s.model_file + "` (a path in the assets folder)");
  }
  return s;
}

}  // namespace

std::vector<ProtocolPose> DefaultEvaluationPoses() {
  std::vector<ProtocolPose> out;
  for (double x : {-0.08, 0.0, 0.08})
    for (double y : {-0.08, 0.0, 0.08})
      for (double yaw : {0.0, 90.0, 180.0, 270.0}) out.push_back({x, y, yaw});
  return out;
}

Protocol ParseProtocol(const std::string& text, const std::string& file, const std::string& assets_dir) {
  const Json root = ParseJsonText(text, file);
  const JsonReader r(root, file, "");
  r.ExpectVersionedRoot("a protocol", kProtocolSchemaVersion);
  r.ExpectObject({"schema_version", "kind", "name", "description", "seed", "thesis", "training", "grasp_rule",
                  "demos", "demonstration_poses", "evaluation_poses", "variants", "objects", "clutter", "settle_s", "trust",
                  "bin_picking", "expect"});
  Protocol p;
  p.file = file;
  p.source_text = text;
  {
    const JsonReader k = r.At("kind");
    const std::string kind = k.String();
    if (kind != "protocol") k.Fail("expected \"protocol\", got " + DescribeJson(k.json()));
  }
  p.name = r.At("name").Identifier();
  if (const auto d = r.Find("description")) p.description = d->String();
  p.seed = static_cast<std::uint64_t>(r.At("seed").Integer(
      0, std::numeric_limits<std::int64_t>::max(), "a non-negative integer below 2^63 (at most 9223372036854775807)"));
  if (const auto t = r.Find("thesis")) {
    t->ExpectObject({"table", "citation"});
    p.table = t->At("table").NonEmptyString();
    if (const auto c = t->Find("citation")) p.citation = c->String();
  }
  if (const auto b = r.Find("bin_picking")) {
    for (const char* key : {"training", "grasp_rule", "demos", "demonstration_poses", "evaluation_poses", "variants",
                            "objects", "clutter", "settle_s", "trust"}) {
      if (const auto k = r.Find(key)) k->Fail("not a key of a bin-picking protocol (it has \"bin_picking\")");
    }
    p.bin_picking = ReadBinPicking(*b, assets_dir);
    if (const auto x = r.Find("expect")) p.expect = ReadProtocolExpect(*x, p.trust, &*p.bin_picking);
    return p;
  }
  if (const auto t = r.Find("training")) {
    if (const auto v = t->Find("tuples"))
      v->Fail("not a training key: the budget is \"tuples_per_demonstration\" (fresh augmented tuples per "
              "demonstration and epoch)");
    t->ExpectObject({"tuples_per_demonstration", "epochs", "learning_rate", "use_pretrained", "seeds", "labels"});
    if (const auto v = t->Find("tuples_per_demonstration"))
      p.training.tuples_per_demonstration = static_cast<int>(v->Integer(1, 20000));
    if (const auto v = t->Find("epochs")) p.training.epochs = static_cast<int>(v->Integer(1, 100));
    if (const auto v = t->Find("learning_rate")) p.training.learning_rate = v->Number({1e-6, 1.0});
    if (const auto v = t->Find("use_pretrained")) p.training.use_pretrained = v->Bool();
    if (const auto v = t->Find("seeds")) p.training.seeds = static_cast<int>(v->Integer(1, 20));
    if (const auto v = t->Find("labels")) {
      const std::string name = v->String();
      const std::vector<std::string> names = {"part_region", "band"};
      if (name == "part_region") p.training.labels = TrainingLabels::kPartRegion;
      else if (name == "band") p.training.labels = TrainingLabels::kBand;
      else v->Fail("found `" + name + "`;" + DidYouMean(name, names) + " expected one of " + JoinQuoted(names));
    }
  }
  if (const auto g = r.Find("grasp_rule")) {
    const std::string name = g->NonEmptyString();
    const std::optional<agent::learning::GraspRule> rule = agent::learning::GraspRuleFromName(name);
    const std::vector<std::string>& all = agent::learning::GraspRuleNames();
    if (!rule) g->Fail("unknown grasp rule `" + name + "`;" + DidYouMean(name, all) + " the rules are " + JoinQuoted(all));
    p.grasp_rule = *rule;
  }
  if (const auto s = r.Find("settle_s")) p.settle_s = s->Number({0.0, 5.0});

  if (const auto d = r.Find("demos")) {
    for (const JsonReader& e : d->Elements(1, kMaxDemos)) {
      const int n = static_cast<int>(e.Integer(1, kMaxDemos));
      if (std::find(p.demos.begin(), p.demos.end(), n) != p.demos.end()) {
        e.Fail(std::to_string(n) + " demonstration(s) listed twice");
      }
      p.demos.push_back(n);
    }
  } else {
    p.demos = {1};
  }
  const JsonReader demo_poses = r.At("demonstration_poses");
  p.demonstration_poses = ReadPoses(demo_poses);
  p.evaluation_poses = DefaultEvaluationPoses();
  if (const auto e = r.Find("evaluation_poses")) p.evaluation_poses = ReadEvaluationPoses(*e);

  if (const auto v = r.Find("variants")) {
    for (const JsonReader& e : v->Elements(1, 8)) {
      e.ExpectObject({"name", "prohibited_areas", "weighted_loss"});
      ProtocolVariant var;
      var.name = e.At("name").Identifier();
      for (const ProtocolVariant& o : p.variants) {
        if (o.name == var.name) e.At("name").Fail("variant `" + var.name + "` is defined twice");
      }
      if (const auto b = e.Find("prohibited_areas")) var.prohibited_areas = b->Bool();
      if (const auto b = e.Find("weighted_loss")) var.weighted_loss = b->Bool();
      p.variants.push_back(var);
    }
  } else {
    p.variants = {{"default", true, true}};
  }
  std::vector<std::string> variant_names;
  for (const ProtocolVariant& v : p.variants) variant_names.push_back(v.name);

  const ObjectLibrary library((fs::path(assets_dir) / "objects").string());
  std::size_t needed_demo_poses = static_cast<std::size_t>(*std::max_element(p.demos.begin(), p.demos.end()));
  if (const auto objs = r.Find("objects")) {
    for (const JsonReader& e : objs->Elements(0, kMaxObjects)) {
      e.ExpectObject({"area", "model", "authorised", "prohibited", "evaluate", "thesis"});
      ProtocolObject o;
      o.area = e.At("area").Identifier();
      o.train = ReadArea(e, library);
      if (const auto ev = e.Find("evaluate")) {
        ev->ExpectObject({"model", "authorised", "prohibited"});
        o.evaluate = ReadArea(*ev, library);
      }
      if (const auto t = e.Find("thesis")) {
        for (const JsonReader& f : t->Elements(0, 64)) {
          ThesisFigure fig = ReadFigure(f, true);
          if (fig.variant.empty()) fig.variant = p.variants.front().name;
          if (std::find(variant_names.begin(), variant_names.end(), fig.variant) == variant_names.end()) {
            f.At("variant").Fail("unknown variant `" + fig.variant + "`;" + DidYouMean(fig.variant, variant_names) +
                                 " the protocol's variants are " + JoinQuoted(variant_names));
          }
          if (std::find(p.demos.begin(), p.demos.end(), fig.demos) == p.demos.end()) {
            f.At("demos").Fail(std::to_string(fig.demos) + " demonstration(s) is not in the protocol's \"demos\"");
          }
          o.thesis.push_back(fig);
        }
      }
      p.objects.push_back(o);
    }
  }
  if (const auto groups = r.Find("clutter")) {
    for (const JsonReader& e : groups->Elements(0, 16)) {
      e.ExpectObject({"name", "model", "authorised", "prohibited", "members", "attempts", "touching", "min_gap_m",
                      "thesis"});
      ClutterGroup g;
      g.name = e.At("name").Identifier();
      g.train = ReadArea(e, library);
      for (const JsonReader& m : e.At("members").Elements(2, 6)) {
        m.ExpectObject({"model", "authorised", "prohibited"});
        g.members.push_back(ReadArea(m, library));
      }
      if (const auto a = e.Find("attempts")) g.attempts = static_cast<int>(a->Integer(1, 1000));
      if (const auto t = e.Find("touching")) g.touching = t->Bool();
      if (const auto m = e.Find("min_gap_m")) g.min_gap_m = m->Number({0.0, 0.1});
      if (const auto t = e.Find("thesis")) g.thesis = ReadFigure(*t, false);
      p.clutter.push_back(g);
    }
    if (!p.clutter.empty()) needed_demo_poses = std::max<std::size_t>(needed_demo_poses, 3);
  }
  if (p.objects.empty() && p.clutter.empty()) {
    r.Fail("a protocol needs at least one entry in \"objects\" or \"clutter\"");
  }
  if (p.demonstration_poses.size() < needed_demo_poses) {
    demo_poses.Fail("has " + std::to_string(p.demonstration_poses.size()) + " pose(s); the protocol needs " +
                    std::to_string(needed_demo_poses) + " (its largest number of demonstrations" +
                    (p.clutter.empty() ? "" : ", 3 for clutter groups") + ")");
  }
  if (const auto t = r.Find("trust")) {
    p.trust = ReadTrust(*t, library);
    if (!p.clutter.empty()) t->Fail("a trust protocol has no \"clutter\" groups (decisions are single-object cells)");
    if (p.objects.empty()) t->Fail("a trust protocol needs at least one entry in \"objects\"");
    for (std::size_t i = 0; i < p.trust->subsets.size(); ++i) {
      TrustSubset& s = p.trust->subsets[i];
      if (s.poses.empty()) s.poses = p.evaluation_poses;
      if (s.kind == TrustSubset::Kind::kSimilar &&
          std::none_of(p.objects.begin(), p.objects.end(), [](const ProtocolObject& o) { return o.evaluate.has_value(); })) {
        t->At("subsets").Elements(0, 16)[i].At("kind").Fail(
            "a \"similar\" subset needs an object with \"evaluate\" (the similar, unreferenced model)");
      }
    }
  }
  if (const auto x = r.Find("expect")) p.expect = ReadProtocolExpect(*x, p.trust);
  return p;
}

Protocol ReadProtocol(const std::string& path, const std::string& assets_dir) {
  const std::string text = ReadTextFile(path);
  return ParseProtocol(text, path, assets_dir);
}

}  // namespace irl::runner
