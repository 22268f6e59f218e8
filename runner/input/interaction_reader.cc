#include "runner/input/interaction_reader.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "agent/memory/perceptual_memory.h"
#include "runner/input/mistake_reader.h"
#include "runner/input/object_library.h"

namespace irl::runner {
namespace {

const NumberRange kProbability{0.0, 1.0, false, false};
const NumberRange kReactionRange{0.0, 30.0, false, false};  // s
const NumberRange kDelayRange{0.0, 300.0, false, false};    // s

std::string ReadHand(const JsonReader& r) {
  const std::string h = r.String();
  if (h != "left" && h != "right") r.Fail("found `" + h + "`; expected \"left\" or \"right\"");
  return h;
}

int ReadTag(const JsonReader& r) {
  return static_cast<int>(r.Integer(0, sim::kMaxTagId, "an ArUco DICT_4X4_50 id in 0.." + std::to_string(sim::kMaxTagId)));
}

std::vector<std::string> ReadParts(const JsonReader& r, const sim::ObjectModel& model, std::size_t min_size) {
  std::vector<std::string> out;
  const std::vector<std::string> names = PartNames(model);
  for (const JsonReader& e : r.Elements(min_size, kMaxPartsPerObject)) {
    const std::string p = e.String();
    if (std::find(names.begin(), names.end(), p) == names.end()) {
      e.Fail("model `" + model.model + "` has no part `" + p + "`;" + DidYouMean(p, names) + " its parts are " +
             JoinQuoted(names));
    }
    if (std::find(out.begin(), out.end(), p) != out.end()) e.Fail("part `" + p + "` is listed twice");
    out.push_back(p);
  }
  return out;
}

operators::OperatorSpec ReadOperator(const JsonReader& r, const std::vector<sim::ObjectInstance>& objects) {
  r.ExpectObject({"id", "tag", "name", "dominant_hand", "preferences", "teaching", "speech", "reaction_s"});
  operators::OperatorSpec op;
  op.id = r.At("id").Identifier();
  op.tag_id = ReadTag(r.At("tag"));
  op.name = r.At("name").NonEmptyString();
  op.dominant_hand = ReadHand(r.At("dominant_hand"));
  if (const auto prefs = r.Find("preferences")) {
    if (!prefs->json().is_object()) prefs->Fail("expected an object: object model -> {authorised, prohibited}");
    for (const std::string& model : prefs->Keys()) {
      const JsonReader p = prefs->At(model);
      const sim::ObjectModel* m = nullptr;
      std::vector<std::string> models;
      for (const auto& o : objects) {
        models.push_back(o.model.model);
        if (o.model.model == model) m = &o.model;
      }
      if (!m) {
        p.Fail("no object of model `" + model + "` is in world.objects;" + DidYouMean(model, models) +
               " models in the world: " + JoinQuoted(models));
      }
      p.ExpectObject({"authorised", "prohibited"});
      operators::ObjectPreference pref;
      pref.authorised = ReadParts(p.At("authorised"), *m, 1);
      if (const auto pr = p.Find("prohibited")) pref.prohibited = ReadParts(*pr, *m, 0);
      for (const auto& a : pref.authorised) {
        if (std::find(pref.prohibited.begin(), pref.prohibited.end(), a) != pref.prohibited.end()) {
          p.At("prohibited").Fail("part `" + a + "` is both authorised and prohibited");
        }
      }
      op.preferences[model] = pref;
    }
  }
  if (const auto teach = r.Find("teaching")) {
    if (!teach->json().is_object()) teach->Fail("expected an object: task word -> {goal, steps} or {same_as}");
    for (const std::string& task : teach->Keys()) {
      const JsonReader t = teach->At(task);
      t.ExpectObject({"goal", "steps", "same_as"});
      operators::TaskTeaching tt;
      if (const auto same = t.Find("same_as")) {
        if (t.Has("goal") || t.Has("steps")) same->Fail("a task taught as the same as another has no goal or steps of its own");
        tt.same_as = same->Identifier();
        if (tt.same_as == task) same->Fail("a task cannot be the same as itself");
      } else {
        tt.goal = t.At("goal").NonEmptyString();
        for (const JsonReader& s : t.At("steps").Elements(1, 10)) tt.steps.push_back(s.NonEmptyString());
      }
      op.teaching[task] = tt;
    }
    for (const auto& [task, tt] : op.teaching) {
      if (tt.same_as.empty()) continue;
      const auto target = op.teaching.find(tt.same_as);
      if (target == op.teaching.end() || !target->second.same_as.empty()) {
        teach->At(task).At("same_as").Fail("`" + tt.same_as + "` is not a task this operator teaches with a goal and steps");
      }
    }
  }
  if (const auto sp = r.Find("speech")) {
    sp->ExpectObject({"substitution_prob", "drop_prob", "confidence"});
    if (const auto v = sp->Find("substitution_prob")) op.speech.substitution_prob = v->Number(kProbability);
    if (const auto v = sp->Find("drop_prob")) op.speech.drop_prob = v->Number(kProbability);
    if (op.speech.substitution_prob + op.speech.drop_prob > 1.0) {
      sp->Fail("substitution_prob + drop_prob must be at most 1");
    }
    if (const auto c = sp->Find("confidence")) {
      const std::vector<double> lohi = c->Numbers(2, kProbability);
      if (lohi[0] > lohi[1]) c->Fail("expected [min, max] with min <= max");
      op.speech.confidence_min = lohi[0];
      op.speech.confidence_max = lohi[1];
    }
  }
  if (const auto rs = r.Find("reaction_s")) op.reaction_s = rs->Number(kReactionRange);
  return op;
}

// "why", "what ...", "how ...": the person asks for an explanation, not for a task.
bool IsExplanationQuestion(const std::string& text) {
  for (const std::string q : {"why", "what", "how"}) {
    if (text == q || text.rfind(q + " ", 0) == 0) return true;
  }
  return false;
}

// What a `say` step means (ScriptStep::asks_explanation, task, objects). Stated with
// "request": {"task", "objects"}, or else read off words in the canonical form
// "<task word> <object word>...": task words are the prior skills and the operators' `teaching`
// keys, object words are world.objects[].word. Any other text needs "request".
void ReadMeaning(const JsonReader& s, const std::vector<std::string>& task_words,
                 const std::vector<std::string>& object_words, operators::ScriptStep* st) {
  const auto task_word = [&](const JsonReader& at, const std::string& w) {
    if (std::find(task_words.begin(), task_words.end(), w) == task_words.end()) {
      at.Fail("no task is called `" + w + "`;" + DidYouMean(w, task_words) + " task words (prior skills and " +
              "`teaching` keys): " + JoinQuoted(task_words));
    }
  };
  const auto object_word = [&](const JsonReader& at, const std::string& w) {
    if (std::find(object_words.begin(), object_words.end(), w) == object_words.end()) {
      at.Fail("no object is called `" + w + "`;" + DidYouMean(w, object_words) + " words: " + JoinQuoted(object_words));
    }
  };
  if (IsExplanationQuestion(st->text)) {
    if (s.Has("request")) s.At("request").Fail("`" + st->text + "` asks for an explanation; it is not a request");
    st->asks_explanation = true;
    return;
  }
  if (const auto rq = s.Find("request")) {
    rq->ExpectObject({"task", "objects"});
    st->task = rq->At("task").Identifier();
    task_word(rq->At("task"), st->task);
    if (const auto objs = rq->Find("objects")) {
      for (const JsonReader& o : objs->Elements(0, 8)) {
        st->objects.push_back(o.String());
        object_word(o, st->objects.back());
      }
    }
    return;
  }
  std::istringstream in(st->text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  const bool canonical =
      !words.empty() && std::find(task_words.begin(), task_words.end(), words[0]) != task_words.end() &&
      std::all_of(words.begin() + 1, words.end(), [&](const std::string& w) {
        return std::find(object_words.begin(), object_words.end(), w) != object_words.end();
      });
  if (!canonical) {
    s.At("say").Fail("`" + st->text + "` is not a question (why, what ..., how ...) nor \"<task word> <object word>...\" " +
                     "(task words: " + JoinQuoted(task_words) + "; object words: " + JoinQuoted(object_words) +
                     "); state what it means with \"request\": {\"task\": ..., \"objects\": [...]}");
  }
  st->task = words[0];
  st->objects.assign(words.begin() + 1, words.end());
}

operators::TablePose ReadTablePose(const JsonReader& r) {
  r.ExpectObject({"x", "y", "yaw_deg"});
  operators::TablePose p;
  for (const char* axis : {"x", "y"}) {
    const double v = r.At(axis).Number({-sim::kWorkspaceHalfSize, sim::kWorkspaceHalfSize, false, false});
    (axis[0] == 'x' ? p.x : p.y) = v;
  }
  if (const auto y = r.Find("yaw_deg")) p.yaw_deg = y->Number({-360.0, 360.0, false, false});
  return p;
}

}  // namespace

agent::cognition::TrustConfig ReadTrustConfig(const JsonReader& r) {
  r.ExpectObject({"method", "schedule", "calibration_views", "trustnet_epochs", "retrain_tuples", "retrain_epochs",
                  "failed_grasp_weight"});
  agent::cognition::TrustConfig c;
  if (const auto m = r.Find("method")) {
    const std::string name = m->String();
    const std::vector<std::string>& methods = agent::cognition::AgentTrustMethodNames();
    if (std::find(methods.begin(), methods.end(), name) == methods.end()) {
      m->Fail("found `" + name + "`;" + DidYouMean(name, methods) + " expected one of " + JoinQuoted(methods));
    }
    c.method = agent::learning::TrustMethodFromName(name);  // "none": no method
  }
  if (const auto sch = r.Find("schedule")) {
    c.schedule.clear();
    for (const JsonReader& e : sch->Elements(1, 100)) {
      e.ExpectObject({"from_decision", "threshold"});
      agent::cognition::TrustScheduleStep st;
      st.from_decision = static_cast<int>(e.At("from_decision").Integer(0, 100000));
      st.threshold = e.At("threshold").Number({0.0, 1.0, false, false});
      if (c.schedule.empty() && st.from_decision != 0) e.At("from_decision").Fail("the first step must start at decision 0");
      if (!c.schedule.empty() && st.from_decision <= c.schedule.back().from_decision) {
        e.At("from_decision").Fail("expected more than the previous step's " + std::to_string(c.schedule.back().from_decision));
      }
      c.schedule.push_back(st);
    }
  }
  if (const auto v = r.Find("calibration_views")) c.calibration_views = static_cast<int>(v->Integer(1, 5000));
  if (const auto v = r.Find("trustnet_epochs")) c.trustnet_epochs = static_cast<int>(v->Integer(1, 500));
  if (const auto v = r.Find("retrain_tuples")) c.retrain_tuples = static_cast<int>(v->Integer(1, 10000));
  if (const auto v = r.Find("retrain_epochs")) c.retrain_epochs = static_cast<int>(v->Integer(1, 50));
  if (const auto v = r.Find("failed_grasp_weight")) c.failed_grasp_weight = v->Number({0.0, 1000.0, true, false});
  return c;
}

operators::InteractionSpec ReadInteraction(const JsonReader& root, const std::vector<sim::ObjectInstance>& objects,
                                           const std::map<std::string, std::string>& words,
                                           const std::vector<std::string>& stock, bool bin_cell) {
  operators::InteractionSpec spec;
  spec.bin_module = bin_cell;
  spec.object_words = words;
  spec.stock = stock;
  // Two objects people would call by the same word could not be told apart by speech (a stock
  // object may: it replaces the other on the table, e.g. a similar unreferenced variant).
  std::map<std::string, std::string> by_word;
  for (const auto& [id, w] : words) {
    if (std::find(stock.begin(), stock.end(), id) != stock.end()) continue;
    if (by_word.count(w)) {
      root.At("world").Fail("objects `" + by_word[w] + "` and `" + id + "` are both called `" + w +
                            "`; give one of them another `word`");
    }
    by_word[w] = id;
  }
  if (const auto agent = root.Find("agent")) {
    agent->ExpectObject({"known_humans", "affordance", "trust"});
    if (const auto a = agent->Find("affordance")) {
      spec.agent_affordance = a->String();
      if (!agent::memory::AffordanceMethodFromName(spec.agent_affordance)) {
        a->Fail("found `" + spec.agent_affordance + "`; expected \"cnn\" (the affordance network) or "
                "\"demonstrated_point\" (the stand-in)");
      }
    }
    if (const auto kh = agent->Find("known_humans")) {
      std::set<int> tags;
      for (const JsonReader& h : kh->Elements(0, kMaxOperators)) {
        h.ExpectObject({"tag", "name", "dominant_hand"});
        operators::KnownHuman k;
        k.tag_id = ReadTag(h.At("tag"));
        if (!tags.insert(k.tag_id).second) h.At("tag").Fail("tag " + std::to_string(k.tag_id) + " is listed twice");
        k.name = h.At("name").NonEmptyString();
        k.dominant_hand = ReadHand(h.At("dominant_hand"));
        spec.known_humans.push_back(k);
      }
    }
  }
  std::set<std::string> ids;
  std::set<int> tags;
  for (const JsonReader& o : root.At("operators").Elements(1, kMaxOperators)) {
    operators::OperatorSpec op = ReadOperator(o, objects);
    if (!ids.insert(op.id).second) o.At("id").Fail("duplicate operator id `" + op.id + "`");
    if (!tags.insert(op.tag_id).second) o.At("tag").Fail("tag " + std::to_string(op.tag_id) + " is used by two operators");
    spec.operators.push_back(op);
  }
  // The words a request may use (ReadMeaning), and every taught step starts with a task word.
  std::vector<std::string> task_words = operators::PriorSkills();
  if (bin_cell) task_words.push_back("binpick");
  for (const auto& op : spec.operators) {
    for (const auto& [task, t] : op.teaching) {
      if (std::find(task_words.begin(), task_words.end(), task) == task_words.end()) task_words.push_back(task);
    }
  }
  std::sort(task_words.begin(), task_words.end());
  const std::vector<JsonReader> op_readers = root.At("operators").Elements(1, kMaxOperators);
  for (std::size_t i = 0; i < spec.operators.size(); ++i) {
    for (const auto& [task, t] : spec.operators[i].teaching) {
      for (std::size_t k = 0; k < t.steps.size(); ++k) {
        const std::string w = operators::StepTask(t.steps[k]);
        if (std::find(task_words.begin(), task_words.end(), w) == task_words.end()) {
          op_readers[i].At("teaching").At(task).At("steps").Elements(1, 10)[k].Fail(
              "a step starts with its task word; no task is called `" + w + "`;" + DidYouMean(w, task_words) +
              " task words: " + JoinQuoted(task_words));
        }
      }
    }
  }
  std::vector<std::string> object_words;
  for (const auto& [id, w] : words) {
    if (std::find(object_words.begin(), object_words.end(), w) == object_words.end()) object_words.push_back(w);
  }
  std::sort(object_words.begin(), object_words.end());
  std::vector<std::string> id_list(ids.begin(), ids.end());
  const std::vector<JsonReader> steps = root.At("script").Elements(1, kMaxScriptSteps);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const JsonReader& s = steps[i];
    s.ExpectObject({"operator", "arrive", "say", "request", "leave", "return", "place", "stow", "pose", "sensor", "case",
                    "points_at", "delay_s", "concurrent", "stop", "mistake", "corrects",
                    "you_are_wrong", "once_lifted_m", "stop_at_rad_s"});
    operators::ScriptStep st;
    const JsonReader who = s.At("operator");
    st.operator_id = who.String();
    if (!ids.count(st.operator_id)) {
      who.Fail("unknown operator `" + st.operator_id + "`;" + DidYouMean(st.operator_id, id_list) +
               " operators: " + JoinQuoted(id_list));
    }
    const int kinds = s.Has("arrive") + s.Has("say") + s.Has("leave") + s.Has("return") + s.Has("place") +
                      s.Has("stow") + s.Has("sensor") + s.Has("stop");
    if (kinds != 1)
      s.Fail("a script step has exactly one of `arrive`, `say`, `leave`, `return`, `place`, `stow`, `sensor`, `stop`");
    if (s.Has("pose") && !s.Has("return") && !s.Has("place")) s.At("pose").Fail("only a `return` or `place` step has a pose");
    if (s.Has("case") && !s.Has("say")) s.At("case").Fail("only a `say` step (a request) has a case label");
    if (s.Has("request") && !s.Has("say")) s.At("request").Fail("only a `say` step has a `request` meaning");
    if (const auto pose = s.Find("pose")) st.pose = ReadTablePose(*pose);
    if (const auto a = s.Find("arrive")) {
      if (!a->Bool()) a->Fail("expected true");
      st.kind = operators::ScriptStep::Kind::kArrive;
    } else if (const auto l = s.Find("leave")) {
      if (!l->Bool()) l->Fail("expected true");
      st.kind = operators::ScriptStep::Kind::kLeave;
    } else if (const auto ret = s.Find("return")) {
      st.kind = operators::ScriptStep::Kind::kReturn;
      st.text = ret->String();
      bool known = false;
      std::vector<std::string> ws;
      for (const auto& [id, w] : words) {
        known = known || w == st.text;
        ws.push_back(w);
      }
      if (!known) ret->Fail("no object is called `" + st.text + "`;" + DidYouMean(st.text, ws) + " words: " + JoinQuoted(ws));
    } else if (const auto pl = s.Has("place") ? s.Find("place") : s.Find("stow")) {
      st.kind = s.Has("place") ? operators::ScriptStep::Kind::kPlace : operators::ScriptStep::Kind::kStow;
      st.object_id = pl->String();
      std::vector<std::string> obj_ids;
      for (const auto& o : objects) obj_ids.push_back(o.id);
      if (std::find(obj_ids.begin(), obj_ids.end(), st.object_id) == obj_ids.end()) {
        pl->Fail("no object has id `" + st.object_id + "`;" + DidYouMean(st.object_id, obj_ids) + " ids: " +
                 JoinQuoted(obj_ids));
      }
      if (st.kind == operators::ScriptStep::Kind::kPlace && !st.pose) s.Fail("a `place` step needs a `pose`");
    } else if (const auto sp = s.Find("stop")) {
      if (!sp->Bool()) sp->Fail("expected true");
      st.kind = operators::ScriptStep::Kind::kStop;
    } else if (const auto se = s.Find("sensor")) {
      st.kind = operators::ScriptStep::Kind::kSensor;
      // The keys of a trust protocol's "depth_noise" (sim/sensor_noise.h).
      se->ExpectObject({"sigma_m", "edge_dropout", "speckle"});
      if (const auto v = se->Find("sigma_m")) st.depth_sigma_m = v->Number({0.0, 0.05, false, false});
      if (const auto v = se->Find("edge_dropout")) st.depth_edge_dropout = v->Number(kProbability);
      if (const auto v = se->Find("speckle")) st.depth_speckle = v->Number(kProbability);
    } else {
      st.kind = operators::ScriptStep::Kind::kSay;
      st.text = s.At("say").NonEmptyString();
      if (const auto c = s.Find("case")) st.label = c->Identifier();
    }
    if (const auto d = s.Find("delay_s")) st.delay_s = d->Number(kDelayRange);
    if (const auto c = s.Find("concurrent")) {
      st.concurrent = c->Bool();
      if (st.concurrent && (i == 0 || (st.kind != operators::ScriptStep::Kind::kSay &&
                                        st.kind != operators::ScriptStep::Kind::kStop))) {
        c->Fail("only a `say` or `stop` step after another step can be concurrent");
      }
    }
    if (st.kind == operators::ScriptStep::Kind::kSay && !s.Has("corrects") && !s.Has("you_are_wrong")) ReadMeaning(s, task_words, object_words, &st);
    if (const auto pa = s.Find("points_at")) {
      if (st.kind != operators::ScriptStep::Kind::kSay || st.asks_explanation) {
        pa->Fail("only a `say` step that is a request has `points_at` (a pointing mistake)");
      }
      st.points_at = pa->NonEmptyString();
      if (std::find(object_words.begin(), object_words.end(), st.points_at) == object_words.end()) {
        pa->Fail("no object is called `" + st.points_at + "`;" + DidYouMean(st.points_at, object_words) +
                 " words: " + JoinQuoted(object_words));
      }
      if (std::find(st.objects.begin(), st.objects.end(), st.points_at) != st.objects.end()) {
        pa->Fail("`" + st.points_at + "` is an object of this request: pointing at it is no mistake");
      }
    }
    ReadScriptMistakes(s, objects, words, spec.operators, spec.script, &st);
    spec.script.push_back(st);
  }
  return spec;
}

}  // namespace irl::runner
