#include "runner/episode/question_oracle.h"

namespace irl::runner {

OracleCount OracleMinimumQuestions(const operators::InteractionSpec& spec, const ScriptKnowledge& initial) {
  OracleCount c;
  ScriptKnowledge& k = c.taught;
  k = initial;
  const auto add = [&](const char* type, int n = 1) {
    c.total += n;
    c.by_type[type] += n;
  };
  std::map<std::string, const operators::OperatorSpec*> ops;
  for (const auto& o : spec.operators) ops[o.id] = &o;
  for (const operators::ScriptStep& s : spec.script) {
    const operators::OperatorSpec& op = *ops.at(s.operator_id);
    if (s.kind == operators::ScriptStep::Kind::kArrive) {
      if (!k.humans.count(op.tag_id)) {
        add("unknown_human");
        k.humans.insert(op.tag_id);
      }
      continue;
    }
    if (s.kind != operators::ScriptStep::Kind::kSay || s.asks_explanation || s.task.empty()) continue;
    if (!k.task_steps.count(s.task)) {
      add("unknown_goal");
      const auto t = op.teaching.find(s.task);
      const std::size_t steps = t == op.teaching.end() ? 0 : t->second.steps.size();
      add("unknown_procedure_step", static_cast<int>(steps));
      k.task_steps[s.task] = steps;
      if (t != op.teaching.end()) {
        for (const std::string& st : t->second.steps) {
          if (operators::StepTask(st) == "pickup") k.tasks_with_pickup.insert(s.task);
        }
      }
    }
    for (const std::string& obj : s.objects) {
      if (!k.objects.count(obj)) {
        add("unknown_object");
        k.objects.insert(obj);
      }
      if (k.tasks_with_pickup.count(s.task) && !k.grasps.count({op.tag_id, obj})) {
        add("missing_affordance");
        k.grasps.insert({op.tag_id, obj});
      }
    }
  }
  return c;
}

}  // namespace irl::runner
