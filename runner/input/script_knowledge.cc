#include "runner/input/script_knowledge.h"

#include <algorithm>

#include "runner/input/json_reader.h"
#include "sim/world_spec.h"

namespace irl::runner {

ScriptKnowledge PriorKnowledge(const operators::InteractionSpec& spec) {
  ScriptKnowledge k;
  for (const std::string& s : operators::PriorSkills()) k.task_steps[s] = 0;
  k.tasks_with_pickup.insert("pickup");
  if (spec.bin_module) k.task_steps["binpick"] = 0;
  for (const operators::KnownHuman& h : spec.known_humans) k.humans.insert(h.tag_id);
  return k;
}

ScriptKnowledge Union(ScriptKnowledge a, const ScriptKnowledge& b) {
  a.humans.insert(b.humans.begin(), b.humans.end());
  for (const auto& [task, steps] : b.task_steps) a.task_steps[task] = std::max(a.task_steps[task], steps);
  a.tasks_with_pickup.insert(b.tasks_with_pickup.begin(), b.tasks_with_pickup.end());
  a.task_goals.insert(b.task_goals.begin(), b.task_goals.end());
  a.objects.insert(b.objects.begin(), b.objects.end());
  a.grasps.insert(b.grasps.begin(), b.grasps.end());
  return a;
}

std::string TaughtFileFor(const std::string& agent_state_file) {
  const std::string ext = ".json";
  const std::string& f = agent_state_file;
  if (f.size() > ext.size() && f.compare(f.size() - ext.size(), ext.size(), ext) == 0) {
    return f.substr(0, f.size() - ext.size()) + ".taught.json";
  }
  return f + ".taught.json";
}

std::string ScriptKnowledgeText(const ScriptKnowledge& k) {
  Json tasks = Json::array();
  for (const auto& [task, steps] : k.task_steps) {
    Json t = {{"task", task}, {"steps", steps}, {"picks_up", k.tasks_with_pickup.count(task) > 0}};
    if (const auto g = k.task_goals.find(task); g != k.task_goals.end()) t["goal"] = g->second;
    tasks.push_back(t);
  }
  Json grasps = Json::array();
  for (const auto& [tag, object] : k.grasps) grasps.push_back({{"tag", tag}, {"object", object}});
  const Json j = {{"format", "irlbench-script-knowledge"}, {"version", 1},
                  {"humans", k.humans},  {"tasks", tasks},
                  {"objects", k.objects}, {"grasps", grasps}};
  return j.dump(2) + "\n";
}

ScriptKnowledge ParseScriptKnowledge(const std::string& text, const std::string& file) {
  constexpr std::size_t kMaxEntries = 10000;
  const Json root = ParseJsonText(text, file);
  const JsonReader r(root, file, "");
  r.ExpectObject({"format", "version", "humans", "tasks", "objects", "grasps"});
  if (r.At("format").String() != "irlbench-script-knowledge") r.At("format").Fail("expected \"irlbench-script-knowledge\"");
  r.At("version").Integer(1, 1, "1");
  ScriptKnowledge k;
  const auto tag = [](const JsonReader& e) {
    return static_cast<int>(e.Integer(0, sim::kMaxTagId, "an ArUco DICT_4X4_50 id in 0.." + std::to_string(sim::kMaxTagId)));
  };
  for (const JsonReader& h : r.At("humans").Elements(0, kMaxEntries)) {
    if (!k.humans.insert(tag(h)).second) h.Fail("tag listed twice");
  }
  for (const JsonReader& t : r.At("tasks").Elements(0, kMaxEntries)) {
    t.ExpectObject({"task", "steps", "picks_up", "goal"});
    const std::string task = t.At("task").NonEmptyString();
    if (k.task_steps.count(task)) t.At("task").Fail("task `" + task + "` is listed twice");
    k.task_steps[task] = static_cast<std::size_t>(t.At("steps").Integer(0, 10));
    if (t.At("picks_up").Bool()) k.tasks_with_pickup.insert(task);
    if (const auto g = t.Find("goal")) k.task_goals[task] = g->NonEmptyString();
  }
  for (const JsonReader& o : r.At("objects").Elements(0, kMaxEntries)) {
    if (!k.objects.insert(o.NonEmptyString()).second) o.Fail("object word listed twice");
  }
  for (const JsonReader& g : r.At("grasps").Elements(0, kMaxEntries)) {
    g.ExpectObject({"tag", "object"});
    if (!k.grasps.insert({tag(g.At("tag")), g.At("object").NonEmptyString()}).second) g.Fail("grasp listed twice");
  }
  return k;
}

}  // namespace irl::runner
