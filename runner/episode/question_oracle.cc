#include "runner/episode/question_oracle.h"

#include "agent/knowledge/goal.h"
#include "agent/language/utterance_parser.h"

namespace irl::runner {
using nlohmann::json;

InitialKnowledge InitialKnowledgeFrom(const json& known) {
  InitialKnowledge k;
  k.task_steps["pickup"] = 0;
  k.task_steps["putin"] = 0;
  k.tasks_with_pickup.insert("pickup");
  for (const json& h : known.value("humans", json::array())) {
    if (!h.value("name", "").empty() && !h.value("dominant_hand", "").empty()) {
      const std::string key = h.value("human", "");
      if (key.rfind("human_", 0) == 0) k.humans.insert(std::stoi(key.substr(6)));
    }
  }
  for (const json& t : known.value("tasks", json::array())) {
    std::string name = t.value("task", "");
    name = name.substr(0, name.find('('));
    if (t.value("goal", "").empty()) continue;
    const json& steps = t.value("steps", json::array());
    k.task_steps[name] = steps.size();
    for (const json& s : steps) {
      if (s.get<std::string>().rfind("pickup(", 0) == 0) k.tasks_with_pickup.insert(name);
    }
  }
  for (const json& o : known.value("objects", json::array())) k.objects.insert(o.get<std::string>());
  for (const json& g : known.value("grasp_preferences", json::array())) {
    k.grasps.insert({g.value("human", ""), g.value("object", "")});
  }
  return k;
}

OracleCount OracleMinimumQuestions(const operators::InteractionSpec& spec, const InitialKnowledge& initial) {
  InitialKnowledge k = initial;
  OracleCount c;
  const auto add = [&](const char* type, int n = 1) {
    c.total += n;
    c.by_type[type] += n;
  };
  const agent::language::UtteranceParser parser(agent::language::Lexicon::Workshop());
  std::map<std::string, const operators::OperatorSpec*> ops;
  for (const auto& o : spec.operators) ops[o.id] = &o;
  for (const operators::ScriptStep& s : spec.script) {
    const operators::OperatorSpec& op = *ops.at(s.operator_id);
    const std::string person = "human_" + std::to_string(op.tag_id);
    if (s.kind == operators::ScriptStep::Kind::kArrive) {
      if (!k.humans.count(op.tag_id)) {
        add("unknown_human");
        k.humans.insert(op.tag_id);
      }
      continue;
    }
    if (s.kind != operators::ScriptStep::Kind::kSay) continue;
    const auto u = parser.Parse(s.text, 1.0);
    if (u.intent != agent::language::Intent::kCommand || u.verb.empty()) continue;
    if (!k.task_steps.count(u.verb)) {
      add("unknown_goal");
      const auto t = op.teaching.find(u.verb);
      const std::size_t steps = t == op.teaching.end() ? 0 : t->second.steps.size();
      add("unknown_procedure_step", static_cast<int>(steps));
      k.task_steps[u.verb] = steps;
      if (t != op.teaching.end()) {
        for (const std::string& st : t->second.steps) {
          const auto su = parser.Parse(st, 1.0);
          if (su.verb == "pickup") k.tasks_with_pickup.insert(u.verb);
        }
      }
    }
    for (const std::string& obj : u.objects) {
      if (!k.objects.count(obj)) {
        add("unknown_object");
        k.objects.insert(obj);
      }
      if (k.tasks_with_pickup.count(u.verb) && !k.grasps.count({person, obj})) {
        add("missing_affordance");
        k.grasps.insert({person, obj});
      }
    }
  }
  return c;
}

}  // namespace irl::runner
